# Object types of offices, meeting rooms, receptions and server rooms: see docs/knowledge.md.
objects:
- name: conference_table
  kind: floor
  synonyms: [meeting table, boardroom table, board table, conference tables]
  size: {min: [1.8, 0.72, 0.9], typical: [3.6, 0.75, 1.3], max: [7.0, 0.78, 1.8]}
  has_surface: true
  roles: [table_like]
  parent: table
  companions:
  - {category: office_chair, motif: rectangular_perimeter}
  - {category: conference_phone}
  - {category: laptop}
  shape: {family: worktable, params: {base: double_pedestal, shape: oval}}
- name: standing_desk
  kind: floor
  synonyms: [sit-stand desk, sit stand desk, height adjustable desk, stand-up desk, adjustable desk]
  size: {min: [1.0, 0.7, 0.6], typical: [1.4, 1.1, 0.7], max: [2.0, 1.25, 0.85]}
  against_wall: true
  has_surface: true
  roles: [table_like]
  parent: desk
  companions:
  - {category: monitor}
  - {category: keyboard}
  - {category: mouse}
  shape: {family: worktable, params: {base: tstand, top: laminate}}
- name: reception_desk
  kind: floor
  synonyms: [front desk, reception counter, welcome desk, check-in desk, check-in counter, hotel reception desk, concierge desk, information desk, help desk]
  size: {min: [1.4, 1.0, 0.6], typical: [2.4, 1.1, 0.8], max: [4.5, 1.2, 1.2]}
  has_surface: true
  roles: [counter, table_like]
  companions:
  - {category: monitor}
  - {category: desk_phone}
  - {category: service_bell}
  - {category: office_chair, motif: in_front_of}
  shape: {family: counter_unit, params: {front: panel, ledge: true}}
- name: cubicle
  kind: floor
  synonyms: [office cubicle, cubicle workstation, office pod, workstation pod]
  size: {min: [1.4, 1.2, 1.4], typical: [1.8, 1.35, 1.6], max: [2.5, 1.7, 2.5]}
  has_surface: true
  roles: [table_like]
  companions:
  - {category: office_chair, motif: in_front_of}
  - {category: monitor}
  shape: {family: worktable, params: {base: panel, carrel: true, top: laminate}}
- name: photocopier
  kind: floor
  synonyms: [copier, copy machine, photocopy machine, multifunction printer, office printer, xerox machine]
  size: {min: [0.55, 0.9, 0.55], typical: [0.65, 1.2, 0.7], max: [1.2, 1.4, 0.9]}
  against_wall: true
  roles: [machine, office_supply, electronics]
  shape: {family: appliance, params: {rows: [drawer, drawer, drawer, "panel*1.5"], top: copier, base: casters}}
- name: paper_shredder
  kind: floor
  synonyms: [shredder, document shredder]
  size: {min: [0.25, 0.35, 0.18], typical: [0.35, 0.6, 0.25], max: [0.55, 0.9, 0.45]}
  against_wall: true
  roles: [machine, office_supply]
  shape: {family: device, params: {form: shredder}}
- name: server_rack
  kind: floor
  synonyms: [server cabinet, network rack, server, data rack, rack cabinet, servers]
  size: {min: [0.5, 1.2, 0.6], typical: [0.6, 2.0, 1.0], max: [0.8, 2.3, 1.2]}
  against_wall: true
  roles: [electronics, appliance]
  shape: {family: appliance, params: {rows: [units], color: black, base: feet}}
- name: safe
  kind: floor
  synonyms: [strongbox, safe box, vault, strong box, floor safe]
  size: {min: [0.3, 0.3, 0.3], typical: [0.5, 0.6, 0.5], max: [1.0, 1.8, 0.8]}
  against_wall: true
  has_surface: true
  roles: [storage]
  shape: {family: casework, params: {rows: [safe], color: grey, base: none, handle: none}}
