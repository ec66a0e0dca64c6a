# Object types of the built-in knowledge base (floor): see docs/knowledge.md for the format.
objects:
- name: bed
  kind: floor
  synonyms: [double bed, queen bed, king bed, single bed, twin bed]
  size:
    min: [1.12, 0.7, 1.47]
    typical: [1.6, 1.0, 2.1]
    max: [2.24, 1.4, 2.94]
  against_wall: true
  has_surface: true
  roles: [bed]
  companions:
  - {category: pillow}
  - {category: nightstand, motif: bed_setup}
  variants:
    single: [1.0, null, 2.05]
    twin: [1.0, null, 2.05]
    double: [1.45, null, 2.05]
    full-size: [1.4, null, 2.05]
    queen: [1.6, null, 2.1]
    queen-size: [1.6, null, 2.1]
    queen-sized: [1.6, null, 2.1]
    king: [1.95, null, 2.1]
    king-size: [1.95, null, 2.1]
    king-sized: [1.95, null, 2.1]
  access_sides: [front, left, right]
  outline: rectangular
  density: 90
  shape: {family: bed}
- name: bunk_bed
  kind: floor
  synonyms: [bunk bed, bunkbed, bunk]
  size:
    min: [0.7, 1.19, 1.4]
    typical: [1.0, 1.7, 2.0]
    max: [1.4, 2.38, 2.8]
  against_wall: true
  roles: [bed]
  parent: bed
  access_sides: [left, right]
  shape: {family: bunk_bed}
- name: crib
  kind: floor
  synonyms: [cot, baby crib]
  size:
    min: [0.525, 0.665, 0.91]
    typical: [0.75, 0.95, 1.3]
    max: [1.05, 1.33, 1.82]
  against_wall: true
  roles: [bed]
  parent: bed
  access_sides: [left, right]
  shape: {family: crib}
- name: nightstand
  kind: floor
  synonyms: [night stand, bedside table, night table, bedside cabinet]
  size:
    min: [0.35, 0.385, 0.28]
    typical: [0.5, 0.55, 0.4]
    max: [0.7, 0.77, 0.56]
  against_wall: true
  has_surface: true
  roles: [storage]
  parent: table
  companions:
  - {category: table_lamp}
  - {category: alarm_clock}
  - {category: book}
  access_sides: [front]
  shape: {family: nightstand}
- name: dresser
  kind: floor
  synonyms: [chest of drawers, drawer chest, bureau]
  size:
    min: [0.84, 0.595, 0.35]
    typical: [1.2, 0.85, 0.5]
    max: [1.68, 1.19, 0.7]
  against_wall: true
  has_surface: true
  roles: [storage]
  parent: cabinet
  companions:
  - {category: picture_frame}
  - {category: vase}
  - {category: box}
  access_sides: [front]
  shape: {family: dresser}
- name: wardrobe
  kind: floor
  synonyms: [closet, armoire, clothes cabinet]
  size:
    min: [0.84, 1.4, 0.42]
    typical: [1.2, 2.0, 0.6]
    max: [1.68, 2.8, 0.84]
  against_wall: true
  roles: [storage]
  parent: cabinet
  access_sides: [front]
  shape: {family: wardrobe}
- name: desk
  kind: floor
  synonyms: [writing desk, computer desk, study desk, work desk]
  size:
    min: [0.91, 0.525, 0.455]
    typical: [1.3, 0.75, 0.65]
    max: [1.82, 1.05, 0.91]
  against_wall: true
  has_surface: true
  roles: [table_like]
  parent: table
  companions:
  - {category: monitor}
  - {category: keyboard}
  - {category: mouse}
  - {category: desk_lamp}
  - {category: pen_holder}
  - {category: book}
  - {category: office_chair, motif: in_front_of}
  access_sides: [front]
  outline: rectangular
  shape: {family: desk}
- name: l_shaped_desk
  kind: floor
  synonyms: [l-shaped desk, l shaped desk, corner desk]
  size:
    min: [1.12, 0.525, 0.98]
    typical: [1.6, 0.75, 1.4]
    max: [2.24, 1.05, 1.96]
  against_wall: true
  has_surface: true
  roles: [table_like]
  parent: desk
  companions:
  - {category: monitor}
  - {category: keyboard}
  - {category: mouse}
  - {category: desk_lamp}
  - {category: laptop}
  - {category: book}
  access_sides: [front]
  shape: {family: l_shaped_desk}
