# Object types of shops: supermarkets, pharmacies, book, clothing, hardware and electronics stores, florists,
# salons and barbers, post offices and banks. See docs/knowledge.md.
objects:
- name: checkout_counter
  kind: floor
  parent: counter
  synonyms: [checkout, checkout lane, cash desk, till point, checkout desk, check-out counter, sales counter, cash counter]
  size: {min: [1.2, 0.85, 0.6], typical: [2.2, 1.4, 0.8], max: [3.5, 1.6, 1.0]}
  has_surface: true
  roles: [counter, retail_fixture]
  companions:
  - {category: cash_register}
  - {category: card_terminal}
  shape: {family: counter_unit, params: {front: panel, conveyor: true, top: steel}}
- name: service_counter
  kind: floor
  parent: counter
  synonyms: [teller counter, bank counter, pharmacy counter, post office counter, dispensing counter, ticket counter, service desk, shop counter]
  size: {min: [1.2, 1.0, 0.55], typical: [2.0, 1.45, 0.7], max: [5.0, 1.6, 0.9]}
  has_surface: true
  roles: [counter]
  companions:
  - {category: monitor}
  - {category: card_terminal}
  shape: {family: counter_unit, params: {front: panel, glass: screen}}
- name: cash_register
  kind: small
  synonyms: [till, register, cash till, point of sale, pos system, cashier machine]
  size: {min: [0.3, 0.2, 0.3], typical: [0.42, 0.35, 0.42], max: [0.5, 0.5, 0.5]}
  surfaces: [checkout_counter, role:counter, counter, bar_counter]
  roles: [machine, electronics]
  shape: {family: countertop_appliance, params: {form: register}}
- name: card_terminal
  kind: small
  synonyms: [card reader, payment terminal, card machine, pos terminal, chip and pin machine]
  size: {min: [0.07, 0.06, 0.12], typical: [0.09, 0.1, 0.17], max: [0.12, 0.15, 0.22]}
  surfaces: [role:counter, counter, checkout_counter]
  roles: [electronics]
  shape: {family: countertop_appliance, params: {form: card_terminal}}
- name: shopping_cart
  kind: floor
  synonyms: [shopping trolley, grocery cart, supermarket trolley, supermarket cart]
  size: {min: [0.5, 0.9, 0.75], typical: [0.6, 1.0, 0.95], max: [0.7, 1.1, 1.1]}
  roles: [mobility, container]
  shape: {family: container, params: {form: cart}}
- name: shopping_basket
  kind: floor
  synonyms: [shop basket, grocery basket, hand basket, shopping baskets]
  size: {min: [0.35, 0.25, 0.25], typical: [0.45, 0.4, 0.32], max: [0.5, 0.5, 0.38]}
  roles: [container, stackable]
  shape: {family: container, params: {form: shopping_basket, color: red}}
- name: gondola_shelving
  kind: floor
  parent: shelving_unit
  synonyms: [gondola, gondola shelf, gondola shelves, supermarket shelf, supermarket shelves, store shelving, shop shelving, aisle shelving, grocery shelf, retail shelving, pharmacy shelf, pharmacy shelves]
  size: {min: [0.9, 1.2, 0.5], typical: [1.2, 1.8, 0.9], max: [1.4, 2.4, 1.3]}
  has_surface: true
  roles: [retail_fixture, display_surface, storage]
  shape: {family: rack, params: {frame: posts, double: true, back: pegboard, base: kick, header: true, items: products, levels: 5}}
- name: wall_shelving
  kind: floor
  parent: shelving_unit
  synonyms: [wall gondola, wall shelf unit, shop wall shelving, wall bay, retail wall shelving]
  size: {min: [0.9, 1.4, 0.35], typical: [1.2, 2.0, 0.45], max: [1.4, 2.4, 0.6]}
  against_wall: true
  has_surface: true
  roles: [retail_fixture, display_surface, storage]
  shape: {family: rack, params: {frame: posts, back: pegboard, base: kick, header: true, items: products, levels: 5}}
- name: wire_shelving
  kind: floor
  parent: shelving_unit
  synonyms: [wire shelf, metal shelving, chrome shelving, storage rack, wire rack, metro shelving, industrial shelving]
  size: {min: [0.6, 0.9, 0.35], typical: [1.2, 1.8, 0.45], max: [1.8, 2.1, 0.6]}
  against_wall: true
  has_surface: true
  roles: [storage]
  shape: {family: rack, params: {frame: wire, items: boxes, levels: 5}}
