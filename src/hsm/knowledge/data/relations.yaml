# The relation vocabulary of hsm: every spatial relation the planner, the motifs, the layout solver
# and the evaluator know, and the English phrases that name it.
#
# Loaded and validated by hsm.relations.names (pydantic); the geometry of each relation is
# hsm.relations.geometry and docs/conventions.md ("Spatial relations").
#
# Per relation:
#   kind      object: "subject REL reference" between two objects; ternary: two references
#             ("between B and C"); room: the reference is the room (a wall, the floor, the ceiling,
#             a door or a window).
#   side      for side relations, the side of the reference's frame (left = its local -X, as seen by
#             someone facing its front; front = its local +Z; top = +Y).
#   inverse   the relation that holds with subject and reference swapped, when there is one.
#   element   room relations only: the architectural element (wall, door, window, floor, ceiling).
#   base      room relations only: the object relation it is to that element (next_to_window: next_to).
#   symmetric "A rel B" implies "B rel A" (distance relations).
#   aliases   identifier spellings accepted for the name (annotation files, model answers).
#   phrases   English phrases that name the relation and take the reference after them, lower case
#             ("to the left of" the bed). "(a|b)" expands to each choice. A phrase prefixed "~" is
#             reversed: its grammatical subject is the reference ("a bed flanked by two nightstands":
#             the nightstands are on each side of the bed).
#   bare      phrases whose reference is implied (the object just named, "it"): "to the left",
#             "on each side", "nearby".
#   summary   one line: the geometric definition (metres, SceneEval's thresholds).

