# Object types of gyms, yoga and dance studios, spas, game rooms and home cinemas: see docs/knowledge.md.
objects:
- name: elliptical
  kind: floor
  synonyms: [elliptical trainer, cross trainer, elliptical machine, cross-trainer, elliptical cross trainer]
  size: {min: [0.6, 1.5, 1.5], typical: [0.7, 1.7, 1.8], max: [0.8, 1.9, 2.1]}
  roles: [exercise]
  shape: {family: fitness, params: {form: elliptical}}
- name: cable_machine
  kind: floor
  synonyms: [cable crossover, cable station, multi gym, multigym, cable crossover machine, functional trainer]
  size: {min: [1.2, 2.0, 0.8], typical: [2.0, 2.2, 1.0], max: [3.5, 2.4, 1.5]}
  against_wall: true
  roles: [exercise]
  shape: {family: fitness, params: {form: cable}}
- name: squat_rack
  kind: floor
  synonyms: [power rack, power cage, squat cage, squat stand, weight rack cage]
  size: {min: [1.1, 2.0, 1.0], typical: [1.3, 2.2, 1.3], max: [1.5, 2.4, 1.6]}
  roles: [exercise]
  shape: {family: fitness, params: {form: power_rack}}
- name: dumbbell
  kind: small
  synonyms: [dumbbells, hand weight, hand weights, free weight, free weights]
  plurals: [dumbbells]
  size: {min: [0.2, 0.07, 0.07], typical: [0.35, 0.13, 0.13], max: [0.45, 0.22, 0.22]}
  surfaces: [dumbbell_rack, role:floor_covering, weight_bench]
  roles: [exercise, stackable]
  shape: {family: fitness, params: {form: dumbbell}}
- name: kettlebell
  kind: small
  synonyms: [kettle bell, kettlebells, girya]
  size: {min: [0.15, 0.2, 0.12], typical: [0.2, 0.28, 0.16], max: [0.28, 0.38, 0.22]}
  surfaces: [role:floor_covering, dumbbell_rack]
  roles: [exercise]
  front: none
  shape: {family: fitness, params: {form: kettlebell}}
- name: exercise_ball
  kind: floor
  synonyms: [yoga ball, swiss ball, stability ball, gym ball, fitness ball, balance ball, pilates ball]
  size: {min: [0.45, 0.45, 0.45], typical: [0.65, 0.65, 0.65], max: [0.85, 0.85, 0.85]}
  roles: [exercise, seat]
  front: none
  shape: {family: orb, params: {form: exercise_ball, color: blue}}
- name: plyo_box
  kind: floor
  synonyms: [plyometric box, jump box, box jump box, plyo boxes]
  size: {min: [0.4, 0.3, 0.5], typical: [0.6, 0.5, 0.75], max: [0.75, 0.75, 0.9]}
  has_surface: true
  roles: [exercise]
  shape: {family: fitness, params: {form: plyo_box}}
- name: aerobic_step
  kind: floor
  synonyms: [step platform, exercise step, fitness step, step board, stepper board]
  size: {min: [0.6, 0.1, 0.3], typical: [0.8, 0.2, 0.35], max: [1.1, 0.3, 0.45]}
  roles: [exercise]
  shape: {family: fitness, params: {form: step, color: blue}}
- name: stair_climber
  kind: floor
  synonyms: [stair stepper, step machine, stairmaster, stepper machine]
  size: {min: [0.6, 1.4, 0.9], typical: [0.8, 1.6, 1.2], max: [1.0, 2.1, 1.6]}
  roles: [exercise]
  shape: {family: fitness, params: {form: stepper}}
- name: ballet_barre
  kind: floor
  synonyms: [barre, dance barre, ballet bar, freestanding barre, portable barre]
  size: {min: [1.2, 0.9, 0.25], typical: [2.0, 1.1, 0.3], max: [4.0, 1.2, 0.5]}
  against_wall: true
  roles: [exercise]
  shape: {family: rail_frame, params: {form: barre}}
- name: meditation_cushion
  kind: floor
  synonyms: [zafu, yoga cushion, meditation pillow]
  size: {min: [0.3, 0.1, 0.3], typical: [0.38, 0.15, 0.38], max: [0.7, 0.25, 0.7]}
  roles: [seat, textile]
  front: none
  shape: {family: soft_goods, params: {form: round_cushion}}
- name: yoga_block
  kind: small
  synonyms: [yoga brick, yoga blocks, foam block, cork block]
  size: {min: [0.2, 0.07, 0.12], typical: [0.23, 0.1, 0.15], max: [0.25, 0.12, 0.18]}
  surfaces: [yoga_mat, role:floor_covering, role:storage]
  roles: [exercise, stackable]
  shape: {family: soft_goods, params: {form: block, color: purple}}
- name: foosball_table
  kind: floor
  synonyms: [foosball, table football, table soccer, foosball machine, babyfoot]
  size: {min: [1.1, 0.85, 0.65], typical: [1.4, 0.95, 0.75], max: [1.6, 1.0, 1.0]}
  roles: [game, table_like]
  shape: {family: worktable, params: {base: legs, game: foosball}}
- name: air_hockey_table
  kind: floor
  synonyms: [air hockey, air hockey machine, air-hockey table]
  size: {min: [1.5, 0.75, 0.8], typical: [2.1, 0.8, 1.1], max: [2.5, 0.85, 1.35]}
  roles: [game, table_like]
  shape: {family: worktable, params: {base: legs, game: air_hockey}}