- name: table
  kind: floor
  size:
    min: [0.84, 0.525, 0.56]
    typical: [1.2, 0.75, 0.8]
    max: [1.68, 1.05, 1.12]
  has_surface: true
  roles: [table_like]
  companions:
  - {category: vase}
  - {category: fruit_bowl}
  access_sides: [front, back, left, right]
  shape: {family: table}
- name: coffee_table
  kind: floor
  synonyms: [coffee table, cocktail table]
  size:
    min: [0.77, 0.315, 0.42]
    typical: [1.1, 0.45, 0.6]
    max: [1.54, 0.63, 0.84]
  has_surface: true
  roles: [table_like]
  parent: table
  companions:
  - {category: vase}
  - {category: book}
  - {category: remote}
  - {category: candle}
  access_sides: [front, back]
  outline: rectangular
  shape: {family: coffee_table}
- name: side_table
  kind: floor
  synonyms: [side table, end table, accent table, end tables]
  size:
    min: [0.35, 0.385, 0.35]
    typical: [0.5, 0.55, 0.5]
    max: [0.7, 0.77, 0.7]
  has_surface: true
  roles: [table_like]
  parent: table
  companions:
  - {category: table_lamp}
  - {category: book}
  access_sides: [front]
  shape: {family: side_table}
- name: dining_table
  kind: floor
  synonyms: [dining table, kitchen table, dinner table]
  size:
    min: [1.12, 0.525, 0.63]
    typical: [1.6, 0.75, 0.9]
    max: [2.24, 1.05, 1.26]
  has_surface: true
  roles: [table_like]
  parent: table
  companions:
  - {category: plate}
  - {category: vase}
  - {category: glass}
  - {category: chair, motif: surround}
  access_sides: [front, back, left, right]
  outline: rectangular
  shape: {family: dining_table}
- name: console_table
  kind: floor
  synonyms: [console table, hall table, sofa table]
  size:
    min: [0.84, 0.56, 0.245]
    typical: [1.2, 0.8, 0.35]
    max: [1.68, 1.12, 0.49]
  against_wall: true
  has_surface: true
  roles: [table_like]
  parent: table
  companions:
  - {category: vase}
  - {category: picture_frame}
  access_sides: [front]
  shape: {family: console_table}
- name: kitchen_island
  kind: floor
  synonyms: [kitchen island, island]
  size:
    min: [1.26, 0.644, 0.63]
    typical: [1.8, 0.92, 0.9]
    max: [2.52, 1.288, 1.26]
  has_surface: true
  roles: [table_like]
  parent: counter
  companions:
  - {category: fruit_bowl}
  - {category: cutting_board}
  - {category: bar_stool, motif: in_front_of}
  access_sides: [front, back, left, right]
  outline: rectangular
  shape: {family: kitchen_island}
- name: counter
  kind: floor
  synonyms: [kitchen counter, countertop, worktop, kitchen cabinets]
  size:
    min: [1.4, 0.644, 0.42]
    typical: [2.0, 0.92, 0.6]
    max: [2.8, 1.288, 0.84]
  against_wall: true
  has_surface: true
  roles: [storage, table_like]
  parent: cabinet
  companions:
  - {category: kettle}
  - {category: cutting_board}
  - {category: coffee_maker}
  - {category: jar}
  access_sides: [front]
  outline: rectangular
  shape: {family: counter}
- name: chair
  kind: floor
  synonyms: [side chair, seat]
  size:
    min: [0.336, 0.63, 0.364]
    typical: [0.48, 0.9, 0.52]
    max: [0.672, 1.26, 0.728]
  roles: [seat]
  access_sides: [front, back, left, right]
  shape: {family: chair}
- name: dining_chair
  kind: floor
  synonyms: [dining chair, kitchen chair]
  size:
    min: [0.322, 0.644, 0.364]
    typical: [0.46, 0.92, 0.52]
    max: [0.644, 1.288, 0.728]
  roles: [seat]
  parent: chair
  access_sides: [front, back, left, right]
  shape: {family: dining_chair}
- name: office_chair
  kind: floor
  synonyms: [office chair, desk chair, swivel chair, computer chair, task chair, ergonomic chair]
  size:
    min: [0.434, 0.735, 0.434]
    typical: [0.62, 1.05, 0.62]
    max: [0.868, 1.47, 0.868]
  roles: [seat]
  parent: chair
  access_sides: [front, back, left, right]
  shape: {family: office_chair}
