# Functional groups: an anchor and the members placed around it, each by a rule in its reference's frame
# (the anchor's, or another member's with `ref`). Sides as hsm.relations names them: front +Z, back -Z,
# left -X, right +X of the reference. `gap` is the distance (m) from the reference's side to the member's
# nearest face. Clearances and their sources: docs/knowledge.md#functional-groups.
groups:
- name: sleeping
  description: a bed with its headboard to a wall, a nightstand at the head on either side, a lamp on each
  anchor: [bed, bunk_bed, sofa_bed, crib]
  anchor_to_wall: true
  clearance: 0.6
  source: "Neufert: 0.6-0.7 m beside and at the foot of a bed; nightstand at mattress height beside the headboard"
  members:
  - {category: nightstand, needs_anchor: true, sides: [left, right], along: head, gap: {min: 0.0, max: 0.15}, facing: same, max: 2}
  - {category: table_lamp, ref: nightstand, sides: [front], gap: {min: 0.0, max: 0.0}, on_top: true, max: 2}
  - {category: rug, sides: [front], along: foot, gap: {min: 0.3, max: 0.9}, under: true, max: 1}
- name: conversation
  description: a sofa, the coffee table in front of it, armchairs facing the coffee table from its sides, a rug under the front legs
  anchor: [sofa]
  anchor_to_wall: false
  clearance: 0.4
  source: "coffee table 0.35-0.45 m (14-18 in) from the sofa; seats of a conversation area within 2.4 m (8 ft) of each other"
  members:
  - {category: coffee_table, needs_anchor: true, sides: [front], gap: {min: 0.3, max: 0.5}, facing: same, max: 1}
  - {category: armchair, also: [recliner_sofa, rocking_chair, ottoman], ref: coffee_table, sides: [left, right, front], gap: {min: 0.25, max: 0.7}, facing: anchor, max: 3}
  - {category: side_table, sides: [left, right], along: head, gap: {min: 0.0, max: 0.15}, facing: same, max: 2}
  - {category: rug, ref: coffee_table, sides: [front], gap: {min: 0.3, max: 0.9}, under: true, max: 1}
- name: media
  description: the TV faces the main seat at 1.5-4 m, its stand below it
  anchor: [sofa, sectional_sofa, recliner_sofa]
  source: "viewing distance 1.5-2.5 x the screen diagonal (THX, SMPTE EG-18): 1.5-4 m for 40-65 in screens"
  members:
  - {category: tv_stand, needs_anchor: true, sides: [front], gap: {min: 1.5, max: 4.0}, facing: anchor, to_wall: true, max: 1}
  - {category: tv, ref: tv_stand, sides: [front], gap: {min: 0.0, max: 0.0}, on_top: true, max: 1}
- name: dining
  description: seats round a table by its size and shape, on its long sides or at its ends; a place setting per seat
  anchor: [dining_table, conference_table, banquet_table, bistro_table, bar_table, reading_table, folding_table, poker_table]
  exact: [table]
  clearance: 0.9
  source: "0.6 m of table edge per diner; 0.9-1.2 m from the table edge to a wall for pulling a chair out (NKBA, Neufert)"
  members:
  - {category: dining_chair, needs_anchor: true, also: [chair, bench, stool, bar_stool, bistro_chair, folding_chair, kids_chair, armchair], sides: [left, right, front, back], along: spread, gap: {min: 0.0, max: 0.35}, facing: anchor, per_side: 8, per_length: 0.6, max: 24}
  - {category: plate, also: [glass, cup], ref: dining_chair, sides: [front], gap: {min: 0.0, max: 0.0}, on_top: true, max: 24}
  - {category: rug, sides: [front], gap: {min: 0.6, max: 1.2}, under: true, max: 1}
- name: work
  description: a desk with its chair facing it, the monitor facing the chair, guest chairs facing the desk
  anchor: [desk, standing_desk, l_shaped_desk, reception_desk, teacher_desk]
  clearance: 0.9
  source: "0.9-1.1 m behind the desk edge for the chair (Neufert; ANSI/BIFMA G1); guest chairs 0.6-1.2 m in front of the desk"
  members:
  - {category: office_chair, needs_anchor: true, also: [chair, gaming_chair, stool], sides: [front], gap: {min: 0.0, max: 0.35}, facing: anchor, max: 1}
  - {category: guest_chair, sides: [front], gap: {min: 0.5, max: 1.5}, facing: anchor, max: 3}
  - {category: monitor, also: [laptop, keyboard, desk_lamp], sides: [front], gap: {min: 0.0, max: 0.0}, on_top: true, max: 3}
- name: reading
  description: an armchair with a floor lamp and a side table beside it
  anchor: [armchair, rocking_chair]
  source: "floor lamp beside and slightly behind the reader's shoulder; side table within arm's reach (0.1-0.3 m)"
  members:
  - {category: floor_lamp, sides: [left, right], along: head, gap: {min: 0.0, max: 0.35}, facing: same, max: 1}
  - {category: side_table, sides: [right, left], along: centre, gap: {min: 0.0, max: 0.3}, facing: same, max: 1}
- name: kitchen
  description: counters and appliances along walls; sink, stove and fridge in a work triangle
  exact: [counter]
  anchor_to_wall: true
  source: "NKBA: each leg of the sink-stove-fridge triangle 1.2-2.7 m, their sum at most 7.9 m"
  members:
  - {category: refrigerator, sides: [left, right], gap: {min: 0.0, max: 2.7}, facing: same, to_wall: true, max: 1}
  - {category: stove, sides: [left, right], gap: {min: 0.0, max: 2.7}, facing: same, to_wall: true, max: 1}
  - {category: dishwasher, sides: [left, right], gap: {min: 0.0, max: 2.7}, facing: same, to_wall: true, max: 1}
- name: bathroom
  description: fixtures with their backs to walls, the door swing clear
  anchor: [toilet, bathtub, shower, vanity, sink]
  anchor_to_wall: true
  source: "NKBA / IRC R307: 0.53-0.76 m clear in front of a toilet, 0.38 m from its centre to a side wall"
  members: []
- name: classroom
  description: desks in rows facing the board, the teacher's desk at the front
  anchor: [teacher_desk, lectern]
  anchor_to_wall: false
  source: "1.0-1.2 m between the front row and the board; 0.6-0.9 m aisles (school design guides, BB103)"
  members:
  - {category: student_desk, also: [lecture_chair, school_chair], sides: [front], gap: {min: 0.8, max: 15.0}, facing: anchor, per_side: 50, max: 200}
- name: shop
  description: the counter by the door, shelving in runs
  anchor: [checkout_counter, service_counter]
  source: "checkout within sight of the entrance; 0.9-1.2 m aisles between shelving runs (ADA 403.5.1)"
  members: []
- name: storage
  description: tall casework and appliances with their backs to a wall
  min_height: 1.2
  anchor: [wardrobe, bookshelf, cabinet, shelving_unit, refrigerator, china_cabinet, filing_cabinet, locker, sideboard, washing_machine, dryer, wall_shelving, gondola_shelving, library_shelf]
  anchor_to_wall: true
  source: "casework over 1.2 m is anchored to a wall against tipping (ASTM F2057)"
  members: []