relations:
  # --- distance --------------------------------------------------------------------------------
  next_to:
    kind: object
    symmetric: true
    aliases: [beside, adjacent_to, next, by]
    phrases: ["next to", "right next to", "beside", "besides", "right beside", "alongside", "adjacent to",
              "close to", "by", "side by side with", "at the side of", "to the side of", "at"]
    bare: ["next to it", "next to them", "beside it", "beside them"]
    summary: "distance between the two boxes up to 0.5 m (SceneEval next_to; verdict below 0.794 m)"
  near:
    kind: object
    symmetric: true
    aliases: [nearby, close]
    phrases: ["near", "near to", "not far from", "in the vicinity of", "within reach of"]
    bare: ["nearby", "close by"]
    summary: "box distance 0.5-1.5 m (SceneEval near; verdict 0.206-1.794 m)"
  far:
    kind: object
    symmetric: true
    aliases: [far_from, away_from, distant]
    phrases: ["far from", "far away from", "away from", "distant from", "at a distance from"]
    summary: "box distance at least 4 m (SceneEval far; verdict above 3.706 m)"
  across_from:
    kind: object
    symmetric: true
    aliases: [opposite, across, opposite_of, opposite_to]
    phrases: ["across from", "across the room from", "opposite", "opposite to", "opposite of",
              "on the opposite side of", "on the other side of"]
    summary: "box distance 1.5-4 m (SceneEval across_from; verdict 1.206-4.294 m)"

  # --- sides of the reference's frame ----------------------------------------------------------
  left_of:
    kind: object
    side: left
    inverse: right_of
    aliases: [left, left_side_of, to_the_left_of]
    phrases: ["left of", "to the left of", "on the left of", "on the left side of", "at the left of",
              "at the left side of", "on the left-hand side of", "to the left-hand side of",
              "on the left hand side of"]
    bare: ["to the left", "on the left", "on its left", "to its left", "on the left side", "at the left"]
    summary: "most of the subject lies beyond the reference's left face (its local -X, seen facing its front), within 1.25x its half depth and half height (SceneEval side_of left)"
  right_of:
    kind: object
    side: right
    inverse: left_of
    aliases: [right, right_side_of, to_the_right_of]
    phrases: ["right of", "to the right of", "on the right of", "on the right side of", "at the right of",
              "at the right side of", "on the right-hand side of", "to the right-hand side of",
              "on the right hand side of"]
    bare: ["to the right", "on the right", "on its right", "to its right", "on the right side", "at the right"]
    summary: "most of the subject lies beyond the reference's right face (its local +X, seen facing its front), within 1.25x its half depth and half height (SceneEval side_of right)"
  in_front_of:
    kind: object
    side: front
    inverse: behind
    aliases: [front, front_of, in_front]
    phrases: ["in front of", "at the front of", "at the foot of", "at the end of"]
    bare: ["in front", "at the front", "at the foot", "at its foot", "at the end"]
    summary: "most of the subject lies beyond the reference's front face (its local +Z), within 1.25x its half width and half height (SceneEval side_of front)"
  behind:
    kind: object
    side: back
    inverse: in_front_of
    aliases: [back, back_of, in_back_of, behind_of]
    phrases: ["behind", "in back of", "at the back of", "at the rear of", "to the back of"]
    bare: ["at the back", "at the rear", "behind it", "behind them"]
    summary: "most of the subject lies beyond the reference's back face (its local -Z), within 1.25x its half width and half height (SceneEval side_of back)"
  side_of:
    kind: object
    aliases: [side, at_side_of, beside_of]
    phrases: ["on the side of", "on one side of", "along one side of", "along the side of", "along each side of",
              "on each long side of", "on the long side of", "on the short side of", "along", "at one end of"]
    bare: ["on each long side", "on both long sides", "on each short side", "on either long side",
           "along each long side", "along both long sides", "along one side", "on one side", "along the side",
           "along each side", "along its side", "along one long side", "on one long side", "along the long side"]
    summary: "at one of the reference's four sides in the floor plane: left_of, right_of, in_front_of or behind (SceneEval side_of, the side chosen)"
  on_each_side:
    kind: object
    aliases: [each_side, either_side, flanking, both_sides]
    phrases: ["on each side of", "on either side of", "on both sides of", "at each end of", "at either end of",
              "either side of", "flanking", "~flanked by"]
    bare: ["on each side", "on either side", "on both sides", "at each end", "at either end"]
    summary: "subjects on two opposite sides of the reference: left and right (one subject: left_of or right_of), or front and back"

  # --- vertical ---------------------------------------------------------------------------------
  on_top:
    kind: object
    aliases: ["on", on_top_of, ontop, atop, upon, resting_on]
    phrases: ["on", "on top of", "on the top of", "onto", "atop", "upon", "resting on", "sitting on",
              "standing on", "placed on", "lying on", "set on", "~holding", "~topped with", "~displaying"]
    bare: ["on top", "on it", "on them"]
    summary: "most of the subject lies above the reference's top within its footprint (SceneEval on_top), or rests on one of its inner shelves (SceneEval inside_of, above its bottom)"
  inside_of:
    kind: object
    aliases: [inside, "in", within, into]
    phrases: ["in", "inside", "inside of", "within", "into", "stored in", "kept in", "~containing",
              "~filled with", "~full of", "~stocked with"]
    summary: "most of the subject lies inside the reference's box (SceneEval inside_of)"
  above:
    kind: object
    side: top
    inverse: under
    aliases: [over, above_of]
    phrases: ["above", "over", "hanging above", "hanging over", "mounted above", "directly above", "high above",
              "suspended above", "suspended over"]
    summary: "most of the subject lies above the reference's top, within 1.25x its half width and half depth (SceneEval side_of top)"
  under:
    kind: object
    side: bottom
    inverse: above
    aliases: [below, beneath, underneath]
    phrases: ["under", "underneath", "beneath", "below", "directly under", "directly below"]
    summary: "most of the subject lies below the reference's bottom, within 1.25x its half width and half depth (SceneEval side_of bottom)"

  # --- orientation, centring, groups --------------------------------------------------------------
  face_to:
    kind: object
    aliases: [facing, faces, face, face_towards, facing_towards]
    phrases: ["facing", "faces", "face", "facing towards", "facing toward", "turned towards", "turned toward",
              "oriented towards", "oriented toward", "pointing at", "pointed at", "looking at", "aimed at"]
    summary: "rays along the subject's front from inside its box hit the reference, and their mean hit point lies within 15 degrees of the front (SceneEval face_to, max deviation 30 degrees)"
  face_same_as:
    kind: object
    aliases: [same_facing, parallel_to]
    phrases: ["facing the same way as", "facing the same direction as", "in the same orientation as"]
    summary: "same yaw as the reference (within 1 degree); layout only"
  center_aligned:
    kind: object
    aliases: [centre_aligned, aligned, aligned_with, center_alignment]
    phrases: ["aligned with", "lined up with", "in line with", "centered with", "centred with"]
    summary: "centres within 5 cm along one of the reference's axes; layout only"
  middle_of:
    kind: object
    aliases: [center_of, centre_of, in_the_middle_of, centered_on, centred_on]
    phrases: ["in the middle of", "in the center of", "in the centre of", "at the center of", "at the centre of",
              "centered on", "centred on", "centered under", "centred under", "centered over", "centred over",
              "centered in front of", "centred in front of"]
    summary: "centres within 0.294 m in the floor plane (SceneEval middle_of, Gaussian sigma 0.25 above 0.5); with two references it means between"
  between:
    kind: ternary
    aliases: [in_between, midway]
    phrases: ["between", "in between", "in-between", "halfway between", "sandwiched between", "~separated by"]
    summary: "the subject's centre within 0.294 x |BC| of the midpoint of B and C (hsm's own; SceneEval has no between)"
  surround:
    kind: object
    aliases: [around, surrounding, surrounded_by, encircle, encircling]
    phrases: ["around", "surrounding", "encircling", "circling", "all around", "ringing", "circularly around",
              "circularly surrounding", "~surrounded by", "~encircled by", "~ringed by"]
    summary: "at least three subjects evenly around the reference: SceneEval surround score (distance and angle deviations) above 0.5"

  # --- the room ---------------------------------------------------------------------------------
  against_wall:
    kind: room
    element: wall
    aliases: [against, against_the_wall, backed_against_wall]
    phrases: ["against (the|a|one|another|the far|the back|the side|the opposite|each|the long|the short) wall",
              "against the walls", "along (the|a|one|another|the far|the back|the side|the opposite) wall",
              "flush against the wall", "backed against the wall", "up against the wall", "against the wall"]
    summary: "in front of a wall and within 0.3 m of it (SceneEval against_wall; verdict below 0.3 + 0.118 m)"
  on_wall:
    kind: room
    element: wall
    aliases: ["on", mounted_on_wall, wall_mounted, on_the_wall, hanging_on_wall]
    phrases: ["on (the|a|one|another|the far|the back|the side|the opposite|each) wall", "on the walls",
              "mounted on (the|a) wall", "hanging on (the|a) wall", "hung on (the|a) wall", "wall-mounted",
              "wall mounted", "on the wall"]
    summary: "in front of a wall and within 1 cm of it (SceneEval on_wall; verdict below 0.01 + 0.0118 m)"
  corner_of_room:
    kind: room
    element: wall
    aliases: [in_corner, corner, in_the_corner, cornered]
    phrases: ["in (the|a|one|another|the far|each) corner", "in the corner of the room", "in a corner of the room",
              "tucked in the corner", "tucked into the corner", "into the corner", "at the corner"]
    summary: "inside the room and within 0.8 m of two roughly perpendicular walls (SceneEval corner_of_room)"
  middle_of_room:
    kind: room
    element: floor
    aliases: [center_of_room, centre_of_room, in_the_middle_of_the_room, centered_in_room, centred, middle_of,
              middle, center, centre]
    phrases: ["in the middle of the room", "in the center of the room", "in the centre of the room",
              "at the center of the room", "at the centre of the room", "in the middle", "in the center",
              "in the centre", "centered in the room", "centred in the room", "in the middle of the floor"]
    bare: ["centered", "centred"]
    summary: "centre close to the floor's centre: SceneEval middle_of_room (Gaussian whose width grows with the object and the room) above 0.5"
  next_to_window:
    kind: room
    element: window
    base: next_to
    aliases: [by_window, near_window, next_to_the_window]
    phrases: ["(by|next to|near|beside|under|below|in front of|close to|at) the window",
              "(by|next to|near|beside|under|below|in front of|close to|at) a window", "by the windows"]
    summary: "within 0.5 m of a window opening (SceneEval next_to window; verdict below 0.794 m)"
  next_to_door:
    kind: room
    element: door
    base: next_to
    aliases: [by_door, near_door, next_to_the_door]
    phrases: ["(by|next to|near|beside|close to|at) the door", "(by|next to|near|beside|close to|at) the entrance",
              "(by|next to|near|beside|close to) the doorway"]
    summary: "within 0.5 m of a door opening (SceneEval next_to door; verdict below 0.794 m)"
  hang_from_ceiling:
    kind: room
    element: ceiling
    aliases: [on_ceiling, hanging_from_ceiling, ceiling_mounted, hang, hanging, hang_from]
    phrases: ["hanging from the ceiling", "hangs from the ceiling", "hung from the ceiling", "hang from the ceiling",
              "suspended from the ceiling", "on the ceiling", "ceiling-mounted", "ceiling mounted",
              "mounted on the ceiling", "from the ceiling"]
    bare: ["hanging", "hangs"]
    summary: "top within 1 cm of the ceiling (SceneEval hang_from_ceiling; verdict below 0.01 + 0.035 m)"
  inside_room:
    kind: room
    element: floor
    aliases: [in_room, in_the_room]
    phrases: []
    summary: "most of the object's box lies over the floor polygon (SceneEval inside_room)"