- name: armchair
  kind: floor
  synonyms: [arm chair, lounge chair, accent chair, club chair, easy chair]
  size:
    min: [0.595, 0.63, 0.595]
    typical: [0.85, 0.9, 0.85]
    max: [1.19, 1.26, 1.19]
  roles: [seat]
  parent: chair
  access_sides: [front]
  density: 90
  shape: {family: armchair}
- name: recliner
  kind: floor
  synonyms: [reclining chair, lazy boy, lounger]
  size:
    min: [0.63, 0.7, 0.665]
    typical: [0.9, 1.0, 0.95]
    max: [1.26, 1.4, 1.33]
  roles: [seat]
  parent: armchair
  access_sides: [front]
  shape: {family: recliner}
- name: sofa
  kind: floor
  synonyms: [couch, settee, three-seat sofa, 3-seat sofa, two-seat sofa]
  size:
    min: [1.47, 0.595, 0.63]
    typical: [2.1, 0.85, 0.9]
    max: [2.94, 1.19, 1.26]
  against_wall: true
  roles: [seat]
  companions:
  - {category: coffee_table, motif: in_front_of}
  access_sides: [front]
  density: 90
  shape: {family: sofa}
- name: loveseat
  kind: floor
  synonyms: [love seat, two-seater, 2-seater]
  size:
    min: [1.05, 0.595, 0.595]
    typical: [1.5, 0.85, 0.85]
    max: [2.1, 1.19, 1.19]
  against_wall: true
  roles: [seat]
  parent: sofa
  access_sides: [front]
  shape: {family: loveseat}
- name: sectional_sofa
  kind: floor
  synonyms: [sectional, l-shaped sofa, l shaped sofa, corner sofa, sectional sofa]
  size:
    min: [1.82, 0.595, 1.26]
    typical: [2.6, 0.85, 1.8]
    max: [3.64, 1.19, 2.52]
  against_wall: true
  roles: [seat]
  parent: sofa
  access_sides: [front]
  shape: {family: sectional_sofa}
- name: bench
  kind: floor
  synonyms: [bench seat]
  size:
    min: [0.84, 0.315, 0.28]
    typical: [1.2, 0.45, 0.4]
    max: [1.68, 0.63, 0.56]
  has_surface: true
  roles: [seat]
  access_sides: [front, back]
  shape: {family: bench}
- name: stool
  kind: floor
  synonyms: [footstool, round stool, wooden stool]
  size:
    min: [0.28, 0.315, 0.28]
    typical: [0.4, 0.45, 0.4]
    max: [0.56, 0.63, 0.56]
  roles: [seat]
  parent: chair
  access_sides: [front, back, left, right]
  shape: {family: stool}
- name: bar_stool
  kind: floor
  synonyms: [bar stool, counter stool, barstool]
  size:
    min: [0.294, 0.525, 0.294]
    typical: [0.42, 0.75, 0.42]
    max: [0.588, 1.05, 0.588]
  roles: [seat]
  parent: stool
  access_sides: [front, back, left, right]
  shape: {family: bar_stool}
- name: cabinet
  kind: floor
  synonyms: [cupboard, storage cabinet]
  size:
    min: [0.56, 0.63, 0.315]
    typical: [0.8, 0.9, 0.45]
    max: [1.12, 1.26, 0.63]
  against_wall: true
  has_surface: true
  roles: [container, storage]
  companions:
  - {category: vase}
  - {category: box}
  access_sides: [front]
  shape: {family: cabinet}
- name: sideboard
  kind: floor
  synonyms: [buffet, credenza, buffet cabinet]
  size:
    min: [1.12, 0.56, 0.315]
    typical: [1.6, 0.8, 0.45]
    max: [2.24, 1.12, 0.63]
  against_wall: true
  has_surface: true
  roles: [storage]
  parent: cabinet
  companions:
  - {category: vase}
  - {category: candle}
  - {category: bowl}
  access_sides: [front]
  shape: {family: sideboard}
- name: tv_stand
  kind: floor
  synonyms: [tv stand, tv console, media console, tv cabinet, entertainment center, media unit, tv unit]
  size:
    min: [1.12, 0.35, 0.315]
    typical: [1.6, 0.5, 0.45]
    max: [2.24, 0.7, 0.63]
  against_wall: true
  has_surface: true
  roles: [storage]
  parent: cabinet
  companions:
  - {category: tv}
  - {category: speaker}
  - {category: game_console}
  - {category: book}
  access_sides: [front]
  shape: {family: tv_stand}
