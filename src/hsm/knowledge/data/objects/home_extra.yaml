# Object types of homes beyond the basics (floor.yaml, small.yaml, wall.yaml, ceiling.yaml): see docs/knowledge.md.
objects:
# --- living room, bedroom
- name: ottoman
  kind: floor
  synonyms: [pouf, pouffe, hassock, footrest, foot rest, upholstered footstool]
  size: {min: [0.35, 0.3, 0.35], typical: [0.55, 0.42, 0.55], max: [1.0, 0.5, 0.8]}
  has_surface: true
  roles: [seat]
  front: none
  parent: stool
  density: 90
  shape: {family: soft_goods, params: {form: pouf}}
- name: chaise_longue
  kind: floor
  synonyms: [chaise lounge, chaise]
  size: {min: [0.6, 0.7, 1.4], typical: [0.75, 0.85, 1.7], max: [0.95, 1.0, 2.0]}
  roles: [seat]
  parent: sofa
  shape: {family: seat, params: {base: legs, back: upholstered, upholstered: true, seat_h: 0.4}}
- name: daybed
  kind: floor
  synonyms: [day bed]
  size: {min: [1.8, 0.7, 0.8], typical: [2.0, 0.9, 0.95], max: [2.2, 1.1, 1.1]}
  against_wall: true
  has_surface: true
  roles: [bed, seat]
  parent: bed
  companions:
  - {category: pillow}
  shape: {family: bed_frame, params: {form: daybed}}
- name: futon
  kind: floor
  synonyms: [futon sofa, futon couch]
  size: {min: [1.6, 0.7, 0.8], typical: [1.9, 0.85, 0.95], max: [2.1, 1.0, 1.2]}
  against_wall: true
  roles: [seat, bed]
  parent: sofa
  shape: {family: bed_frame, params: {form: futon}}
- name: sofa_bed
  kind: floor
  synonyms: [sofa bed, sofa-bed, sleeper sofa, pull-out sofa, pull out couch]
  size: {min: [1.6, 0.75, 0.85], typical: [2.0, 0.85, 0.95], max: [2.4, 1.0, 1.1]}
  against_wall: true
  roles: [seat, bed]
  parent: sofa
  shape: {family: sofa, params: {seats: 3}}
- name: canopy_bed
  kind: floor
  synonyms: [four-poster bed, four poster bed, four-poster, poster bed]
  size: {min: [1.2, 1.9, 2.0], typical: [1.7, 2.1, 2.2], max: [2.2, 2.4, 2.4]}
  against_wall: true
  has_surface: true
  roles: [bed]
  parent: bed
  companions:
  - {category: nightstand, motif: bed_setup}
  shape: {family: bed_frame, params: {form: canopy}}
- name: loft_bed
  kind: floor
  synonyms: [loft bed, high sleeper, cabin bed]
  size: {min: [0.95, 1.6, 1.95], typical: [1.05, 1.8, 2.05], max: [1.5, 2.0, 2.2]}
  against_wall: true
  roles: [bed]
  parent: bed
  shape: {family: bed_frame, params: {form: loft}}
