# Room types of workshops, garages and studios (see docs/knowledge.md for the format).
rooms:
- name: woodworking shop
  synonyms: [woodshop, wood shop, woodworking workshop, carpentry workshop, carpentry shop, joinery, workshop, shop class room, makerspace, maker space]
  domain: workshop
  area: {min: 15, typical: 40, max: 200}
  height: 3.0
  people: 2
  essential:
  - {category: workbench, count: 1, max: 6}
  - {category: table_saw, count: 1}
  - {category: drill_press, count: 1}
  - {category: pegboard, count: 1, max: 4}
  - {category: tool_chest, count: 1, max: 3}
  optional:
  - {category: band_saw, count: 1}
  - {category: lathe, count: 1}
  - {category: sawhorse, count: 2, max: 4}
  - {category: shop_vac, count: 1}
  - {category: wire_shelving, count: 1, max: 4}
  - {category: tall_stool, count: 1, max: 4}
  - {category: air_compressor, count: 1}
  - {category: fire_extinguisher, count: 1}
  - {category: storage_bin, count: 2, max: 8}
  templates:
  - {arrangement: along_walls, objects: [workbench, pegboard, tool_chest, wire_shelving]}
  - {arrangement: center, objects: [table_saw]}
  - {arrangement: islands, objects: [drill_press, band_saw, lathe]}
  zones:
  - {name: bench, location: workbench under the pegboard along a wall}
  - {name: machines, location: saws with clearance around them in the middle}
- name: garage
  synonyms: [home garage, car garage, garage workshop, double garage, carport room, storage garage]
  domain: workshop
  area: {min: 15, typical: 30, max: 70}
  height: 2.6
  essential:
  - {category: wire_shelving, count: 1, max: 4}
  - {category: workbench, count: 1}
  - {category: storage_bin, count: 3, max: 12}
  - {category: bicycle, count: 1, max: 3}
  optional:
  - {category: lawn_mower, count: 1}
  - {category: tool_chest, count: 1}
  - {category: pegboard, count: 1}
  - {category: stepladder, count: 1}
  - {category: chest_freezer, count: 1}
  - {category: trash_can, count: 1, max: 3}
  - {category: recycling_bin, count: 1}
  - {category: air_compressor, count: 1}
  - {category: shop_vac, count: 1}
  templates:
  - {arrangement: along_walls, objects: [wire_shelving, workbench, tool_chest, chest_freezer]}
  - {arrangement: corner, objects: [bicycle, lawn_mower]}
  zones:
  - {name: storage, location: shelving along the side walls}
  - {name: parking, location: the open middle}
- name: pottery studio
  synonyms: [ceramics studio, pottery room, ceramic studio, clay studio, pottery workshop, pottery class]
  domain: workshop
  area: {min: 15, typical: 40, max: 120}
  height: 3.0
  people: 6
  essential:
  - {category: pottery_wheel, per_person: 0.7, min: 1, max: 12}
  - {category: tall_stool, per_person: 1.0, min: 1, max: 12}
  - {category: kiln, count: 1}
  - {category: reading_table, count: 1, max: 3}
  - {category: wire_shelving, count: 2, max: 6}
  - {category: commercial_sink, count: 1}
  optional:
  - {category: bucket, count: 2, max: 8}
  - {category: storage_bin, count: 2, max: 8}
  - {category: vase, count: 4, max: 20}
  - {category: bowl, count: 4, max: 20}
  - {category: coat_hook, count: 1}
  templates:
  - {arrangement: rows_facing_front, objects: [pottery_wheel, tall_stool]}
  - {arrangement: along_walls, objects: [wire_shelving, commercial_sink, kiln]}
  zones:
  - {name: wheels, location: wheels in a row with stools}
  - {name: drying, location: shelves of drying pots along a wall}
  - {name: kiln, location: kiln in a corner away from the door}
- name: sewing room
  synonyms: [sewing studio, sewing workshop, tailor's shop, tailor shop, tailors, dressmaker's studio, alterations shop, quilting room]
  domain: workshop
  area: {min: 8, typical: 16, max: 60}
  height: 2.7
  people: 2
  essential:
  - {category: sewing_table, count: 1, max: 6}
  - {category: sewing_machine, count: 1, max: 6}
  - {category: chair, count: 1, max: 6}
  - {category: dress_form, count: 1, max: 3}
  - {category: ironing_board, count: 1}
  optional:
  - {category: reading_table, count: 1}
  - {category: shelving_unit, count: 1, max: 3}
  - {category: clothing_rack, count: 1}
  - {category: floor_mirror, count: 1}
  - {category: storage_bin, count: 2, max: 6}
  - {category: floor_lamp, count: 1}
  - {category: basket, count: 2}
  templates:
  - {arrangement: along_walls, objects: [sewing_table, sewing_machine, shelving_unit]}
  - {arrangement: center, objects: [reading_table]}
  zones:
  - {name: machines, location: sewing tables by the window}
  - {name: cutting, location: a large table in the middle}
  - {name: fitting, location: dress form and mirror in a corner}
- name: recording studio
  synonyms: [music studio, home studio, sound studio, podcast studio, recording room, control room, mixing room, studio control room, rehearsal studio]
  domain: leisure
  area: {min: 10, typical: 25, max: 100}
  height: 2.8
  people: 3
  essential:
  - {category: desk, count: 1}
  - {category: mixing_console, count: 1}
  - {category: office_chair, count: 1, max: 3}
  - {category: floor_speaker, count: 2}
  - {category: acoustic_panel, count: 4, max: 16}
  - {category: microphone_stand, count: 1, max: 6}
  optional:
  - {category: drum_kit, count: 1}
  - {category: guitar, count: 1, max: 4}
  - {category: amplifier, count: 1, max: 3}
  - {category: digital_piano, count: 1}
  - {category: headphones, count: 2, max: 6}
  - {category: monitor, count: 1, max: 3}
  - {category: sofa, count: 1}
  - {category: server_rack, count: 1}
  templates:
  - {arrangement: front_wall, objects: [mixing_console, office_chair, floor_speaker]}
  - {arrangement: along_walls, objects: [acoustic_panel]}
  - {arrangement: corner, objects: [drum_kit, microphone_stand]}
  zones:
  - {name: control, location: console facing the speakers on the front wall}
  - {name: live, location: instruments and microphones in the rest of the room}