- name: display_case
  kind: floor
  synonyms: [glass display case, showcase, glass showcase, display counter, jewellery counter, jewelry counter, glass counter, glass case]
  size: {min: [0.8, 0.85, 0.45], typical: [1.5, 0.95, 0.55], max: [2.5, 1.1, 0.7]}
  has_surface: true
  roles: [retail_fixture, display_surface, counter]
  shape: {family: counter_unit, params: {front: panel, glass: box, items: jewelry}}
- name: display_tower
  kind: floor
  synonyms: [glass tower, tower showcase, glass display cabinet, tower display case, trophy cabinet]
  size: {min: [0.4, 1.6, 0.4], typical: [0.5, 1.8, 0.5], max: [0.9, 2.1, 0.6]}
  against_wall: true
  roles: [retail_fixture, display_surface]
  shape: {family: counter_unit, params: {front: panel, glass: tower, items: products}}
- name: display_table
  kind: floor
  synonyms: [merchandise table, retail table, display tables, product table, nesting display table, feature table]
  size: {min: [0.8, 0.6, 0.6], typical: [1.5, 0.8, 0.9], max: [2.4, 0.95, 1.2]}
  has_surface: true
  roles: [retail_fixture, display_surface, table_like]
  parent: table
  companions:
  - {category: folded_clothes}
  - {category: book}
  shape: {family: worktable, params: {base: panel, shelf: true}}
- name: clothing_rack
  kind: floor
  synonyms: [clothes rack, garment rack, clothes rail, clothing rail, rolling rack, garment rail, dress rack]
  size: {min: [0.9, 1.3, 0.45], typical: [1.5, 1.6, 0.5], max: [2.0, 1.9, 0.6]}
  roles: [retail_fixture, storage, clothing]
  shape: {family: rail_frame, params: {form: garment}}
- name: mannequin
  kind: floor
  synonyms: [shop mannequin, display mannequin, store dummy, window dummy, manikin]
  size: {min: [0.4, 1.6, 0.3], typical: [0.5, 1.85, 0.35], max: [0.6, 2.0, 0.45]}
  roles: [retail_fixture, clothing]
  shape: {family: figure, params: {form: mannequin}}
- name: shoe_display
  kind: floor
  synonyms: [shoe wall, shoe shelves, shoe display shelf, shoe stand]
  size: {min: [0.6, 1.2, 0.3], typical: [1.0, 1.6, 0.35], max: [1.5, 2.2, 0.45]}
  against_wall: true
  has_surface: true
  roles: [retail_fixture, display_surface]
  shape: {family: rack, params: {frame: panel, back: panel, levels: 5, items: shoes}}
- name: fitting_room_bench
  kind: floor
  synonyms: [changing room bench, shoe bench, try-on bench]
  size: {min: [0.8, 0.4, 0.35], typical: [1.2, 0.45, 0.4], max: [1.8, 0.5, 0.5]}
  roles: [seat]
  parent: bench
  shape: {family: bench, params: {cushion: true, shelf: true}}
- name: produce_stand
  kind: floor
  synonyms: [produce display, fruit stand, vegetable stand, fruit and vegetable display, produce table, fruit display]
  size: {min: [1.0, 0.8, 0.8], typical: [1.6, 1.0, 1.0], max: [2.4, 1.4, 1.4]}
  roles: [retail_fixture, display_surface, food]
  shape: {family: container, params: {form: tiered}}
- name: flower_stand
  kind: floor
  synonyms: [florist stand, flower display, tiered flower stand, bucket stand, flower rack]
  size: {min: [0.8, 0.8, 0.6], typical: [1.4, 1.1, 0.9], max: [2.0, 1.6, 1.2]}
  against_wall: true
  roles: [retail_fixture, plant]
  shape: {family: container, params: {form: tiered, contents: flowers}}
- name: flower_bucket
  kind: floor
  synonyms: [florist bucket, bucket of flowers, flower pail, cut flower bucket]
  size: {min: [0.22, 0.45, 0.22], typical: [0.3, 0.7, 0.3], max: [0.4, 1.0, 0.4]}
  roles: [plant, container]
  front: none
  shape: {family: container, params: {form: bucket, contents: flowers, handle: false, material: metal}}
