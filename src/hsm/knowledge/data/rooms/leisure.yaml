# Room types of gyms, studios, spas and game rooms (see docs/knowledge.md for the format).
rooms:
- name: fitness center
  synonyms: [fitness centre, health club, gym floor, commercial gym, weight room, weights room, fitness studio, sports club gym, crossfit box, training room]
  domain: sport
  area: {min: 50, typical: 150, max: 1000}
  height: 3.5
  people: 15
  essential:
  - {category: treadmill, count: 2, max: 12}
  - {category: exercise_bike, count: 2, max: 12}
  - {category: elliptical, count: 1, max: 8}
  - {category: squat_rack, count: 1, max: 4}
  - {category: weight_bench, count: 2, max: 8}
  - {category: dumbbell_rack, count: 1, max: 3}
  - {category: mirror, count: 2, max: 8}
  optional:
  - {category: rowing_machine, count: 1, max: 6}
  - {category: cable_machine, count: 1, max: 3}
  - {category: stair_climber, count: 1, max: 4}
  - {category: punching_bag, count: 1, max: 4}
  - {category: kettlebell, count: 2, max: 10}
  - {category: exercise_ball, count: 1, max: 6}
  - {category: yoga_mat, count: 2, max: 10}
  - {category: plyo_box, count: 1, max: 4}
  - {category: water_cooler, count: 1}
  - {category: tv, count: 1, max: 4}
  - {category: bench, count: 1, max: 3}
  - {category: locker, count: 2, max: 10}
  templates:
  - {arrangement: rows_facing_front, objects: [treadmill, exercise_bike, elliptical], params: {aisle: 1.0}}
  - {arrangement: along_walls, objects: [dumbbell_rack, mirror, cable_machine]}
  - {arrangement: islands, objects: [squat_rack, weight_bench]}
  zones:
  - {name: cardio, location: rows of machines facing the windows or screens}
  - {name: free weights, location: racks and benches by the mirrored wall}
- name: yoga studio
  synonyms: [yoga room, pilates studio, meditation room, meditation studio, yoga class, yoga space, wellness studio]
  domain: sport
  area: {min: 20, typical: 50, max: 200}
  height: 3.0
  people: 12
  essential:
  - {category: yoga_mat, per_person: 1.0, min: 4, max: 40}
  - {category: mirror, count: 1, max: 4}
  - {category: shelving_unit, count: 1, max: 2}
  optional:
  - {category: yoga_block, per_person: 1.0, max: 40}
  - {category: meditation_cushion, per_person: 0.5, max: 20}
  - {category: exercise_ball, count: 2, max: 8}
  - {category: plant, count: 2, max: 6}
  - {category: speaker, count: 1, max: 2}
  - {category: candle, count: 4, max: 12}
  - {category: bench, count: 1}
  templates:
  - {arrangement: grid, objects: [yoga_mat], params: {gap: 0.3}}
  - {arrangement: front_wall, objects: [mirror]}
  - {arrangement: along_walls, objects: [shelving_unit, bench]}
  zones:
  - {name: practice, location: mats in a grid facing the front}
  - {name: props, location: shelves of blocks and cushions by the door}
- name: dance studio
  synonyms: [ballet studio, dance hall, dance room, dance school, ballroom, rehearsal hall, studio for dance]
  domain: sport
  area: {min: 30, typical: 80, max: 300}
  height: 3.2
  people: 12
  essential:
  - {category: ballet_barre, count: 2, max: 6}
  - {category: mirror, count: 2, max: 6}
  - {category: speaker, count: 2, max: 4}
  - {category: bench, count: 1, max: 3}
  optional:
  - {category: piano, count: 1}
  - {category: shoe_rack, count: 1}
  - {category: coat_rack, count: 1}
  - {category: disco_ball, count: 1}
  - {category: water_cooler, count: 1}
  - {category: yoga_mat, count: 2, max: 12}
  templates:
  - {arrangement: along_walls, objects: [ballet_barre, mirror]}
  - {arrangement: reception_by_door, objects: [bench, shoe_rack, coat_rack]}
  zones:
  - {name: floor, location: a wide clear floor}
  - {name: barres, location: barres and mirrors along the long walls}