- name: bookshelf
  kind: floor
  synonyms: [bookcase, book shelf, book case, shelves, shelf unit, shelf]
  size:
    min: [0.63, 1.26, 0.224]
    typical: [0.9, 1.8, 0.32]
    max: [1.26, 2.52, 0.448]
  against_wall: true
  has_surface: true
  roles: [container, storage]
  parent: cabinet
  companions:
  - {category: book}
  - {category: vase}
  - {category: picture_frame}
  access_sides: [front]
  shape: {family: bookshelf}
- name: shelving_unit
  kind: floor
  synonyms: [cubby, cubbies, cube shelf, cube storage, storage unit, shelving, open shelving, rack]
  size:
    min: [0.84, 1.05, 0.28]
    typical: [1.2, 1.5, 0.4]
    max: [1.68, 2.1, 0.56]
  against_wall: true
  has_surface: true
  roles: [container, storage]
  parent: bookshelf
  companions:
  - {category: box}
  - {category: book}
  - {category: toy}
  access_sides: [front]
  shape: {family: shelving_unit}
- name: filing_cabinet
  kind: floor
  synonyms: [filing cabinet, file cabinet]
  size:
    min: [0.315, 0.7, 0.42]
    typical: [0.45, 1.0, 0.6]
    max: [0.63, 1.4, 0.84]
  against_wall: true
  has_surface: true
  roles: [storage]
  parent: cabinet
  companions:
  - {category: box}
  - {category: potted_plant}
  access_sides: [front]
  shape: {family: filing_cabinet}
- name: toy_chest
  kind: floor
  synonyms: [toy box, toy chest, toy storage]
  size:
    min: [0.63, 0.35, 0.315]
    typical: [0.9, 0.5, 0.45]
    max: [1.26, 0.7, 0.63]
  against_wall: true
  has_surface: true
  roles: [storage]
  parent: cabinet
  companions:
  - {category: toy}
  access_sides: [front]
  shape: {family: toy_chest}
- name: shoe_rack
  kind: floor
  synonyms: [shoe rack, shoe cabinet]
  size:
    min: [0.56, 0.35, 0.21]
    typical: [0.8, 0.5, 0.3]
    max: [1.12, 0.7, 0.42]
  against_wall: true
  has_surface: true
  roles: [storage]
  parent: cabinet
  companions:
  - {category: box}
  access_sides: [front]
  shape: {family: shoe_rack}
- name: coat_rack
  kind: floor
  synonyms: [coat rack, coat stand, hat stand]
  size:
    min: [0.35, 1.26, 0.35]
    typical: [0.5, 1.8, 0.5]
    max: [0.7, 2.52, 0.7]
  against_wall: true
  access_sides: [front]
  shape: {family: coat_rack}
- name: towel_rack
  kind: floor
  synonyms: [towel rack, towel rail, towel stand, towel bar]
  size:
    min: [0.42, 0.7, 0.21]
    typical: [0.6, 1.0, 0.3]
    max: [0.84, 1.4, 0.42]
  against_wall: true
  has_surface: true
  companions:
  - {category: towel}
  access_sides: [front]
  shape: {family: towel_rack}
- name: bathtub
  kind: floor
  synonyms: [bath tub, tub, bath]
  size:
    min: [1.19, 0.42, 0.525]
    typical: [1.7, 0.6, 0.75]
    max: [2.38, 0.84, 1.05]
  against_wall: true
  roles: [plumbing]
  access_sides: [front]
  density: 1500
  shape: {family: bathtub}
- name: shower
  kind: floor
  synonyms: [shower stall, shower cabin]
  size:
    min: [0.63, 1.4, 0.63]
    typical: [0.9, 2.0, 0.9]
    max: [1.26, 2.8, 1.26]
  against_wall: true
  roles: [plumbing]
  access_sides: [front]
  shape: {family: shower}
- name: toilet
  kind: floor
  synonyms: [wc, lavatory]
  size:
    min: [0.28, 0.546, 0.476]
    typical: [0.4, 0.78, 0.68]
    max: [0.56, 1.092, 0.952]
  against_wall: true
  roles: [plumbing]
  access_sides: [front]
  density: 1500
  shape: {family: toilet}