- name: cooler
  kind: floor
  parent: refrigerator
  synonyms: [drinks fridge, beverage cooler, display fridge, reach-in cooler, glass door fridge, drinks cooler, soda fridge, upright cooler, fridge with glass door, refrigerated display, refrigerated display unit, refrigerated shelf, chiller cabinet, chilled display, upright chiller]
  size: {min: [0.6, 1.6, 0.6], typical: [0.7, 2.0, 0.75], max: [2.0, 2.2, 0.9]}
  against_wall: true
  roles: [appliance, retail_fixture]
  shape: {family: appliance, params: {rows: [glass], header: true, items: bottles, color: black}}
- name: ice_cream_freezer
  kind: floor
  synonyms: [ice cream cabinet, glass top freezer, display freezer, dipping cabinet, gelato cabinet]
  size: {min: [0.8, 0.8, 0.6], typical: [1.3, 0.9, 0.68], max: [2.0, 1.0, 0.9]}
  against_wall: true
  roles: [appliance, retail_fixture]
  shape: {family: appliance, params: {rows: [panel], top: glass_lid}}
- name: deli_counter
  kind: floor
  parent: counter
  synonyms: [deli case, butcher counter, meat counter, refrigerated display case, deli display, cheese counter, fish counter, serve-over counter]
  size: {min: [1.2, 1.1, 0.8], typical: [2.5, 1.25, 1.0], max: [4.0, 1.4, 1.2]}
  roles: [counter, retail_fixture, appliance]
  companions:
  - {category: food_scale}
  shape: {family: counter_unit, params: {front: panel, glass: curved, items: meats, material: light}}
- name: bakery_display
  kind: floor
  synonyms: [bakery case, pastry case, pastry display, cake display, cake cabinet, bakery counter, pastry counter]
  size: {min: [0.9, 1.1, 0.7], typical: [1.8, 1.3, 0.9], max: [3.0, 1.5, 1.1]}
  roles: [counter, retail_fixture]
  shape: {family: counter_unit, params: {front: panel, glass: curved, items: pastries}}
- name: bread_rack
  kind: floor
  synonyms: [bread shelf, bread display, bakery rack, bread shelves]
  size: {min: [0.8, 1.2, 0.35], typical: [1.2, 1.8, 0.45], max: [2.0, 2.2, 0.6]}
  against_wall: true
  roles: [retail_fixture, food]
  shape: {family: rack, params: {frame: panel, back: panel, levels: 5, items: bread}}
- name: food_scale
  kind: small
  synonyms: [weighing scale, kitchen scale, deli scale, produce scale, digital scale, shop scale, scales]
  size: {min: [0.2, 0.05, 0.2], typical: [0.35, 0.15, 0.35], max: [0.45, 0.5, 0.45]}
  surfaces: [role:counter, counter, deli_counter]
  roles: [appliance]
  shape: {family: countertop_appliance, params: {form: scale}}
- name: brochure_rack
  kind: floor
  synonyms: [leaflet stand, literature rack, brochure stand, pamphlet rack, leaflet holder]
  size: {min: [0.3, 1.0, 0.3], typical: [0.4, 1.5, 0.35], max: [0.6, 1.8, 0.45]}
  roles: [signage, retail_fixture]
  shape: {family: rack, params: {frame: panel, back: panel, levels: 6, items: magazines}}
- name: queue_barrier
  kind: floor
  synonyms: [stanchion, stanchions, queue stanchion, belt barrier, crowd control barrier, rope barrier, queue line barrier, queue posts]
  size: {min: [0.8, 0.9, 0.3], typical: [1.8, 0.95, 0.34], max: [3.0, 1.05, 0.4]}
  roles: [signage]
  shape: {family: rail_frame, params: {form: queue}}
- name: security_gate
  kind: floor
  synonyms: [anti-theft gate, security pedestals, eas gate, security sensor gate, theft detector]
  size: {min: [0.6, 1.4, 0.3], typical: [0.9, 1.6, 0.4], max: [1.2, 1.8, 0.5]}
  roles: [safety, retail_fixture]
  shape: {family: kiosk, params: {form: gate}}