- name: spa
  synonyms: [day spa, spa room, massage room, massage studio, wellness center, wellness centre, beauty spa, treatment spa, sauna room]
  domain: leisure
  area: {min: 12, typical: 30, max: 200}
  height: 2.8
  people: 2
  essential:
  - {category: massage_table, count: 1, max: 6}
  - {category: salon_trolley, count: 1, max: 3}
  - {category: towel_cabinet, count: 1}
  - {category: rolling_stool, count: 1}
  optional:
  - {category: hot_tub, count: 1}
  - {category: sauna_bench, count: 1}
  - {category: pedicure_chair, count: 1, max: 3}
  - {category: manicure_table, count: 1}
  - {category: chaise_longue, count: 1, max: 4}
  - {category: candle, count: 3, max: 12}
  - {category: plant, count: 2, max: 6}
  - {category: room_divider, count: 1}
  - {category: towel, count: 4, max: 12}
  templates:
  - {arrangement: center, objects: [massage_table, rolling_stool, salon_trolley]}
  - {arrangement: along_walls, objects: [towel_cabinet, chaise_longue]}
  zones:
  - {name: treatment, location: massage table in the middle}
  - {name: relaxation, location: loungers along the walls}
- name: game room
  synonyms: [games room, recreation room, rec room, billiard room, billiards room, pool room, arcade, amusement arcade, family room games, game lounge, man cave]
  domain: leisure
  area: {min: 15, typical: 40, max: 200}
  height: 2.8
  people: 6
  essential:
  - {category: pool_table, count: 1}
  - {category: dartboard, count: 1}
  - {category: foosball_table, count: 1}
  - {category: sofa, count: 1}
  - {category: bar_stool, count: 2, max: 8}
  optional:
  - {category: air_hockey_table, count: 1}
  - {category: arcade_machine, count: 1, max: 8}
  - {category: pinball_machine, count: 1, max: 4}
  - {category: poker_table, count: 1}
  - {category: ping_pong_table, count: 1}
  - {category: bar_table, count: 1, max: 3}
  - {category: jukebox, count: 1}
  - {category: tv, count: 1}
  - {category: neon_sign, count: 1, max: 3}
  - {category: claw_machine, count: 1}
  - {category: bar_counter, count: 1}
  templates:
  - {arrangement: center, objects: [pool_table]}
  - {arrangement: along_walls, objects: [arcade_machine, pinball_machine, jukebox, sofa]}
  - {arrangement: islands, objects: [foosball_table, air_hockey_table, poker_table]}
  zones:
  - {name: pool, location: pool table in the middle with cue space around it}
  - {name: games, location: machines and tables along the walls}
  - {name: lounge, location: sofa and TV in a corner}
- name: home cinema
  synonyms: [home theater, home theatre, media room, screening room, movie room, cinema room, private cinema, home movie theater]
  domain: home
  prefer: {monitor: projector_screen}   # "a large screen" here is a projection screen
  area: {min: 12, typical: 25, max: 60}
  height: 2.7
  people: 6
  essential:
  - {category: projector_screen, count: 1}
  - {category: projector, count: 1}
  - {category: recliner_sofa, count: 1, max: 3}
  - {category: floor_speaker, count: 2, max: 4}
  - {category: acoustic_panel, count: 2, max: 12}
  optional:
  - {category: theater_seat, count: 4, max: 12}
  - {category: popcorn_machine, count: 1}
  - {category: side_table, count: 2, max: 4}
  - {category: rug, count: 1}
  - {category: soundbar, count: 1}
  - {category: minibar, count: 1}
  - {category: ceiling_speaker, count: 2, max: 6}
  templates:
  - {arrangement: front_wall, objects: [projector_screen, floor_speaker]}
  - {arrangement: rows_facing_front, objects: [recliner_sofa, theater_seat], params: {aisle: 0.8}}
  zones:
  - {name: screen, location: screen on the front wall}
  - {name: seating, location: rows of seats facing the screen}
- name: locker room
  synonyms: [changing room, changing rooms, locker rooms, dressing room gym, gym changing room, cloakroom with lockers]
  domain: sport
  area: {min: 10, typical: 30, max: 150}
  height: 2.8
  people: 10
  essential:
  - {category: locker, per_person: 0.3, min: 2, max: 30}
  - {category: bench, per_person: 0.2, min: 1, max: 10}
  - {category: mirror, count: 1, max: 4}
  optional:
  - {category: hand_dryer, count: 1}
  - {category: hair_dryer, count: 1, max: 4}
  - {category: trash_can, count: 1}
  - {category: towel, count: 4, max: 12}
  - {category: sink, count: 1, max: 4}
  - {category: coat_hook, count: 2, max: 8}
  templates:
  - {arrangement: along_walls, objects: [locker, mirror]}
  - {arrangement: islands, objects: [bench]}
  zones:
  - {name: lockers, location: banks of lockers along the walls}
  - {name: benches, location: benches down the middle}