- name: sink
  kind: floor
  synonyms: [washbasin, wash basin, basin, bathroom sink, kitchen sink]
  size:
    min: [0.42, 0.595, 0.336]
    typical: [0.6, 0.85, 0.48]
    max: [0.84, 1.19, 0.672]
  against_wall: true
  has_surface: true
  roles: [plumbing]
  companions:
  - {category: soap_dispenser}
  - {category: toothbrush_holder}
  access_sides: [front]
  density: 1500
  shape: {family: sink}
- name: vanity
  kind: floor
  synonyms: [vanity unit, bathroom vanity, vanity cabinet, sink vanity, sink cabinet]
  size:
    min: [0.6, 0.8, 0.45]
    typical: [1.2, 0.85, 0.55]
    max: [2.0, 0.95, 0.65]
  against_wall: true
  has_surface: true
  roles: [plumbing, storage]
  companions:
  - {category: vessel_sink}
  - {category: soap_dispenser}
  - {category: toothbrush_holder}
  parent: cabinet  # a sink cabinet: its sinks stand on it (vessel_sink)
  shape: {family: casework, params: {rows: ["door:2"], top: stone}}
- name: refrigerator
  kind: floor
  synonyms: [fridge, fridge freezer, fridge-freezer]
  size:
    min: [0.525, 1.26, 0.49]
    typical: [0.75, 1.8, 0.7]
    max: [1.05, 2.52, 0.98]
  against_wall: true
  roles: [appliance]
  access_sides: [front]
  shape: {family: refrigerator}
- name: stove
  kind: floor
  synonyms: [range, cooker, cooktop, kitchen stove, gas stove, electric stove]
  size:
    min: [0.532, 0.644, 0.455]
    typical: [0.76, 0.92, 0.65]
    max: [1.064, 1.288, 0.91]
  against_wall: true
  has_surface: true
  roles: [appliance]
  companions:
  - {category: pot}
  access_sides: [front]
  shape: {family: stove}
- name: dishwasher
  kind: floor
  synonyms: [dish washer]
  size:
    min: [0.42, 0.595, 0.42]
    typical: [0.6, 0.85, 0.6]
    max: [0.84, 1.19, 0.84]
  against_wall: true
  roles: [appliance]
  access_sides: [front]
  shape: {family: dishwasher}
- name: washing_machine
  kind: floor
  synonyms: [washing machine, washer, clothes washer]
  size:
    min: [0.42, 0.595, 0.42]
    typical: [0.6, 0.85, 0.6]
    max: [0.84, 1.19, 0.84]
  against_wall: true
  roles: [appliance]
  access_sides: [front]
  shape: {family: washing_machine}
- name: rug
  kind: floor
  synonyms: [carpet, area rug, mat, floor mat]
  size:
    min: [1.4, 0.004, 0.98]
    typical: [2.0, 0.004, 1.4]
    max: [2.8, 0.004, 1.96]
  floor_covering: true
  roles: [floor_covering]
  outline: rectangular
  shape: {family: rug}
- name: floor_lamp
  kind: floor
  synonyms: [floor lamp, standing lamp, standard lamp]
  size:
    min: [0.28, 1.12, 0.28]
    typical: [0.4, 1.6, 0.4]
    max: [0.56, 2.24, 0.56]
  roles: [lighting]
  parent: lamp
  shape: {family: floor_lamp}
- name: plant
  kind: floor
  synonyms: [house plant, houseplant, floor plant, potted floor plant, fern, monstera]
  size:
    min: [0.315, 0.77, 0.315]
    typical: [0.45, 1.1, 0.45]
    max: [0.63, 1.54, 0.63]
  roles: [decor, plant]
  shape: {family: plant}
- name: piano
  kind: floor
  synonyms: [upright piano]
  size:
    min: [1.05, 0.84, 0.42]
    typical: [1.5, 1.2, 0.6]
    max: [2.1, 1.68, 0.84]
  against_wall: true
  has_surface: true
  companions:
  - {category: picture_frame}
  - {category: vase}
  access_sides: [front]
  shape: {family: piano}
- name: treadmill
  kind: floor
  synonyms: [running machine]
  size:
    min: [0.56, 0.98, 1.26]
    typical: [0.8, 1.4, 1.8]
    max: [1.12, 1.96, 2.52]
  against_wall: true
  roles: [exercise]
  access_sides: [back]
  shape: {family: treadmill}