- name: flipchart
  kind: floor
  synonyms: [flip chart, flipchart easel, flip board]
  size: {min: [0.6, 1.6, 0.5], typical: [0.7, 1.9, 0.6], max: [0.9, 2.1, 0.8]}
  roles: [wall_display, signage]
  shape: {family: pole_stand, params: {base: tripod, head: sign}}
- name: lectern
  kind: floor
  synonyms: [podium, speaker's stand, speaking stand, reading stand]
  size: {min: [0.45, 1.0, 0.4], typical: [0.6, 1.2, 0.5], max: [0.9, 1.3, 0.7]}
  has_surface: true
  roles: [table_like]
  companions:
  - {category: chair, motif: in_front_of}
  shape: {family: podium, params: {form: lectern}}
- name: conference_phone
  kind: small
  synonyms: [speakerphone, conference speakerphone, polycom]
  size: {min: [0.2, 0.04, 0.18], typical: [0.3, 0.05, 0.27], max: [0.4, 0.08, 0.35]}
  surfaces: [conference_table, role:table_like]
  roles: [electronics, office_supply]
  front: none
  shape: {family: device, params: {form: conference_phone}}
- name: stapler
  kind: small
  synonyms: [desk stapler, staple gun]
  size: {min: [0.04, 0.04, 0.12], typical: [0.05, 0.06, 0.17], max: [0.07, 0.09, 0.25]}
  surfaces: [desk, role:table_like]
  roles: [office_supply]
  shape: {family: desk_item, params: {form: stapler}}
- name: calculator
  kind: small
  synonyms: [pocket calculator, desk calculator, adding machine]
  size: {min: [0.07, 0.01, 0.12], typical: [0.09, 0.02, 0.16], max: [0.12, 0.04, 0.2]}
  surfaces: [desk, role:table_like, role:counter]
  roles: [office_supply, electronics]
  shape: {family: desk_item, params: {form: calculator}}
- name: letter_tray
  kind: small
  synonyms: [paper tray, document tray, in-tray, inbox tray, filing tray, desk tray]
  size: {min: [0.24, 0.06, 0.3], typical: [0.26, 0.2, 0.34], max: [0.3, 0.35, 0.38]}
  surfaces: [desk, role:table_like, filing_cabinet]
  roles: [office_supply, container]
  shape: {family: desk_item, params: {form: letter_tray, color: black}}
- name: binder
  kind: small
  synonyms: [ring binder, folder, file folder, lever arch file, binders, ring file]
  size: {min: [0.03, 0.25, 0.22], typical: [0.06, 0.3, 0.28], max: [0.09, 0.33, 0.3]}
  surfaces: [bookshelf, role:storage, desk, role:table_like]
  roles: [office_supply, stackable]
  density: 700
  shape: {family: desk_item, params: {form: binder}}
- name: notebook
  kind: small
  synonyms: [notepad, exercise book, jotter, journal, writing pad, spiral notebook, legal pad]
  size: {min: [0.1, 0.005, 0.15], typical: [0.21, 0.015, 0.29], max: [0.25, 0.03, 0.33]}
  surfaces: [desk, role:table_like, student_desk]
  roles: [office_supply, stackable, piled]
  density: 700
  shape: {family: desk_item, params: {form: notebook}}
- name: desk_organizer
  kind: small
  synonyms: [desk tidy, desk caddy, stationery organizer, stationery holder]
  size: {min: [0.15, 0.08, 0.1], typical: [0.3, 0.15, 0.15], max: [0.45, 0.25, 0.25]}
  surfaces: [desk, role:table_like]
  roles: [office_supply, container]
  shape: {family: desk_item, params: {form: organizer}}
- name: clipboard
  kind: small
  synonyms: [clip board, clipboards]
  size: {min: [0.2, 0.01, 0.28], typical: [0.23, 0.02, 0.32], max: [0.25, 0.03, 0.36]}
  surfaces: [desk, role:table_like, role:counter]
  roles: [office_supply]
  shape: {family: desk_item, params: {form: clipboard}}
- name: magazine
  kind: small
  synonyms: [magazines, periodical, glossy magazine]
  size: {min: [0.15, 0.004, 0.2], typical: [0.21, 0.008, 0.28], max: [0.3, 0.02, 0.4]}
  surfaces: [coffee_table, role:table_like, magazine_rack, role:storage]
  roles: [stackable, piled]
  density: 700
  shape: {family: desk_item, params: {form: magazine}}
- name: bookends
  kind: small
  synonyms: [book ends, bookend, pair of bookends]
  size: {min: [0.2, 0.12, 0.1], typical: [0.4, 0.2, 0.14], max: [0.8, 0.3, 0.2]}
  surfaces: [bookshelf, role:storage, desk, wall_shelf]
  roles: [decor]
  shape: {family: desk_item, params: {form: bookends}}
- name: tape_dispenser
  kind: small
  synonyms: [sellotape dispenser, scotch tape dispenser, tape holder]
  size: {min: [0.04, 0.05, 0.1], typical: [0.06, 0.07, 0.15], max: [0.08, 0.1, 0.2]}
  surfaces: [desk, role:table_like, role:counter]
  roles: [office_supply]
  shape: {family: desk_item, params: {form: tape_dispenser}}
- name: file_box
  kind: small
  synonyms: [archive box, document box, banker's box, file storage box, filing box]
  size: {min: [0.25, 0.2, 0.3], typical: [0.3, 0.28, 0.38], max: [0.4, 0.35, 0.45]}
  surfaces: [role:storage, desk, role:floor_covering]
  roles: [office_supply, container, stackable]
  density: 700
  shape: {family: desk_item, params: {form: file_box}}
- name: desk_calendar
  kind: small
  synonyms: [tent calendar, table calendar, desktop calendar]
  size: {min: [0.12, 0.1, 0.07], typical: [0.18, 0.14, 0.1], max: [0.25, 0.2, 0.14]}
  surfaces: [desk, role:table_like]
  roles: [office_supply]
  density: 700
  shape: {family: desk_item, params: {form: desk_calendar}}
- name: hole_punch
  kind: small
  synonyms: [paper punch, hole puncher]
  size: {min: [0.08, 0.05, 0.1], typical: [0.12, 0.07, 0.13], max: [0.3, 0.1, 0.2]}
  surfaces: [desk, role:table_like]
  roles: [office_supply]
  shape: {family: desk_item, params: {form: hole_punch, color: black}}
- name: acoustic_panel
  kind: wall
  synonyms: [sound panel, soundproofing panel, acoustic foam, sound absorber, acoustic tile]
  size: {min: [0.5, 0.5, 0.03], typical: [1.2, 0.6, 0.05], max: [2.4, 1.2, 0.1]}
  roles: [decor]
  wall_height: 1.6
  shape: {family: wall_board, params: {surface: acoustic, frame: none}}
- name: panel_light
  kind: ceiling
  synonyms: [led panel, ceiling panel light, troffer, recessed panel light, office light, fluorescent light]
  size: {min: [0.3, 0.02, 0.3], typical: [0.6, 0.04, 0.6], max: [1.2, 0.1, 0.6]}
  roles: [lighting]
  front: none
  parent: ceiling_lamp
  shape: {family: ceiling_fixture, params: {form: panel}}
- name: track_light
  kind: ceiling
  synonyms: [track lighting, spotlight track, spot lights, track spots]
  size: {min: [0.6, 0.15, 0.08], typical: [1.5, 0.25, 0.15], max: [3.0, 0.4, 0.2]}
  roles: [lighting]
  parent: ceiling_lamp
  shape: {family: ceiling_fixture, params: {form: track}}
- name: security_camera
  kind: ceiling
  synonyms: [cctv camera, cctv, surveillance camera, dome camera, security cam]
  size: {min: [0.1, 0.08, 0.1], typical: [0.15, 0.12, 0.15], max: [0.25, 0.2, 0.25]}
  roles: [electronics, safety]
  front: none
  shape: {family: ceiling_fixture, params: {form: dome_camera}}
- name: sprinkler
  kind: ceiling
  synonyms: [fire sprinkler, sprinkler head]
  size: {min: [0.04, 0.04, 0.04], typical: [0.06, 0.06, 0.06], max: [0.1, 0.1, 0.1]}
  roles: [safety]
  front: none
  shape: {family: ceiling_fixture, params: {form: sprinkler}}
- name: ceiling_speaker
  kind: ceiling
  synonyms: [in-ceiling speaker, recessed speaker, pa speaker]
  size: {min: [0.15, 0.03, 0.15], typical: [0.2, 0.05, 0.2], max: [0.3, 0.1, 0.3]}
  roles: [electronics]
  front: none
  shape: {family: ceiling_fixture, params: {form: speaker}}
- name: hanging_sign
  kind: ceiling
  synonyms: [ceiling sign, suspended sign, aisle sign, department sign]
  size: {min: [0.4, 0.3, 0.02], typical: [0.9, 0.6, 0.03], max: [2.0, 1.0, 0.05]}
  roles: [signage]
  shape: {family: ceiling_fixture, params: {form: sign}}
- name: exit_sign
  kind: wall
  synonyms: [emergency exit sign, fire exit sign, exit light]
  size: {min: [0.25, 0.1, 0.02], typical: [0.35, 0.15, 0.03], max: [0.5, 0.25, 0.08]}
  roles: [safety, signage]
  wall_height: 2.2
  shape: {family: wall_board, params: {surface: exit, frame: none}}
- name: fire_alarm
  kind: wall
  synonyms: [fire alarm call point, manual call point, pull station, fire alarm button]
  size: {min: [0.08, 0.08, 0.04], typical: [0.1, 0.1, 0.05], max: [0.15, 0.15, 0.08]}
  roles: [safety]
  wall_height: 1.3
  shape: {family: wall_device, params: {form: alarm}}
- name: paper_towel_dispenser
  kind: wall
  synonyms: [towel dispenser, hand towel dispenser]
  size: {min: [0.25, 0.3, 0.1], typical: [0.3, 0.4, 0.12], max: [0.4, 0.55, 0.2]}
  roles: [plumbing, cleaning]
  wall_height: 1.3
  shape: {family: wall_device, params: {form: towel_dispenser}}
- name: sanitizer_dispenser
  kind: wall
  synonyms: [hand sanitizer dispenser, hand sanitiser dispenser, wall soap dispenser, gel dispenser, soap dispenser on the wall]
  size: {min: [0.09, 0.18, 0.08], typical: [0.12, 0.25, 0.1], max: [0.16, 0.32, 0.14]}
  roles: [plumbing, cleaning, medical]
  wall_height: 1.2
  shape: {family: wall_device, params: {form: dispenser}}
- name: hand_dryer
  kind: wall
  synonyms: [hand drier, air dryer, dyson airblade]
  size: {min: [0.2, 0.2, 0.15], typical: [0.27, 0.3, 0.2], max: [0.35, 0.7, 0.25]}
  roles: [appliance, plumbing]
  wall_height: 1.15
  shape: {family: wall_device, params: {form: hand_dryer}}
- name: sanitizer_station
  kind: floor
  synonyms: [hand sanitizer station, sanitizer stand, sanitizing station]
  size: {min: [0.3, 1.2, 0.3], typical: [0.35, 1.4, 0.35], max: [0.45, 1.6, 0.45]}
  roles: [medical, cleaning]
  front: none
  shape: {family: pole_stand, params: {base: disc, head: sanitizer}}