- name: poker_table
  kind: floor
  synonyms: [poker tables, texas hold'em table, oval poker table]
  size: {min: [1.2, 0.72, 0.9], typical: [2.4, 0.76, 1.2], max: [3.0, 0.8, 1.4]}
  has_surface: true
  roles: [game, table_like]
  parent: table
  companions:
  - {category: chair, motif: surround}
  shape: {family: worktable, params: {base: pedestal, game: poker, shape: oval}}
- name: arcade_machine
  kind: floor
  synonyms: [arcade cabinet, arcade game, video arcade machine, retro arcade machine, arcade games, arcade cabinets]
  size: {min: [0.6, 1.6, 0.7], typical: [0.7, 1.75, 0.85], max: [0.9, 2.0, 1.0]}
  against_wall: true
  roles: [game, electronics]
  shape: {family: cabinet_machine, params: {form: arcade}}
- name: pinball_machine
  kind: floor
  synonyms: [pinball, pinball table, pinball game, flipper machine]
  size: {min: [0.65, 1.8, 1.2], typical: [0.75, 1.9, 1.4], max: [0.8, 2.0, 1.5]}
  against_wall: true
  roles: [game, electronics]
  shape: {family: cabinet_machine, params: {form: pinball, color: blue}}
- name: jukebox
  kind: floor
  synonyms: [juke box, record jukebox, jukeboxes]
  size: {min: [0.6, 1.2, 0.5], typical: [0.8, 1.5, 0.6], max: [1.0, 1.7, 0.75]}
  against_wall: true
  roles: [electronics, decor]
  shape: {family: cabinet_machine, params: {form: jukebox}}
- name: claw_machine
  kind: floor
  synonyms: [claw crane, crane game, prize machine, claw game, crane machine]
  size: {min: [0.7, 1.7, 0.7], typical: [0.8, 1.9, 0.9], max: [1.2, 2.2, 1.2]}
  against_wall: true
  roles: [game, electronics]
  shape: {family: cabinet_machine, params: {form: claw, color: pink}}
- name: popcorn_machine
  kind: floor
  synonyms: [popcorn maker, popcorn cart, popcorn popper, popcorn stand]
  size: {min: [0.5, 1.4, 0.4], typical: [0.7, 1.65, 0.55], max: [0.9, 1.9, 0.7]}
  roles: [appliance]
  shape: {family: cabinet_machine, params: {form: popcorn}}
- name: gaming_chair
  kind: floor
  synonyms: [gaming chair, racing chair, esports chair, game chair]
  size: {min: [0.6, 1.2, 0.6], typical: [0.68, 1.3, 0.68], max: [0.75, 1.45, 0.75]}
  roles: [seat]
  parent: office_chair
  shape: {family: seat, params: {base: swivel, back: high, arms: padded, headrest: true, upholstered: true}}
- name: director_chair
  kind: floor
  synonyms: [director's chair, directors chair, folding canvas chair]
  size: {min: [0.5, 0.85, 0.45], typical: [0.58, 0.9, 0.52], max: [0.65, 1.2, 0.6]}
  roles: [seat]
  parent: chair
  shape: {family: seat, params: {base: x, back: canvas, arms: wood}}
- name: folding_chair
  kind: floor
  synonyms: [folding chairs, fold-up chair, camp chair, event chair, portable chair]
  size: {min: [0.4, 0.75, 0.45], typical: [0.45, 0.8, 0.5], max: [0.5, 0.9, 0.6]}
  roles: [seat, stackable]
  parent: chair
  shape: {family: seat, params: {base: folding, back: panel, material: metal}}
- name: folding_table
  kind: floor
  synonyms: [folding tables, fold-up table, portable table, camping table]
  size: {min: [0.8, 0.7, 0.6], typical: [1.8, 0.74, 0.75], max: [2.4, 0.76, 0.9]}
  has_surface: true
  roles: [table_like]
  parent: table
  shape: {family: worktable, params: {base: frame, top: laminate, top_t: 0.04}}
- name: sauna_bench
  kind: floor
  synonyms: [sauna seat, sauna benches, spa bench, slatted bench]
  size: {min: [1.0, 0.4, 0.45], typical: [1.8, 0.45, 0.55], max: [3.0, 0.9, 1.2]}
  against_wall: true
  roles: [seat]
  parent: bench
  shape: {family: row_seating, params: {form: bleachers, tiers: 2, material: wood}}
- name: hot_tub
  kind: floor
  synonyms: [jacuzzi, spa tub, whirlpool bath, whirlpool tub, hot tubs]
  size: {min: [1.5, 0.7, 1.5], typical: [2.1, 0.9, 2.1], max: [2.5, 1.0, 2.5]}
  roles: [plumbing]
  shape: {family: container, params: {form: hot_tub}}
- name: towel_cabinet
  kind: floor
  synonyms: [towel shelf, towel rack shelf, linen cabinet, towel shelves]
  size: {min: [0.4, 0.9, 0.35], typical: [0.6, 1.4, 0.45], max: [0.9, 2.0, 0.6]}
  against_wall: true
  roles: [storage, textile]
  parent: cabinet
  shape: {family: rack, params: {frame: panel, back: panel, levels: 5, items: towels}}
- name: recliner_sofa
  kind: floor
  synonyms: [reclining sofa, home theater sofa, home cinema sofa, theater recliner, cinema recliner]
  size: {min: [1.6, 0.9, 0.9], typical: [2.0, 1.0, 1.0], max: [3.0, 1.1, 1.1]}
  against_wall: true
  roles: [seat]
  parent: sofa
  shape: {family: sofa, params: {seats: 3}}