- name: exercise_bike
  kind: floor
  synonyms: [exercise bike, stationary bike, spin bike]
  size:
    min: [0.42, 0.84, 0.77]
    typical: [0.6, 1.2, 1.1]
    max: [0.84, 1.68, 1.54]
  against_wall: true
  roles: [exercise]
  access_sides: [left, right]
  shape: {family: exercise_bike}
- name: pool_table
  kind: floor
  synonyms: [pool table, billiard table, snooker table]
  size:
    min: [1.75, 0.56, 0.98]
    typical: [2.5, 0.8, 1.4]
    max: [3.5, 1.12, 1.96]
  has_surface: true
  roles: [table_like]
  parent: table
  access_sides: [front, back, left, right]
  outline: rectangular
  shape: {family: pool_table}
- name: ping_pong_table
  kind: floor
  synonyms: [ping pong table, table tennis table]
  size:
    min: [1.918, 0.532, 1.064]
    typical: [2.74, 0.76, 1.52]
    max: [3.836, 1.064, 2.128]
  has_surface: true
  roles: [table_like]
  parent: table
  access_sides: [front, back, left, right]
  outline: rectangular
  shape: {family: ping_pong_table}
- name: play_mat
  kind: floor
  synonyms: [play mat, playmat, foam mat]
  size:
    min: [1.05, 0.004, 1.05]
    typical: [1.5, 0.004, 1.5]
    max: [2.1, 0.004, 2.1]
  floor_covering: true
  roles: [floor_covering]
  parent: rug
  shape: {family: play_mat}
- name: play_tent
  kind: floor
  synonyms: [play tent, teepee, tipi]
  size:
    min: [0.7, 0.84, 0.7]
    typical: [1.0, 1.2, 1.0]
    max: [1.4, 1.68, 1.4]
  roles: [toy]
  access_sides: [front]
  shape: {family: play_tent}
- name: bean_bag
  kind: floor
  synonyms: [bean bag, beanbag, bean bag chair]
  size:
    min: [0.56, 0.42, 0.56]
    typical: [0.8, 0.6, 0.8]
    max: [1.12, 0.84, 1.12]
  roles: [seat]
  parent: chair
  access_sides: [front]
  density: 90
  shape: {family: bean_bag}
- name: trash_can
  kind: floor
  synonyms: [trash can, bin, waste bin, garbage can, wastebasket, dustbin]
  size:
    min: [0.21, 0.315, 0.21]
    typical: [0.3, 0.45, 0.3]
    max: [0.42, 0.63, 0.42]
  shape: {family: trash_can}
- name: laundry_basket
  kind: floor
  synonyms: [laundry basket, hamper, laundry hamper]
  size:
    min: [0.315, 0.385, 0.245]
    typical: [0.45, 0.55, 0.35]
    max: [0.63, 0.77, 0.49]
  shape: {family: laundry_basket}
- name: easel
  kind: floor
  size:
    min: [0.42, 1.12, 0.42]
    typical: [0.6, 1.6, 0.6]
    max: [0.84, 2.24, 0.84]
  access_sides: [front]
  shape: {family: easel}
- name: radiator
  kind: floor
  synonyms: [heating radiator, panel radiator]
  size:
    min: [0.63, 0.42, 0.084]
    typical: [0.9, 0.6, 0.12]
    max: [1.26, 0.84, 0.168]
  against_wall: true
  density: 500
  shape: {family: radiator}
- name: rowing_machine
  kind: floor
  synonyms: [rower]
  size:
    min: [0.42, 0.63, 1.54]
    typical: [0.6, 0.9, 2.2]
    max: [0.84, 1.26, 3.08]
  against_wall: true
  roles: [exercise]
  shape: {family: fitness, params: {form: rower}}
- name: weight_bench
  kind: floor
  synonyms: [workout bench, exercise bench, bench press]
  size:
    min: [0.42, 0.35, 0.91]
    typical: [0.6, 0.5, 1.3]
    max: [0.84, 0.7, 1.82]
  roles: [exercise]
  shape: {family: fitness, params: {form: weight_bench}}