- name: pegboard
  kind: wall
  synonyms: [peg board, tool board, slatwall, pegboard wall]
  size: {min: [0.6, 0.6, 0.05], typical: [1.2, 0.9, 0.1], max: [2.4, 1.8, 0.2]}
  roles: [storage, tool, retail_fixture]
  wall_height: 1.45
  shape: {family: wall_board, params: {surface: pegboard, frame: none}}
- name: tool_chest
  kind: floor
  synonyms: [tool cabinet, roll cab, rolling tool chest, toolbox cabinet, mechanic's tool chest]
  size: {min: [0.5, 0.7, 0.4], typical: [0.7, 1.0, 0.45], max: [1.4, 1.3, 0.6]}
  against_wall: true
  has_surface: true
  roles: [storage, tool]
  parent: cabinet
  shape: {family: casework, params: {rows: ["drawer*2", drawer, drawer, drawer, drawer, drawer], base: casters, color: red, top: stone}}
- name: toolbox
  kind: small
  synonyms: [tool box, tool case, tool kit]
  size: {min: [0.3, 0.15, 0.15], typical: [0.5, 0.3, 0.25], max: [0.7, 0.4, 0.35]}
  surfaces: [workbench, role:table_like, role:floor_covering, role:storage]
  roles: [tool, container]
  shape: {family: container, params: {form: toolbox}}
- name: shopping_bag
  kind: small
  synonyms: [paper bag, carrier bag, gift bag, shopping bags]
  size: {min: [0.2, 0.25, 0.08], typical: [0.32, 0.42, 0.12], max: [0.45, 0.55, 0.2]}
  surfaces: [role:counter, role:floor_covering, role:table_like]
  roles: [container]
  shape: {family: accessory, params: {form: shopping_bag}}
- name: gift_box
  kind: small
  synonyms: [present, gift, wrapped gift, wrapped present, gift boxes]
  size: {min: [0.1, 0.08, 0.1], typical: [0.25, 0.2, 0.25], max: [0.5, 0.4, 0.5]}
  surfaces: [role:table_like, role:storage, display_table, role:floor_covering]
  roles: [decor, container]
  shape: {family: accessory, params: {form: gift_box}}
- name: pill_bottle
  kind: small
  synonyms: [medicine bottle, pill container, prescription bottle, pill bottles, medication]
  size: {min: [0.03, 0.05, 0.03], typical: [0.04, 0.08, 0.04], max: [0.07, 0.14, 0.07]}
  surfaces: [role:storage, role:counter, gondola_shelving]
  roles: [medical, container]
  front: none
  density: 1500
  shape: {family: labware, params: {form: pill_bottle}}
# --- salons and barbers
- name: salon_chair
  kind: floor
  synonyms: [styling chair, hair salon chair, hairdressing chair, hydraulic chair, hairdresser chair]
  size: {min: [0.55, 0.85, 0.65], typical: [0.65, 0.95, 0.8], max: [0.75, 1.1, 0.95]}
  roles: [seat]
  parent: chair
  shape: {family: seat, params: {base: pedestal, back: upholstered, arms: padded, footrest: plate, upholstered: true, color: black}}
- name: barber_chair
  kind: floor
  synonyms: [barber's chair, barbers chair, barbershop chair]
  size: {min: [0.6, 1.05, 0.75], typical: [0.65, 1.25, 0.9], max: [0.75, 1.4, 1.1]}
  roles: [seat]
  parent: chair
  shape: {family: seat, params: {base: pedestal, back: upholstered, arms: padded, footrest: bar, headrest: true, upholstered: true, color: red}}
- name: hair_dryer_chair
  kind: floor
  synonyms: [hood dryer, salon dryer, hooded hair dryer, dryer chair, salon hood dryer]
  size: {min: [0.55, 1.4, 0.9], typical: [0.65, 1.6, 1.1], max: [0.75, 1.8, 1.3]}
  roles: [seat, appliance]
  parent: chair
  shape: {family: seat, params: {base: legs, back: upholstered, arms: padded, hood: true, upholstered: true, material: metal}}
- name: shampoo_station
  kind: floor
  synonyms: [shampoo bowl, backwash unit, backwash, hair washing station, wash basin chair, shampoo sink]
  size: {min: [0.6, 0.9, 1.1], typical: [0.7, 1.0, 1.4], max: [0.85, 1.1, 1.7]}
  against_wall: true
  roles: [seat, plumbing]
  shape: {family: treatment_chair, params: {form: shampoo, color: black}}
- name: styling_station
  kind: floor
  synonyms: [salon station, hair station, barber station, styling unit, salon mirror station, mirror station]
  size: {min: [0.6, 1.6, 0.35], typical: [0.9, 1.9, 0.45], max: [1.4, 2.2, 0.6]}
  against_wall: true
  has_surface: true
  roles: [storage, table_like]
  companions:
  - {category: hair_dryer}
  - {category: salon_chair, motif: in_front_of}
  shape: {family: worktable, params: {base: panel, mirror: true, drawer: true}}
- name: salon_trolley
  kind: floor
  synonyms: [hairdressing trolley, salon cart, beauty trolley, hair trolley]
  size: {min: [0.3, 0.7, 0.3], typical: [0.38, 0.85, 0.38], max: [0.5, 1.0, 0.5]}
  has_surface: true
  roles: [storage, mobility]
  shape: {family: rack, params: {frame: posts, levels: 4, items: bottles, base: casters, color: black}}
- name: hair_dryer
  kind: small
  synonyms: [blow dryer, blow-dryer, hairdryer, hair drier, blowdryer]
  size: {min: [0.18, 0.18, 0.07], typical: [0.25, 0.23, 0.09], max: [0.3, 0.3, 0.12]}
  surfaces: [styling_station, role:table_like, role:storage]
  roles: [appliance]
  shape: {family: accessory, params: {form: hair_dryer}}
- name: manicure_table
  kind: floor
  synonyms: [nail table, nail station, manicure station, nail bar]
  size: {min: [0.8, 0.72, 0.4], typical: [1.1, 0.76, 0.5], max: [1.4, 0.8, 0.6]}
  has_surface: true
  roles: [table_like]
  parent: table
  companions:
  - {category: desk_lamp}
  - {category: chair, motif: face_to_face}
  shape: {family: worktable, params: {base: panel, drawer: true, top: laminate}}
- name: pedicure_chair
  kind: floor
  synonyms: [pedicure spa, pedicure throne, foot spa chair, pedicure station]
  size: {min: [0.75, 1.05, 1.2], typical: [0.9, 1.2, 1.5], max: [1.1, 1.4, 1.8]}
  against_wall: true
  roles: [seat, plumbing]
  shape: {family: treatment_chair, params: {form: pedicure}}
- name: barber_pole
  kind: wall
  synonyms: [barber's pole, barbers pole]
  size: {min: [0.15, 0.5, 0.18], typical: [0.22, 0.8, 0.25], max: [0.3, 1.2, 0.35]}
  roles: [signage, decor]
  wall_height: 1.8
  shape: {family: wall_board, params: {surface: barber_pole, frame: none}}
# --- post office and bank
- name: mailbox
  kind: floor
  synonyms: [postbox, post box, mail drop box, letter box, pillar box, collection box]
  size: {min: [0.4, 1.0, 0.4], typical: [0.5, 1.3, 0.5], max: [0.65, 1.6, 0.65]}
  roles: [container]
  shape: {family: kiosk, params: {form: postbox}}
- name: parcel_locker
  kind: floor
  synonyms: [parcel lockers, package locker, pickup locker, post locker]
  size: {min: [0.9, 1.6, 0.5], typical: [1.8, 1.9, 0.6], max: [3.0, 2.1, 0.7]}
  against_wall: true
  roles: [storage]
  shape: {family: casework, params: {rows: ["door:5", "door:5", "door:5", "panel:1*0.8", "door:5", "door:5"], color: yellow, base: plinth, handle: knob}}
- name: pigeonholes
  kind: floor
  synonyms: [pigeonhole, mail sorter, mail sorting rack, mail slots, pigeon holes, mailboxes]
  plurals: [pigeonholes]
  size: {min: [0.6, 0.6, 0.3], typical: [1.0, 1.2, 0.35], max: [2.0, 2.0, 0.45]}
  against_wall: true
  has_surface: true
  roles: [storage]
  shape: {family: lattice_rack, params: {items: mail}}
- name: atm
  kind: floor
  synonyms: [cash machine, cashpoint, cash dispenser, bank machine, automated teller machine, atms]
  size: {min: [0.5, 1.4, 0.6], typical: [0.6, 1.6, 0.75], max: [0.8, 1.8, 0.9]}
  against_wall: true
  roles: [machine, electronics]
  shape: {family: kiosk, params: {form: atm}}