- name: toddler_bed
  kind: floor
  synonyms: [toddler bed, junior bed, kids bed, child's bed]
  size: {min: [0.65, 0.45, 1.35], typical: [0.75, 0.6, 1.45], max: [0.9, 0.8, 1.7]}
  against_wall: true
  roles: [bed, baby]
  parent: bed
  shape: {family: bed_frame, params: {form: toddler}}
- name: mattress
  kind: floor
  synonyms: [floor mattress, spare mattress]
  size: {min: [0.8, 0.12, 1.8], typical: [1.4, 0.22, 1.95], max: [2.0, 0.35, 2.1]}
  has_surface: true
  roles: [bed]
  density: 90
  shape: {family: bed_frame, params: {form: mattress}}
- name: storage_chest
  kind: floor
  synonyms: [blanket chest, hope chest, trunk, storage trunk, blanket box]
  size: {min: [0.7, 0.4, 0.4], typical: [1.0, 0.5, 0.5], max: [1.4, 0.65, 0.65]}
  has_surface: true
  roles: [storage]
  parent: cabinet
  shape: {family: toy_chest, params: {material: wood}}
- name: floor_mirror
  kind: floor
  synonyms: [standing mirror, cheval mirror, full-length mirror, full length mirror, floor-length mirror]
  size: {min: [0.4, 1.4, 0.3], typical: [0.55, 1.7, 0.45], max: [0.9, 2.0, 0.6]}
  against_wall: true
  roles: [decor]
  density: 600
  shape: {family: rail_frame, params: {form: cheval}}
- name: room_divider
  kind: floor
  synonyms: [folding screen, privacy screen, partition screen, room screen, ward screen]
  size: {min: [1.2, 1.5, 0.3], typical: [1.6, 1.75, 0.45], max: [2.5, 1.9, 0.6]}
  roles: [decor]
  shape: {family: rail_frame, params: {form: folding_screen}}
- name: grandfather_clock
  kind: floor
  synonyms: [longcase clock, long-case clock, tall clock, floor clock]
  size: {min: [0.4, 1.7, 0.25], typical: [0.5, 2.0, 0.3], max: [0.65, 2.3, 0.4]}
  against_wall: true
  roles: [decor]
  density: 600
  shape: {family: casework, params: {rows: ["panel*2", "glass*2.5"], top: clock, base: plinth, handle: none, items: pendulum}}
- name: floor_cushion
  kind: floor
  synonyms: [floor pillow, sitting cushion, seat cushion]
  size: {min: [0.4, 0.08, 0.4], typical: [0.6, 0.15, 0.6], max: [0.9, 0.25, 0.9]}
  roles: [seat, textile]
  front: none
  shape: {family: soft_goods, params: {form: cushion}}
- name: magazine_rack
  kind: floor
  synonyms: [magazine holder, newspaper rack, magazine stand]
  size: {min: [0.3, 0.35, 0.2], typical: [0.45, 0.5, 0.3], max: [0.9, 1.4, 0.4]}
  roles: [storage]
  companions:
  - {category: magazine}
  shape: {family: rack, params: {frame: panel, levels: 2, items: magazines}}
- name: record_player
  kind: small
  synonyms: [turntable, record deck, phonograph, gramophone]
  size: {min: [0.35, 0.1, 0.3], typical: [0.45, 0.16, 0.36], max: [0.55, 0.25, 0.45]}
  surfaces: [role:storage, role:table_like]
  roles: [electronics]
  shape: {family: device, params: {form: record_player}}
- name: soundbar
  kind: small
  synonyms: [sound bar]
  size: {min: [0.5, 0.05, 0.07], typical: [0.9, 0.07, 0.1], max: [1.3, 0.12, 0.15]}
  surfaces: [tv_stand, role:storage]
  roles: [electronics]
  shape: {family: device, params: {form: soundbar}}
- name: floor_speaker
  kind: floor
  parent: speaker
  synonyms: [tower speaker, floorstanding speaker, floor-standing speaker, loudspeaker tower]
  size: {min: [0.18, 0.8, 0.22], typical: [0.25, 1.0, 0.3], max: [0.4, 1.3, 0.45]}
  against_wall: true
  roles: [electronics]
  shape: {family: speaker}
- name: smart_speaker
  kind: small
  synonyms: [smart speaker, voice assistant speaker, alexa, echo dot, google home]
  size: {min: [0.08, 0.08, 0.08], typical: [0.1, 0.15, 0.1], max: [0.15, 0.25, 0.15]}
  surfaces: [role:table_like, role:storage]
  roles: [electronics]
  front: none
  shape: {family: device, params: {form: smart_speaker}}
- name: radio
  kind: small
  synonyms: [radio set, transistor radio, clock radio]
  size: {min: [0.18, 0.1, 0.08], typical: [0.3, 0.18, 0.12], max: [0.45, 0.3, 0.2]}
  surfaces: [role:table_like, role:storage, counter]
  roles: [electronics]
  shape: {family: device, params: {form: radio}}
- name: desk_phone
  kind: small
  synonyms: [telephone, landline phone, landline, office phone, desk telephone]
  size: {min: [0.15, 0.06, 0.15], typical: [0.2, 0.08, 0.2], max: [0.26, 0.12, 0.25]}
  surfaces: [desk, role:table_like, reception_desk]
  roles: [electronics, office_supply]
  shape: {family: device, params: {form: desk_phone}}
- name: router
  kind: small
  synonyms: [wifi router, wi-fi router, wireless router, modem, internet router]
  size: {min: [0.15, 0.03, 0.1], typical: [0.25, 0.18, 0.15], max: [0.35, 0.25, 0.22]}
  surfaces: [role:storage, role:table_like]
  roles: [electronics]
  shape: {family: device, params: {form: router}}
- name: pc_tower
  kind: small
  synonyms: [computer tower, desktop tower, pc, cpu tower, pc case, desktop pc]
  size: {min: [0.17, 0.35, 0.35], typical: [0.2, 0.45, 0.45], max: [0.25, 0.6, 0.55]}
  surfaces: [desk, role:table_like]
  roles: [electronics]
  shape: {family: device, params: {form: pc_tower}}
- name: humidifier
  kind: small
  synonyms: [air humidifier, diffuser]
  size: {min: [0.12, 0.2, 0.12], typical: [0.2, 0.3, 0.2], max: [0.3, 0.45, 0.3]}
  surfaces: [role:table_like, role:storage]
  roles: [appliance]
  front: none
  shape: {family: device, params: {form: humidifier}}
- name: air_purifier
  kind: floor
  synonyms: [air cleaner, air filter unit]
  size: {min: [0.25, 0.4, 0.18], typical: [0.35, 0.6, 0.25], max: [0.5, 1.0, 0.35]}
  against_wall: true
  roles: [appliance]
  shape: {family: device, params: {form: air_purifier}}
- name: space_heater
  kind: floor
  synonyms: [heater, portable heater, electric heater, fan heater]
  size: {min: [0.2, 0.25, 0.15], typical: [0.35, 0.45, 0.2], max: [0.6, 0.7, 0.3]}
  roles: [appliance]
  shape: {family: device, params: {form: space_heater}}
- name: standing_fan
  kind: floor
  synonyms: [pedestal fan, floor fan, stand fan, oscillating fan]
  size: {min: [0.35, 0.9, 0.3], typical: [0.45, 1.3, 0.4], max: [0.6, 1.5, 0.55]}
  roles: [appliance]
  shape: {family: pole_stand, params: {base: disc, head: fan, color: white}}
- name: desk_fan
  kind: small
  synonyms: [table fan, desktop fan]
  size: {min: [0.2, 0.25, 0.15], typical: [0.3, 0.38, 0.22], max: [0.4, 0.5, 0.3]}
  surfaces: [role:table_like, role:storage]
  roles: [appliance]
  shape: {family: device, params: {form: desk_fan, color: white}}
- name: vacuum_cleaner
  kind: floor
  synonyms: [vacuum, hoover, upright vacuum, hoover vacuum]
  size: {min: [0.25, 0.9, 0.22], typical: [0.3, 1.1, 0.3], max: [0.4, 1.25, 0.4]}
  roles: [appliance, cleaning]
  shape: {family: machine, params: {form: vacuum}}
- name: ironing_board
  kind: floor
  synonyms: [ironing table]
  size: {min: [1.1, 0.7, 0.3], typical: [1.3, 0.85, 0.38], max: [1.5, 0.95, 0.45]}
  has_surface: true
  roles: [cleaning, table_like]
  shape: {family: worktable, params: {base: xlegs, shape: taper, top: laminate, top_t: 0.02}}
- name: drying_rack
  kind: floor
  synonyms: [clothes drying rack, clothes horse, airer, clothes airer, laundry rack]
  size: {min: [0.6, 0.8, 0.45], typical: [1.0, 1.0, 0.6], max: [1.6, 1.3, 0.8]}
  roles: [cleaning]
  shape: {family: rail_frame, params: {form: airer}}
- name: dryer
  kind: floor
  synonyms: [tumble dryer, clothes dryer, drier, tumble drier]
  size: {min: [0.55, 0.8, 0.55], typical: [0.6, 0.85, 0.62], max: [0.7, 1.0, 0.75]}
  against_wall: true
  has_surface: true
  roles: [appliance, cleaning]
  shape: {family: appliance, params: {rows: ["window*4", "controls"]}}
- name: oven
  kind: floor
  synonyms: [wall oven, built-in oven, electric oven]
  size: {min: [0.55, 0.55, 0.55], typical: [0.6, 0.9, 0.6], max: [0.9, 1.2, 0.7]}
  against_wall: true
  has_surface: true
  roles: [appliance]
  shape: {family: appliance, params: {rows: ["drawer*0.5", "oven*2", "controls*0.4"], material: metal}}
- name: range_hood
  kind: wall
  synonyms: [cooker hood, extractor hood, extractor fan, exhaust hood, kitchen hood, stove hood]
  size: {min: [0.6, 0.5, 0.4], typical: [0.9, 0.9, 0.5], max: [1.8, 1.2, 0.9]}
  roles: [appliance]
  wall_height: 2.0
  shape: {family: wall_device, params: {form: range_hood}}
- name: chest_freezer
  kind: floor
  synonyms: [freezer, chest freezer, deep freezer, box freezer]
  size: {min: [0.6, 0.8, 0.55], typical: [1.2, 0.85, 0.7], max: [2.0, 0.95, 0.85]}
  against_wall: true
  has_surface: true
  roles: [appliance]
  shape: {family: appliance, params: {rows: [panel], top: lid}}
- name: wine_fridge
  kind: floor
  synonyms: [wine cooler, wine cabinet, wine fridge, beverage fridge]
  size: {min: [0.3, 0.8, 0.55], typical: [0.6, 0.85, 0.6], max: [0.7, 1.8, 0.7]}
  against_wall: true
  has_surface: true
  roles: [appliance]
  shape: {family: appliance, params: {rows: [glass], items: wine, color: black}}
- name: bar_cart
  kind: floor
  synonyms: [drinks trolley, drinks cart, bar trolley, serving cart, tea trolley, serving trolley]
  size: {min: [0.6, 0.7, 0.4], typical: [0.8, 0.85, 0.45], max: [1.0, 0.95, 0.55]}
  has_surface: true
  roles: [storage, mobility]
  companions:
  - {category: bottle}
  - {category: glass}
  shape: {family: rack, params: {frame: posts, levels: 2, items: bottles, base: casters, handle: true, color: gold}}
- name: kitchen_cart
  kind: floor
  synonyms: [kitchen trolley, utility cart, kitchen island cart, rolling cart]
  size: {min: [0.5, 0.8, 0.35], typical: [0.7, 0.9, 0.45], max: [1.0, 0.95, 0.6]}
  has_surface: true
  roles: [storage, mobility]
  shape: {family: rack, params: {frame: posts, levels: 3, items: boxes, base: casters, material: wood}}
- name: pantry_cabinet
  kind: floor
  synonyms: [pantry cupboard, larder cupboard, tall kitchen cabinet, broom cupboard]
  size: {min: [0.5, 1.8, 0.4], typical: [0.8, 2.0, 0.55], max: [1.2, 2.4, 0.65]}
  against_wall: true
  roles: [storage]
  parent: cabinet
  shape: {family: casework, params: {rows: ["door:2*3", "door:2*2"], material: light}}
- name: towel_warmer
  kind: wall
  synonyms: [heated towel rail, heated towel rack, towel radiator]
  size: {min: [0.4, 0.6, 0.08], typical: [0.5, 0.9, 0.1], max: [0.7, 1.5, 0.15]}
  roles: [plumbing]
  wall_height: 1.1
  shape: {family: wall_device, params: {form: towel_warmer}}
- name: medicine_cabinet
  kind: wall
  synonyms: [medicine cabinet, bathroom cabinet, mirror cabinet, mirrored cabinet]
  size: {min: [0.35, 0.5, 0.1], typical: [0.5, 0.65, 0.15], max: [0.9, 0.9, 0.2]}
  roles: [storage]
  wall_height: 1.6
  shape: {family: wall_device, params: {form: medicine_cabinet}}
- name: bath_mat
  kind: floor
  synonyms: [bath rug, bathroom mat, shower mat]
  size: {min: [0.4, 0.005, 0.35], typical: [0.8, 0.01, 0.5], max: [1.2, 0.02, 0.7]}
  floor_covering: true
  roles: [floor_covering, textile]
  outline: round
  shape: {family: rug, params: {shape: oval, color: white}}
- name: doormat
  kind: floor
  synonyms: [door mat, welcome mat, entrance mat]
  size: {min: [0.5, 0.005, 0.35], typical: [0.75, 0.015, 0.45], max: [1.5, 0.025, 0.9]}
  floor_covering: true
  roles: [floor_covering]
  shape: {family: rug, params: {color: brown, material: stone}}
- name: umbrella_stand
  kind: floor
  synonyms: [umbrella holder, umbrella bin]
  size: {min: [0.18, 0.45, 0.18], typical: [0.25, 0.6, 0.25], max: [0.4, 0.8, 0.4]}
  roles: [storage]
  front: none
  shape: {family: container, params: {form: cylinder, contents: umbrellas, lid: false}}
- name: spice_rack
  kind: wall
  synonyms: [spice shelf, herb rack]
  size: {min: [0.25, 0.25, 0.07], typical: [0.45, 0.4, 0.1], max: [0.8, 0.7, 0.15]}
  roles: [storage, kitchenware]
  wall_height: 1.4
  shape: {family: wall_device, params: {form: spice_rack}}
- name: pot_rack
  kind: ceiling
  synonyms: [pan rack, hanging pot rack, pot hanger]
  size: {min: [0.6, 0.5, 0.3], typical: [1.0, 0.8, 0.4], max: [1.5, 1.0, 0.6]}
  roles: [kitchenware, storage]
  shape: {family: ceiling_fixture, params: {form: pot_rack}}
- name: baby_mobile
  kind: ceiling
  synonyms: [mobile, crib mobile, cot mobile, nursery mobile, hanging mobile]
  size: {min: [0.3, 0.4, 0.3], typical: [0.45, 0.7, 0.45], max: [0.7, 1.0, 0.7]}
  roles: [baby, decor, toy]
  front: none
  shape: {family: ceiling_fixture, params: {form: mobile}}
- name: high_chair
  kind: floor
  synonyms: [highchair, baby high chair, feeding chair]
  size: {min: [0.45, 0.9, 0.55], typical: [0.55, 1.05, 0.65], max: [0.65, 1.15, 0.8]}
  roles: [seat, baby]
  parent: chair
  shape: {family: seat, params: {base: tall, back: panel, tray: true, seat_h: 0.6}}
- name: bassinet
  kind: floor
  synonyms: [moses basket stand, cradle, baby bassinet]
  size: {min: [0.4, 0.75, 0.7], typical: [0.5, 0.9, 0.85], max: [0.6, 1.0, 1.0]}
  roles: [bed, baby]
  parent: bed
  shape: {family: bed_frame, params: {form: bassinet}}
- name: playpen
  kind: floor
  synonyms: [play pen, play yard, baby pen, playard]
  size: {min: [0.9, 0.6, 0.9], typical: [1.2, 0.7, 1.2], max: [1.6, 0.8, 1.6]}
  roles: [baby, toy]
  front: none
  shape: {family: container, params: {form: wire_crate, color: white}}
- name: diaper_pail
  kind: floor
  synonyms: [nappy bin, diaper bin, diaper genie]
  size: {min: [0.2, 0.5, 0.2], typical: [0.27, 0.65, 0.27], max: [0.35, 0.8, 0.35]}
  roles: [baby, container]
  front: none
  shape: {family: container, params: {form: cylinder, color: white}}
- name: rocking_horse
  kind: floor
  synonyms: [rocking horse, hobby horse]
  size: {min: [0.3, 0.55, 0.7], typical: [0.4, 0.8, 1.0], max: [0.5, 1.0, 1.3]}
  roles: [toy]
  shape: {family: figure, params: {form: rocking_horse}}
- name: dollhouse
  kind: floor
  synonyms: [doll house, dolls house, doll's house]
  size: {min: [0.4, 0.45, 0.25], typical: [0.7, 0.8, 0.35], max: [1.1, 1.2, 0.5]}
  against_wall: true
  roles: [toy]
  shape: {family: toy, params: {form: dollhouse}}
- name: play_kitchen
  kind: floor
  synonyms: [toy kitchen, play kitchen, kids kitchen, pretend kitchen]
  size: {min: [0.6, 0.7, 0.3], typical: [0.9, 0.95, 0.35], max: [1.2, 1.1, 0.45]}
  against_wall: true
  roles: [toy]
  shape: {family: appliance, params: {rows: ["oven", "door"], top: burners, color: pink, base: feet}}
- name: dog_bed
  kind: floor
  synonyms: [pet bed, cat bed, dog cushion, dog basket]
  size: {min: [0.4, 0.12, 0.35], typical: [0.8, 0.22, 0.65], max: [1.2, 0.3, 0.9]}
  roles: [pet]
  front: none
  density: 90
  shape: {family: bed_frame, params: {form: pet}}
- name: cat_tree
  kind: floor
  synonyms: [cat tower, cat condo, scratching post, cat scratcher]
  size: {min: [0.4, 0.8, 0.4], typical: [0.55, 1.4, 0.5], max: [0.8, 2.0, 0.7]}
  roles: [pet]
  shape: {family: rail_frame, params: {form: cat_tree}}
- name: litter_box
  kind: floor
  synonyms: [litter tray, cat litter box, kitty litter box]
  size: {min: [0.35, 0.12, 0.3], typical: [0.5, 0.4, 0.4], max: [0.65, 0.5, 0.5]}
  roles: [pet]
  shape: {family: container, params: {form: litter_box}}
- name: bird_cage
  kind: floor
  synonyms: [birdcage, parrot cage]
  size: {min: [0.3, 0.4, 0.3], typical: [0.45, 0.7, 0.45], max: [0.8, 1.6, 0.7]}
  roles: [pet]
  front: none
  shape: {family: container, params: {form: cage}}
- name: dog_crate
  kind: floor
  synonyms: [dog cage, pet crate, kennel, dog kennel, dog pen]
  size: {min: [0.6, 0.45, 0.45], typical: [0.9, 0.65, 0.6], max: [1.2, 0.9, 0.8]}
  against_wall: true
  has_surface: true
  roles: [pet]
  shape: {family: container, params: {form: wire_crate}}
- name: pet_bowl
  kind: small
  synonyms: [dog bowl, cat bowl, water bowl, food bowl]
  size: {min: [0.12, 0.04, 0.12], typical: [0.18, 0.07, 0.18], max: [0.3, 0.12, 0.3]}
  roles: [pet, container]
  front: none
  surfaces: [role:floor_covering]
  density: 1500
  shape: {family: bowl, params: {color: steel}}
- name: hanging_plant
  kind: ceiling
  synonyms: [hanging planter, hanging basket, trailing plant]
  size: {min: [0.3, 0.5, 0.3], typical: [0.5, 0.9, 0.5], max: [0.8, 1.4, 0.8]}
  roles: [plant, decor]
  front: none
  shape: {family: plant_form, params: {form: hanging}}
- name: indoor_tree
  kind: floor
  synonyms: [tree, potted tree, ficus tree, fiddle leaf fig, olive tree, indoor tree, rubber tree]
  size: {min: [0.5, 1.3, 0.5], typical: [0.8, 1.9, 0.8], max: [1.3, 2.6, 1.3]}
  roles: [plant, decor]
  front: none
  parent: plant
  shape: {family: plant_form, params: {form: tree}}
- name: palm
  kind: floor
  synonyms: [palm tree, potted palm, areca palm, parlour palm, kentia palm]
  size: {min: [0.6, 1.0, 0.6], typical: [1.0, 1.8, 1.0], max: [1.6, 2.6, 1.6]}
  roles: [plant, decor]
  front: none
  parent: plant
  shape: {family: plant_form, params: {form: palm}}
- name: cactus
  kind: small
  synonyms: [cacti, potted cactus]
  plurals: [cacti, cactuses]
  size: {min: [0.08, 0.12, 0.08], typical: [0.15, 0.3, 0.15], max: [0.4, 1.0, 0.4]}
  surfaces: [role:table_like, role:storage, wall_shelf]
  roles: [plant, decor]
  front: none
  parent: potted_plant
  shape: {family: plant_form, params: {form: cactus}}
- name: succulent
  kind: small
  synonyms: [succulents, echeveria, aloe]
  size: {min: [0.06, 0.05, 0.06], typical: [0.12, 0.1, 0.12], max: [0.25, 0.2, 0.25]}
  surfaces: [role:table_like, role:storage, wall_shelf]
  roles: [plant, decor]
  front: none
  parent: potted_plant
  shape: {family: plant_form, params: {form: succulent}}
- name: orchid
  kind: small
  synonyms: [orchids, potted orchid, phalaenopsis]
  size: {min: [0.12, 0.3, 0.12], typical: [0.2, 0.5, 0.2], max: [0.3, 0.7, 0.3]}
  surfaces: [role:table_like, role:storage]
  roles: [plant, decor]
  front: none
  parent: potted_plant
  shape: {family: plant_form, params: {form: orchid}}
- name: bonsai
  kind: small
  synonyms: [bonsai tree]
  size: {min: [0.2, 0.2, 0.15], typical: [0.35, 0.3, 0.25], max: [0.6, 0.6, 0.4]}
  surfaces: [role:table_like, role:storage]
  roles: [plant, decor]
  parent: potted_plant
  shape: {family: plant_form, params: {form: bonsai}}
- name: bouquet
  kind: small
  synonyms: [flower bouquet, bunch of flowers, bouquet of flowers, posy]
  size: {min: [0.15, 0.3, 0.15], typical: [0.3, 0.5, 0.3], max: [0.5, 0.8, 0.5]}
  surfaces: [role:table_like, counter, role:counter]
  roles: [plant, decor]
  front: none
  shape: {family: plant_form, params: {form: bouquet}}
- name: planter
  kind: floor
  synonyms: [planter box, plant box, trough planter, large planter, flower box]
  size: {min: [0.4, 0.3, 0.25], typical: [1.0, 0.8, 0.4], max: [2.0, 1.2, 0.8]}
  roles: [plant, decor, container]
  shape: {family: container, params: {form: planter, contents: plants}}
- name: storage_bin
  kind: floor
  synonyms: [storage tote, plastic tub, tote box, storage container, lidded bin]
  size: {min: [0.35, 0.2, 0.25], typical: [0.6, 0.35, 0.4], max: [0.8, 0.5, 0.55]}
  has_surface: true
  roles: [storage, container, stackable]
  shape: {family: container, params: {form: tote}}
- name: basket
  kind: small
  synonyms: [wicker basket, woven basket, storage basket]
  size: {min: [0.2, 0.12, 0.15], typical: [0.4, 0.3, 0.3], max: [0.6, 0.5, 0.45]}
  surfaces: [role:table_like, role:storage, role:floor_covering]
  roles: [container]
  front: none
  shape: {family: container, params: {form: basket, handle: true}}
- name: bucket
  kind: floor
  synonyms: [pail, metal bucket]
  size: {min: [0.2, 0.2, 0.2], typical: [0.3, 0.3, 0.3], max: [0.4, 0.45, 0.4]}
  roles: [container, cleaning]
  front: none
  shape: {family: container, params: {form: bucket, material: metal}}
- name: recycling_bin
  kind: floor
  synonyms: [recycle bin, recycling container, recycling can, paper bin]
  size: {min: [0.25, 0.4, 0.25], typical: [0.35, 0.7, 0.35], max: [0.6, 1.1, 0.6]}
  roles: [container]
  front: none
  parent: trash_can
  shape: {family: container, params: {form: cylinder, color: blue}}
- name: step_stool
  kind: floor
  synonyms: [kitchen step stool, step ladder stool, two-step stool]
  size: {min: [0.3, 0.2, 0.25], typical: [0.4, 0.45, 0.35], max: [0.5, 0.7, 0.55]}
  roles: [seat]
  parent: stool
  shape: {family: rail_frame, params: {form: stepladder, color: white}}
- name: stepladder
  kind: floor
  synonyms: [step ladder, ladder, a-frame ladder, library ladder]
  size: {min: [0.4, 1.0, 0.6], typical: [0.5, 1.5, 0.8], max: [0.7, 2.5, 1.2]}
  roles: [tool]
  shape: {family: rail_frame, params: {form: stepladder}}
- name: wood_stove
  kind: floor
  synonyms: [wood burner, woodburning stove, wood-burning stove, log burner, pot-bellied stove]
  size: {min: [0.45, 1.2, 0.4], typical: [0.6, 1.8, 0.55], max: [0.9, 2.5, 0.75]}
  against_wall: true
  roles: [appliance]
  shape: {family: hearth, params: {form: stove}}
- name: sewing_machine
  kind: small
  synonyms: [sewing machine, overlocker, serger]
  size: {min: [0.35, 0.25, 0.16], typical: [0.45, 0.32, 0.2], max: [0.55, 0.4, 0.3]}
  surfaces: [role:table_like, sewing_table]
  roles: [machine, appliance]
  shape: {family: countertop_appliance, params: {form: sewing_machine}}
- name: sewing_table
  kind: floor
  synonyms: [sewing desk, sewing cabinet]
  size: {min: [0.8, 0.72, 0.45], typical: [1.1, 0.76, 0.55], max: [1.6, 0.8, 0.8]}
  against_wall: true
  has_surface: true
  roles: [table_like]
  parent: table
  companions:
  - {category: sewing_machine}
  - {category: chair, motif: in_front_of}
  shape: {family: worktable, params: {base: panel, drawer: true}}
- name: dress_form
  kind: floor
  synonyms: [dressmaker's dummy, dressmaker dummy, tailor's dummy, dress form, sewing mannequin]
  size: {min: [0.35, 1.2, 0.35], typical: [0.45, 1.5, 0.45], max: [0.6, 1.8, 0.6]}
  roles: [clothing, tool]
  shape: {family: figure, params: {form: dress_form}}
- name: loom
  kind: floor
  synonyms: [weaving loom, floor loom, handloom]
  size: {min: [0.6, 0.8, 0.6], typical: [1.1, 1.3, 1.0], max: [1.6, 1.8, 1.4]}
  roles: [machine, tool]
  shape: {family: machine, params: {form: loom}}
- name: typewriter
  kind: small
  synonyms: [typing machine, manual typewriter]
  size: {min: [0.3, 0.12, 0.3], typical: [0.45, 0.2, 0.38], max: [0.55, 0.3, 0.45]}
  surfaces: [desk, role:table_like]
  roles: [machine, office_supply]
  shape: {family: countertop_appliance, params: {form: typewriter}}
- name: telescope
  kind: floor
  synonyms: [astronomical telescope, refractor telescope]
  size: {min: [0.5, 1.0, 0.6], typical: [0.8, 1.5, 1.1], max: [1.2, 2.0, 1.6]}
  roles: [decor, instrument]
  shape: {family: pole_stand, params: {base: tripod, head: telescope}}
- name: piggy_bank
  kind: small
  synonyms: [money box, coin bank]
  size: {min: [0.08, 0.08, 0.12], typical: [0.12, 0.12, 0.18], max: [0.2, 0.2, 0.28]}
  surfaces: [role:table_like, role:storage]
  roles: [decor, container]
  shape: {family: decor_piece, params: {form: piggy_bank}}
- name: snow_globe
  kind: small
  synonyms: [snowglobe, snow dome]
  size: {min: [0.06, 0.08, 0.06], typical: [0.1, 0.13, 0.1], max: [0.18, 0.22, 0.18]}
  surfaces: [role:table_like, role:storage]
  roles: [decor]
  front: none
  shape: {family: decor_piece, params: {form: snow_globe}}
- name: music_box
  kind: small
  synonyms: [musical box]
  size: {min: [0.1, 0.08, 0.07], typical: [0.15, 0.12, 0.1], max: [0.25, 0.2, 0.18]}
  surfaces: [role:table_like, role:storage]
  roles: [decor, toy]
  shape: {family: decor_piece, params: {form: music_box}}
- name: hourglass
  kind: small
  synonyms: [sand timer, sandglass, egg timer]
  size: {min: [0.06, 0.1, 0.06], typical: [0.1, 0.2, 0.1], max: [0.2, 0.4, 0.2]}
  surfaces: [role:table_like, role:storage]
  roles: [decor]
  front: none
  shape: {family: decor_piece, params: {form: hourglass}}
- name: candelabra
  kind: small
  synonyms: [candelabrum, candle stand, menorah]
  plurals: [candelabras, candelabra]
  size: {min: [0.2, 0.25, 0.08], typical: [0.3, 0.4, 0.1], max: [0.5, 0.7, 0.2]}
  surfaces: [role:table_like, role:storage, fireplace]
  roles: [decor, lighting]
  shape: {family: decor_piece, params: {form: candelabra}}
- name: lantern
  kind: small
  synonyms: [candle lantern, storm lantern, hurricane lantern]
  size: {min: [0.1, 0.2, 0.1], typical: [0.15, 0.3, 0.15], max: [0.3, 0.6, 0.3]}
  surfaces: [role:table_like, role:storage, role:floor_covering]
  roles: [decor, lighting]
  shape: {family: decor_piece, params: {form: lantern}}
- name: paper_lantern
  kind: ceiling
  synonyms: [paper lamp, rice paper lantern, chinese lantern]
  size: {min: [0.25, 0.25, 0.25], typical: [0.45, 0.45, 0.45], max: [0.8, 0.8, 0.8]}
  roles: [lighting, decor]
  front: none
  parent: pendant_light
  shape: {family: ceiling_fixture, params: {form: lantern}}
- name: tapestry
  kind: wall
  synonyms: [wall hanging, woven wall hanging, textile hanging]
  size: {min: [0.5, 0.6, 0.01], typical: [1.2, 1.5, 0.03], max: [3.0, 2.5, 0.05]}
  roles: [decor, wall_display, textile]
  wall_height: 1.6
  shape: {family: wall_board, params: {surface: tapestry, frame: none}}
- name: calendar
  kind: wall
  synonyms: [wall calendar, wall planner]
  size: {min: [0.25, 0.35, 0.005], typical: [0.35, 0.55, 0.01], max: [0.6, 0.9, 0.02]}
  roles: [wall_display, office_supply]
  wall_height: 1.5
  density: 700
  shape: {family: wall_board, params: {surface: calendar, frame: none}}
- name: dartboard
  kind: wall
  synonyms: [dart board, darts board, dartboard cabinet]
  size: {min: [0.4, 0.4, 0.03], typical: [0.45, 0.45, 0.05], max: [0.6, 0.6, 0.1]}
  roles: [game, wall_display]
  front: +z
  wall_height: 1.73
  shape: {family: wall_board, params: {surface: dartboard, frame: none}}
- name: thermostat
  kind: wall
  synonyms: [heating thermostat, temperature control]
  size: {min: [0.07, 0.07, 0.02], typical: [0.1, 0.12, 0.03], max: [0.15, 0.15, 0.05]}
  roles: [electronics]
  wall_height: 1.5
  shape: {family: wall_device, params: {form: thermostat}}
- name: smoke_detector
  kind: ceiling
  synonyms: [smoke alarm, fire detector, smoke sensor]
  size: {min: [0.1, 0.03, 0.1], typical: [0.13, 0.04, 0.13], max: [0.17, 0.06, 0.17]}
  roles: [safety]
  front: none
  shape: {family: ceiling_fixture, params: {form: smoke_detector}}
- name: electrical_panel
  kind: wall
  synonyms: [fuse box, breaker box, circuit breaker panel, consumer unit, distribution board]
  size: {min: [0.3, 0.3, 0.08], typical: [0.45, 0.6, 0.12], max: [0.8, 1.2, 0.25]}
  roles: [safety]
  wall_height: 1.4
  shape: {family: wall_device, params: {form: electrical_panel}}
- name: key_cabinet
  kind: wall
  synonyms: [key box, key holder, key rack]
  size: {min: [0.15, 0.15, 0.04], typical: [0.3, 0.35, 0.08], max: [0.5, 0.6, 0.12]}
  roles: [storage]
  wall_height: 1.5
  shape: {family: wall_device, params: {form: key_box}}
- name: fire_extinguisher
  kind: wall
  synonyms: [extinguisher, fire extinguishers]
  size: {min: [0.12, 0.35, 0.12], typical: [0.18, 0.55, 0.18], max: [0.25, 0.8, 0.25]}
  roles: [safety]
  front: none
  wall_height: 1.1
  shape: {family: wall_device, params: {form: extinguisher}}
- name: first_aid_kit
  kind: wall
  synonyms: [first aid box, first-aid kit, first aid cabinet, medical kit]
  size: {min: [0.2, 0.15, 0.08], typical: [0.35, 0.3, 0.12], max: [0.5, 0.5, 0.2]}
  roles: [safety, medical]
  wall_height: 1.4
  shape: {family: wall_device, params: {form: first_aid}}
- name: jewelry_box
  kind: small
  synonyms: [jewellery box, jewelry case, trinket box, jewel box]
  size: {min: [0.12, 0.06, 0.08], typical: [0.25, 0.15, 0.16], max: [0.4, 0.3, 0.3]}
  surfaces: [dresser, dressing_table, role:table_like]
  roles: [decor, container]
  shape: {family: accessory, params: {form: jewelry_box}}
- name: tissue_box
  kind: small
  synonyms: [box of tissues, tissues, kleenex, tissue holder]
  size: {min: [0.1, 0.08, 0.1], typical: [0.24, 0.1, 0.12], max: [0.26, 0.15, 0.14]}
  surfaces: [role:table_like, role:storage]
  roles: [container]
  shape: {family: desk_item, params: {form: tissue_box}}
- name: frying_pan
  kind: small
  synonyms: [skillet, fry pan, frypan, sauté pan, saute pan, pan, wok]
  size: {min: [0.3, 0.04, 0.2], typical: [0.45, 0.06, 0.28], max: [0.6, 0.1, 0.4]}
  surfaces: [stove, counter, role:counter, commercial_range]
  roles: [kitchenware]
  shape: {family: kitchenware, params: {form: frying_pan}}
- name: teapot
  kind: small
  synonyms: [tea pot]
  size: {min: [0.15, 0.12, 0.1], typical: [0.24, 0.18, 0.16], max: [0.32, 0.25, 0.22]}
  surfaces: [role:table_like, counter, tray]
  roles: [tableware, kitchenware]
  shape: {family: kitchenware, params: {form: teapot}}
- name: knife_block
  kind: small
  synonyms: [knife holder, knife stand]
  size: {min: [0.08, 0.18, 0.12], typical: [0.12, 0.24, 0.18], max: [0.18, 0.35, 0.25]}
  surfaces: [counter, kitchen_island, role:counter]
  roles: [kitchenware]
  shape: {family: kitchenware, params: {form: knife_block}}
- name: blender
  kind: small
  synonyms: [smoothie maker, liquidiser, liquidizer]
  size: {min: [0.14, 0.3, 0.14], typical: [0.2, 0.45, 0.2], max: [0.25, 0.55, 0.25]}
  surfaces: [counter, kitchen_island, role:counter]
  roles: [appliance, kitchenware]
  shape: {family: countertop_appliance, params: {form: blender}}
- name: stand_mixer
  kind: small
  synonyms: [kitchen mixer, food mixer, kitchenaid mixer, stand mixer]
  size: {min: [0.2, 0.3, 0.3], typical: [0.24, 0.36, 0.36], max: [0.3, 0.45, 0.45]}
  surfaces: [counter, kitchen_island, role:counter]
  roles: [appliance, kitchenware]
  shape: {family: countertop_appliance, params: {form: stand_mixer}}
- name: rice_cooker
  kind: small
  synonyms: [rice steamer, slow cooker, crock pot, crockpot, instant pot, pressure cooker]
  size: {min: [0.2, 0.18, 0.2], typical: [0.28, 0.26, 0.28], max: [0.38, 0.36, 0.38]}
  surfaces: [counter, kitchen_island, role:counter]
  roles: [appliance, kitchenware]
  front: none
  shape: {family: countertop_appliance, params: {form: rice_cooker, color: white}}
- name: bread_box
  kind: small
  synonyms: [bread bin, breadbox]
  size: {min: [0.3, 0.15, 0.2], typical: [0.4, 0.22, 0.25], max: [0.5, 0.3, 0.35]}
  surfaces: [counter, kitchen_island, role:counter]
  roles: [kitchenware, container]
  shape: {family: kitchenware, params: {form: bread_box}}
- name: paper_towel_holder
  kind: small
  synonyms: [kitchen roll holder, paper towel stand, kitchen roll]
  size: {min: [0.12, 0.28, 0.12], typical: [0.15, 0.33, 0.15], max: [0.18, 0.38, 0.18]}
  surfaces: [counter, kitchen_island, role:counter]
  roles: [kitchenware]
  front: none
  shape: {family: kitchenware, params: {form: paper_towel_holder}}
- name: utensil_holder
  kind: small
  synonyms: [utensil crock, utensil pot, spatula holder, cooking utensils]
  size: {min: [0.09, 0.2, 0.09], typical: [0.12, 0.3, 0.12], max: [0.16, 0.38, 0.16]}
  surfaces: [counter, kitchen_island, role:counter]
  roles: [kitchenware, container]
  front: none
  shape: {family: kitchenware, params: {form: holder}}
- name: pitcher
  kind: small
  synonyms: [jug, water jug, water pitcher, carafe, juice jug]
  size: {min: [0.12, 0.18, 0.1], typical: [0.18, 0.25, 0.13], max: [0.24, 0.32, 0.18]}
  surfaces: [role:table_like, counter, tray]
  roles: [tableware, container]
  shape: {family: kitchenware, params: {form: pitcher}}
- name: salt_shaker
  kind: small
  synonyms: [salt and pepper shakers, salt and pepper, pepper shaker, cruet set, salt cellar, pepper grinder]
  size: {min: [0.07, 0.07, 0.035], typical: [0.1, 0.1, 0.05], max: [0.14, 0.2, 0.07]}
  surfaces: [dining_table, role:table_like, counter]
  roles: [tableware]
  shape: {family: kitchenware, params: {form: shakers}}
- name: cake_stand
  kind: small
  synonyms: [cake plate, cake stand with cake, cake pedestal]
  size: {min: [0.2, 0.15, 0.2], typical: [0.3, 0.25, 0.3], max: [0.4, 0.4, 0.4]}
  surfaces: [role:table_like, counter, role:counter]
  roles: [tableware, food]
  front: none
  shape: {family: kitchenware, params: {form: cake_stand}}
- name: cake
  kind: small
  synonyms: [birthday cake, layer cake, gateau, cheesecake]
  size: {min: [0.15, 0.08, 0.15], typical: [0.24, 0.12, 0.24], max: [0.35, 0.2, 0.35]}
  surfaces: [role:table_like, counter, role:counter, cake_stand]
  roles: [food]
  front: none
  shape: {family: kitchenware, params: {form: cake}}
- name: bread
  kind: small
  synonyms: [loaf, loaf of bread, bread loaf, baguette, sourdough]
  plurals: [loaves]
  size: {min: [0.15, 0.07, 0.08], typical: [0.3, 0.12, 0.14], max: [0.6, 0.15, 0.18]}
  surfaces: [role:table_like, counter, role:counter, cutting_board]
  roles: [food]
  shape: {family: kitchenware, params: {form: bread}}
- name: mortar_and_pestle
  kind: small
  synonyms: [mortar, pestle, mortar & pestle]
  size: {min: [0.1, 0.1, 0.1], typical: [0.14, 0.15, 0.14], max: [0.2, 0.2, 0.2]}
  surfaces: [counter, role:table_like, role:counter]
  roles: [kitchenware]
  front: none
  shape: {family: kitchenware, params: {form: mortar}}
- name: chess_set
  kind: small
  synonyms: [chessboard, chess board, chess]
  size: {min: [0.3, 0.06, 0.3], typical: [0.4, 0.09, 0.4], max: [0.55, 0.12, 0.55]}
  surfaces: [role:table_like]
  roles: [toy, game]
  front: none
  shape: {family: toy, params: {form: chess_set}}
- name: building_blocks
  kind: small
  synonyms: [toy blocks, wooden blocks, lego bricks, lego, building bricks, stacking blocks]
  size: {min: [0.15, 0.08, 0.15], typical: [0.24, 0.16, 0.24], max: [0.4, 0.3, 0.4]}
  surfaces: [role:table_like, role:floor_covering, role:storage]
  roles: [toy]
  front: none
  shape: {family: toy, params: {form: blocks}}
- name: toy_car
  kind: small
  synonyms: [toy truck, model car, toy vehicle]
  size: {min: [0.06, 0.04, 0.1], typical: [0.12, 0.08, 0.22], max: [0.25, 0.15, 0.45]}
  surfaces: [role:table_like, role:floor_covering, role:storage]
  roles: [toy]
  density: 90
  shape: {family: toy, params: {form: car}}
- name: doll
  kind: small
  synonyms: [dolly, baby doll, rag doll, barbie]
  size: {min: [0.06, 0.2, 0.05], typical: [0.12, 0.35, 0.08], max: [0.2, 0.6, 0.15]}
  surfaces: [role:table_like, role:storage, bed, role:floor_covering]
  roles: [toy]
  shape: {family: toy, params: {form: doll}}
- name: toy_train
  kind: small
  synonyms: [train set, model train, wooden train]
  size: {min: [0.3, 0.06, 0.08], typical: [0.5, 0.1, 0.1], max: [1.0, 0.15, 0.15]}
  surfaces: [role:table_like, role:floor_covering]
  roles: [toy]
  density: 90
  shape: {family: toy, params: {form: train}}
- name: ball
  kind: small
  synonyms: [toy ball, football, soccer ball, basketball, beach ball, volleyball, rubber ball]
  size: {min: [0.06, 0.06, 0.06], typical: [0.22, 0.22, 0.22], max: [0.3, 0.3, 0.3]}
  surfaces: [role:floor_covering, role:storage, role:container]
  roles: [toy]
  front: none
  shape: {family: orb, params: {form: ball}}
- name: teddy_bear
  kind: small
  synonyms: [teddy bears, stuffed bear, plush bear]
  size: {min: [0.1, 0.15, 0.1], typical: [0.2, 0.3, 0.18], max: [0.5, 0.8, 0.4]}
  surfaces: [bed, role:storage, role:seat, role:table_like]
  roles: [toy]
  parent: toy
  shape: {family: toy}
- name: handbag
  kind: small
  synonyms: [purse, hand bag, tote bag, clutch bag]
  size: {min: [0.2, 0.15, 0.08], typical: [0.3, 0.25, 0.13], max: [0.45, 0.4, 0.2]}
  surfaces: [role:table_like, role:storage, display_table, role:seat]
  roles: [clothing]
  shape: {family: accessory, params: {form: handbag}}
- name: shoes
  kind: small
  synonyms: [pair of shoes, sneakers, trainers, boots, shoe, heels]
  plurals: [shoes]
  size: {min: [0.16, 0.06, 0.22], typical: [0.22, 0.1, 0.28], max: [0.26, 0.35, 0.32]}
  surfaces: [shoe_rack, shoe_display, role:floor_covering, display_table]
  roles: [clothing]
  shape: {family: accessory, params: {form: shoes}}
- name: folded_clothes
  kind: small
  synonyms: [folded shirts, stack of clothes, folded sweaters, pile of clothes, folded t-shirts, folded jeans]
  size: {min: [0.22, 0.05, 0.2], typical: [0.3, 0.15, 0.25], max: [0.4, 0.35, 0.35]}
  surfaces: [display_table, role:storage, bed, role:table_like]
  roles: [clothing, textile]
  shape: {family: accessory, params: {form: folded_clothes}}
- name: backpack
  kind: small
  synonyms: [rucksack, school bag, schoolbag, knapsack, book bag]
  size: {min: [0.25, 0.35, 0.15], typical: [0.32, 0.45, 0.2], max: [0.4, 0.6, 0.3]}
  surfaces: [role:floor_covering, role:seat, role:table_like]
  roles: [clothing, container]
  shape: {family: accessory, params: {form: backpack}}
- name: suitcase
  kind: floor
  synonyms: [luggage, travel bag, trolley case, carry-on, valise]
  size: {min: [0.35, 0.55, 0.2], typical: [0.45, 0.75, 0.28], max: [0.55, 0.85, 0.35]}
  roles: [container]
  shape: {family: container, params: {form: suitcase}}
- name: hat
  kind: small
  synonyms: [sun hat, fedora, cap, beanie]
  size: {min: [0.2, 0.08, 0.2], typical: [0.36, 0.15, 0.36], max: [0.5, 0.25, 0.5]}
  surfaces: [role:table_like, role:storage, coat_rack, display_table]
  roles: [clothing]
  front: none
  shape: {family: accessory, params: {form: hat}}
- name: sleeping_bag
  kind: floor
  synonyms: [sleeping bags, camping sleeping bag]
  size: {min: [0.6, 0.08, 1.6], typical: [0.75, 0.15, 2.0], max: [0.9, 0.25, 2.2]}
  roles: [bed, textile]
  shape: {family: soft_goods, params: {form: sleeping_bag}}
- name: vessel_sink
  kind: small
  synonyms: [vessel basin, countertop basin, countertop sink, bowl sink, sink bowl]
  size: {min: [0.35, 0.1, 0.3], typical: [0.45, 0.15, 0.38], max: [0.6, 0.22, 0.5]}
  surfaces: [vanity, role:counter]
  roles: [plumbing, container]
  parent: sink
  shape: {family: bowl, params: {color: white}}