- name: dumbbell_rack
  kind: floor
  synonyms: [rack of dumbbells, weight rack, rack of weights]
  size:
    min: [0.84, 0.56, 0.35]
    typical: [1.2, 0.8, 0.5]
    max: [1.68, 1.12, 0.7]
  against_wall: true
  has_surface: true
  roles: [exercise]
  shape: {family: rack, params: {frame: posts, levels: 3, items: dumbbells, color: black}}
- name: water_cooler
  kind: floor
  synonyms: [water dispenser]
  size:
    min: [0.245, 0.77, 0.245]
    typical: [0.35, 1.1, 0.35]
    max: [0.49, 1.54, 0.49]
  roles: [appliance]
  shape: {family: appliance, params: {rows: ["door*2", "taps*1.2"], top: bottle}}
- name: towel_ladder
  kind: floor
  synonyms: [ladder shelf, blanket ladder]
  size:
    min: [0.35, 1.12, 0.21]
    typical: [0.5, 1.6, 0.3]
    max: [0.7, 2.24, 0.42]
  against_wall: true
  has_surface: true
  shape: {family: rail_frame, params: {form: ladder, items: shelves}}
- name: china_cabinet
  kind: floor
  synonyms: [display cabinet, hutch, vitrine, curio cabinet]
  size:
    min: [0.7, 1.33, 0.315]
    typical: [1.0, 1.9, 0.45]
    max: [1.4, 2.66, 0.63]
  against_wall: true
  has_surface: true
  roles: [storage]
  shape: {family: casework, params: {rows: ["door:2*2", "drawer:2*0.5", "glass:2*4"], top: crown}}
- name: yoga_mat
  kind: floor
  synonyms: [exercise mat]
  size: {min: [0.55, 0.003, 1.6], typical: [0.61, 0.006, 1.83], max: [0.8, 0.01, 2.0]}
  roles: [exercise, floor_covering]
  floor_covering: true
  shape: {family: soft_goods, params: {form: mat}}
- name: fireplace
  kind: floor
  synonyms: [hearth, fire place, mantelpiece]
  size:
    min: [1.05, 0.77, 0.315]
    typical: [1.5, 1.1, 0.45]
    max: [2.1, 1.54, 0.63]
  against_wall: true
  has_surface: true
  shape: {family: hearth, params: {form: fireplace}}
  roles: [decor]
- name: dressing_table
  kind: floor
  synonyms: [vanity table, makeup table]
  size: {min: [0.8, 1.2, 0.38], typical: [1.0, 1.45, 0.45], max: [1.4, 1.7, 0.55]}
  against_wall: true
  has_surface: true
  shape: {family: worktable, params: {base: legs, drawer: true, mirror: true}}
  roles: [table_like]
- name: changing_table
  kind: floor
  size:
    min: [0.63, 0.665, 0.385]
    typical: [0.9, 0.95, 0.55]
    max: [1.26, 1.33, 0.77]
  against_wall: true
  has_surface: true
  shape: {family: casework, params: {rows: ["drawer", "drawer", "drawer"], top: pad}}
  synonyms: [changing unit, baby changing table, nappy changing table, diaper changing table]
  roles: [baby, storage]
- name: rocking_chair
  kind: floor
  synonyms: [rocker, glider chair]
  size:
    min: [0.455, 0.735, 0.63]
    typical: [0.65, 1.05, 0.9]
    max: [0.91, 1.47, 1.26]
  roles: [seat]
  shape: {family: seat, params: {base: rockers, back: spindles, arms: wood}}
- name: guitar
  kind: floor
  size:
    min: [0.28, 0.7, 0.084]
    typical: [0.4, 1.0, 0.12]
    max: [0.56, 1.4, 0.168]
  against_wall: true
  shape: {family: instrument, params: {form: guitar}}
  synonyms: [acoustic guitar, classical guitar, electric guitar]
  roles: [instrument]
- name: luggage_rack
  kind: floor
  synonyms: [suitcase stand, luggage stand, folding luggage rack]
  size:
    min: [0.49, 0.385, 0.315]
    typical: [0.7, 0.55, 0.45]
    max: [0.98, 0.77, 0.63]
  has_surface: true
  shape: {family: rail_frame, params: {form: luggage}}
- name: wine_rack
  kind: floor
  size:
    min: [0.42, 0.7, 0.21]
    typical: [0.6, 1.0, 0.3]
    max: [0.84, 1.4, 0.42]
  against_wall: true
  roles: [storage]
  shape: {family: lattice_rack, params: {items: wine}}
