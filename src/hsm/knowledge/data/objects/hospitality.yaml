# Object types of hotels, lobbies and waiting areas: see docs/knowledge.md.
objects:
- name: luggage_cart
  kind: floor
  synonyms: [bellman's cart, bellhop cart, luggage trolley, baggage cart, hotel luggage cart, birdcage luggage cart]
  size: {min: [0.9, 1.7, 0.55], typical: [1.1, 1.85, 0.62], max: [1.3, 2.0, 0.7]}
  roles: [mobility]
  shape: {family: rail_frame, params: {form: luggage_cart}}
- name: housekeeping_cart
  kind: floor
  synonyms: [housekeeping trolley, maid cart, cleaning cart, janitor cart, room service cart, linen cart]
  size: {min: [0.9, 1.1, 0.45], typical: [1.2, 1.3, 0.55], max: [1.6, 1.5, 0.7]}
  roles: [mobility, cleaning, storage]
  shape: {family: rack, params: {frame: posts, levels: 3, items: towels, base: casters, handle: true, color: grey}}
- name: minibar
  kind: floor
  synonyms: [mini fridge, minifridge, mini-fridge, bar fridge, compact fridge, hotel fridge]
  size: {min: [0.4, 0.45, 0.42], typical: [0.45, 0.55, 0.5], max: [0.55, 0.9, 0.6]}
  against_wall: true
  has_surface: true
  roles: [appliance]
  parent: refrigerator
  companions:
  - {category: glass}
  shape: {family: appliance, params: {rows: [door], color: black}}
- name: service_bell
  kind: small
  synonyms: [reception bell, desk bell, call bell, counter bell, hotel bell, bell]
  size: {min: [0.07, 0.05, 0.07], typical: [0.09, 0.07, 0.09], max: [0.12, 0.1, 0.12]}
  surfaces: [reception_desk, role:counter, counter]
  roles: [decor]
  front: none
  shape: {family: decor_piece, params: {form: bell}}
- name: beam_seating
  kind: floor
  synonyms: [beam chairs, airport seating, linked seating, waiting room seating, tandem seating, bench of linked seats]
  size: {min: [1.1, 0.75, 0.55], typical: [1.7, 0.8, 0.62], max: [3.0, 0.9, 0.7]}
  against_wall: true
  roles: [seat]
  shape: {family: row_seating, params: {form: beam, seats: 3}}
- name: pew
  kind: floor
  synonyms: [church pew, church bench, pews, chapel bench]
  size: {min: [1.5, 0.85, 0.45], typical: [2.5, 0.95, 0.55], max: [4.5, 1.05, 0.65]}
  roles: [seat]
  parent: bench
  shape: {family: row_seating, params: {form: pew}}
- name: turnstile
  kind: floor
  synonyms: [tripod turnstile, entry gate, ticket barrier, access gate, waist-high turnstile, speed gate]
  size: {min: [0.7, 0.9, 0.4], typical: [0.9, 1.0, 0.6], max: [1.2, 1.1, 0.9]}
  roles: [safety, machine]
  shape: {family: kiosk, params: {form: turnstile}}
- name: guest_chair
  kind: floor
  synonyms: [visitor chair, waiting room chair, reception chair, lobby chair, side armchair, waiting chair]
  size: {min: [0.55, 0.75, 0.6], typical: [0.7, 0.85, 0.7], max: [0.9, 1.0, 0.9]}
  roles: [seat]
  parent: chair
  shape: {family: seat, params: {base: legs, back: upholstered, arms: padded, upholstered: true}}
- name: directory_board
  kind: wall
  synonyms: [building directory, lobby directory, wayfinding sign, floor directory, information board]
  size: {min: [0.5, 0.6, 0.02], typical: [0.8, 1.0, 0.03], max: [1.5, 2.0, 0.08]}
  roles: [signage, wall_display]
  shape: {family: wall_board, params: {surface: menu, frame: metal}}
- name: neon_sign
  kind: wall
  synonyms: [neon light, neon, led neon sign, neon lights]
  size: {min: [0.3, 0.2, 0.03], typical: [0.9, 0.4, 0.05], max: [2.5, 1.2, 0.1]}
  roles: [decor, lighting, signage]
  shape: {family: wall_board, params: {surface: neon, frame: none}}
- name: disco_ball
  kind: ceiling
  synonyms: [mirror ball, glitter ball, disco mirror ball]
  size: {min: [0.2, 0.3, 0.2], typical: [0.4, 0.8, 0.4], max: [0.8, 1.5, 0.8]}
  roles: [decor, lighting]
  front: none
  shape: {family: orb, params: {form: mirror_ball}}
- name: laundry_cart
  kind: floor
  synonyms: [laundry trolley, wheeled laundry basket, laundry cart, rolling laundry bin, laundromat cart]
  size: {min: [0.5, 0.75, 0.4], typical: [0.7, 0.9, 0.5], max: [0.9, 1.1, 0.65]}
  roles: [cleaning, mobility, container]
  shape: {family: container, params: {form: laundry_cart}}
