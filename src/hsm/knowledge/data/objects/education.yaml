# Object types of schools, libraries, lecture halls, art and music rooms and kindergartens: see docs/knowledge.md.
objects:
- name: student_desk
  kind: floor
  synonyms: [school desk, pupil desk, classroom desk, student desks, pupil's desk, school table]
  size: {min: [0.55, 0.55, 0.4], typical: [0.7, 0.72, 0.5], max: [1.3, 0.78, 0.65]}
  has_surface: true
  roles: [table_like]
  parent: desk
  companions:
  - {category: school_chair, motif: in_front_of}
  - {category: notebook}
  - {category: book}
  shape: {family: worktable, params: {base: frame, top: laminate, bookbox: true}}
- name: teacher_desk
  kind: floor
  synonyms: [teacher's desk, teachers desk, teacher desk, instructor desk, instructor's desk]
  size: {min: [1.1, 0.72, 0.6], typical: [1.4, 0.76, 0.7], max: [1.8, 0.8, 0.85]}
  has_surface: true
  roles: [table_like]
  parent: desk
  companions:
  - {category: laptop}
  - {category: book}
  - {category: pen_holder}
  - {category: office_chair, motif: in_front_of}
  shape: {family: desk, params: {drawers: 3}}
- name: school_chair
  kind: floor
  synonyms: [classroom chair, pupil chair, student chair, school chairs]
  size: {min: [0.35, 0.6, 0.38], typical: [0.45, 0.8, 0.5], max: [0.5, 0.85, 0.55]}
  roles: [seat, stackable]
  parent: chair
  shape: {family: seat, params: {base: sled, back: shell, seat_h: 0.44}}
- name: lecture_chair
  kind: floor
  synonyms: [tablet arm chair, chair with tablet arm, desk chair with arm, tablet chair, writing chair]
  size: {min: [0.5, 0.75, 0.55], typical: [0.6, 0.85, 0.65], max: [0.7, 0.95, 0.75]}
  roles: [seat, table_like]
  parent: chair
  shape: {family: seat, params: {base: sled, back: shell, arms: tablet}}
- name: theater_seat
  kind: floor
  synonyms: [theatre seat, cinema seat, auditorium seat, lecture hall seat, auditorium seating, theater seating, cinema seating, theatre seats, movie theater seat]
  size: {min: [0.5, 0.9, 0.6], typical: [0.58, 1.0, 0.7], max: [0.7, 1.1, 0.9]}
  roles: [seat]
  parent: chair
  shape: {family: row_seating, params: {form: theater, seats: 1}}
- name: bleachers
  kind: floor
  synonyms: [grandstand, tiered seating, spectator seating, bleacher seating]
  plurals: [bleachers]
  size: {min: [2.0, 0.8, 1.2], typical: [3.0, 1.6, 2.4], max: [8.0, 3.0, 4.0]}
  against_wall: true
  roles: [seat]
  shape: {family: row_seating, params: {form: bleachers, tiers: 4}}
- name: chalkboard
  kind: wall
  synonyms: [blackboard, chalk board, black board, greenboard]
  size: {min: [1.2, 0.9, 0.04], typical: [2.4, 1.2, 0.06], max: [4.8, 1.5, 0.1]}
  roles: [wall_display, signage]
  shape: {family: wall_board, params: {surface: chalk}}
- name: bulletin_board
  kind: wall
  synonyms: [notice board, corkboard, cork board, pinboard, pin board, noticeboard, message board]
  size: {min: [0.6, 0.45, 0.02], typical: [1.2, 0.9, 0.03], max: [2.4, 1.2, 0.05]}
  roles: [wall_display, signage]
  shape: {family: wall_board, params: {surface: cork}}
- name: smartboard
  kind: wall
  synonyms: [smart board, interactive whiteboard, interactive display, interactive board, interactive screen, digital whiteboard]
  size: {min: [1.2, 0.8, 0.06], typical: [1.9, 1.15, 0.1], max: [2.6, 1.6, 0.15]}
  roles: [wall_display, electronics]
  shape: {family: wall_board, params: {surface: smart, frame: none}}
- name: map
  kind: wall
  synonyms: [wall map, world map, map of the world, atlas map]
  size: {min: [0.6, 0.4, 0.01], typical: [1.4, 0.9, 0.02], max: [2.4, 1.6, 0.04]}
  roles: [wall_display, decor]
  shape: {family: wall_board, params: {surface: map}}
- name: library_shelf
  kind: floor
  synonyms: [library shelving, library bookcase, book stack, library stacks, double-sided bookcase, library shelves]
  size: {min: [0.9, 1.5, 0.45], typical: [0.9, 2.0, 0.6], max: [1.2, 2.4, 0.7]}
  has_surface: true
  roles: [storage, container]
  parent: bookshelf
  shape: {family: rack, params: {frame: panel, double: true, back: panel, items: books, levels: 6, base: kick}}
- name: card_catalog
  kind: floor
  synonyms: [card catalogue, library catalog, index card cabinet]
  size: {min: [0.5, 0.8, 0.4], typical: [0.9, 1.2, 0.5], max: [1.5, 1.5, 0.6]}
  against_wall: true
  has_surface: true
  roles: [storage]
  parent: cabinet
  shape: {family: casework, params: {rows: ["drawer:4", "drawer:4", "drawer:4", "drawer:4", "drawer:4", "drawer:4"], handle: knob, base: legs}}
- name: book_cart
  kind: floor
  synonyms: [library cart, book trolley, library trolley, book truck]
  size: {min: [0.7, 0.85, 0.35], typical: [0.9, 1.0, 0.45], max: [1.2, 1.15, 0.55]}
  roles: [storage, mobility]
  shape: {family: rack, params: {frame: panel, levels: 3, items: books, base: casters, handle: true}}
- name: study_carrel
  kind: floor
  synonyms: [carrel, study booth, study pod, library carrel, study cubicle]
  size: {min: [0.8, 1.2, 0.6], typical: [1.0, 1.35, 0.7], max: [1.3, 1.6, 0.85]}
  has_surface: true
  roles: [table_like]
  parent: desk
  companions:
  - {category: chair, motif: in_front_of}
  - {category: desk_lamp}
  shape: {family: worktable, params: {base: panel, carrel: true}}
- name: reading_table
  kind: floor
  synonyms: [library table, study table]
  size: {min: [1.4, 0.72, 0.8], typical: [2.2, 0.76, 1.0], max: [3.5, 0.8, 1.3]}
  has_surface: true
  roles: [table_like]
  parent: table
  companions:
  - {category: chair, motif: rectangular_perimeter}
  - {category: desk_lamp}
  shape: {family: worktable, params: {base: trestle}}
- name: kids_table
  kind: floor
  synonyms: [children's table, activity table, child's table, kid's table, kids' table, play table, toddler table]
  size: {min: [0.6, 0.4, 0.5], typical: [1.0, 0.52, 0.6], max: [1.6, 0.6, 0.9]}
  has_surface: true
  roles: [table_like]
  parent: table
  companions:
  - {category: kids_chair, motif: surround}
  shape: {family: worktable, params: {base: legs, color: yellow}}
- name: kids_chair
  kind: floor
  synonyms: [children's chair, child chair, toddler chair, kid's chair, child's chair, kids' chair]
  size: {min: [0.28, 0.45, 0.28], typical: [0.33, 0.56, 0.34], max: [0.4, 0.65, 0.4]}
  roles: [seat, stackable]
  parent: chair
  shape: {family: seat, params: {base: legs, back: panel, seat_h: 0.3, material: plastic}}
- name: nap_mat
  kind: floor
  synonyms: [rest mat, kindergarten mat, nap mats, sleeping mat]
  size: {min: [0.5, 0.04, 1.0], typical: [0.6, 0.1, 1.2], max: [0.7, 0.15, 1.4]}
  floor_covering: true
  roles: [floor_covering, bed]
  shape: {family: soft_goods, params: {form: foam, color: blue}}
- name: sand_table
  kind: floor
  synonyms: [sand and water table, water table, sensory table]
  size: {min: [0.7, 0.5, 0.5], typical: [1.0, 0.6, 0.6], max: [1.4, 0.75, 0.8]}
  roles: [toy]
  shape: {family: container, params: {form: crate, contents: none, color: blue}}
- name: abacus
  kind: small
  synonyms: [counting frame, bead frame]
  size: {min: [0.2, 0.15, 0.04], typical: [0.3, 0.25, 0.06], max: [0.5, 0.4, 0.1]}
  surfaces: [role:table_like, role:storage]
  roles: [toy]
  shape: {family: toy, params: {form: abacus}}
- name: art_drying_rack
  kind: floor
  synonyms: [drying rack for paintings, art rack, paint drying rack, painting rack]
  size: {min: [0.4, 0.7, 0.4], typical: [0.55, 1.0, 0.5], max: [0.7, 1.4, 0.6]}
  roles: [storage]
  shape: {family: rack, params: {frame: wire, levels: 12, items: trays, base: casters}}
- name: pottery_wheel
  kind: floor
  synonyms: [potter's wheel, potters wheel, throwing wheel, ceramic wheel, pottery wheels]
  size: {min: [0.5, 0.5, 0.55], typical: [0.6, 0.6, 0.7], max: [0.75, 0.8, 0.9]}
  roles: [machine]
  shape: {family: machine, params: {form: pottery_wheel}}
- name: kiln
  kind: floor
  synonyms: [pottery kiln, ceramic kiln, electric kiln]
  size: {min: [0.5, 0.8, 0.5], typical: [0.8, 1.2, 0.8], max: [1.2, 1.8, 1.2]}
  against_wall: true
  roles: [machine, appliance]
  front: none
  shape: {family: machine, params: {form: kiln}}
- name: music_stand
  kind: floor
  synonyms: [sheet music stand, music desk, orchestra stand]
  size: {min: [0.4, 0.8, 0.35], typical: [0.5, 1.2, 0.45], max: [0.6, 1.5, 0.6]}
  roles: [instrument]
  shape: {family: pole_stand, params: {base: tripod, head: desk}}
- name: drum_kit
  kind: floor
  synonyms: [drum set, drums, drumkit, drum kit, percussion set]
  plurals: [drum kits]
  size: {min: [1.2, 1.0, 1.1], typical: [1.6, 1.3, 1.4], max: [2.2, 1.6, 1.8]}
  roles: [instrument]
  shape: {family: instrument, params: {form: drum_kit}}
- name: grand_piano
  kind: floor
  synonyms: [grand piano, baby grand, baby grand piano, concert grand, concert piano]
  size: {min: [1.4, 1.0, 1.5], typical: [1.5, 1.45, 1.9], max: [1.6, 1.6, 2.8]}
  roles: [instrument]
  parent: piano
  companions:
  - {category: piano_bench, motif: in_front_of}
  shape: {family: instrument, params: {form: grand_piano}}
- name: digital_piano
  kind: floor
  synonyms: [electric piano, electronic keyboard, stage piano, music keyboard, musical keyboard, electric keyboard, keyboard piano]
  size: {min: [1.0, 0.75, 0.3], typical: [1.35, 0.95, 0.4], max: [1.5, 1.05, 0.5]}
  against_wall: true
  roles: [instrument]
  parent: piano
  companions:
  - {category: piano_bench, motif: in_front_of}
  shape: {family: instrument, params: {form: digital_piano}}
- name: piano_bench
  kind: floor
  synonyms: [piano stool, piano seat, keyboard bench]
  size: {min: [0.45, 0.45, 0.3], typical: [0.75, 0.5, 0.35], max: [0.95, 0.55, 0.45]}
  roles: [seat]
  parent: bench
  shape: {family: bench, params: {cushion: true}}
- name: violin
  kind: small
  synonyms: [fiddle]
  size: {min: [0.18, 0.08, 0.55], typical: [0.21, 0.1, 0.6], max: [0.25, 0.13, 0.7]}
  surfaces: [role:table_like, role:storage, piano]
  roles: [instrument]
  shape: {family: instrument, params: {form: violin}}
- name: cello
  kind: floor
  synonyms: [violoncello]
  size: {min: [0.4, 1.1, 0.25], typical: [0.45, 1.25, 0.3], max: [0.7, 1.9, 0.45]}
  roles: [instrument]
  shape: {family: instrument, params: {form: cello}}
- name: harp
  kind: floor
  synonyms: [concert harp, lever harp, pedal harp]
  size: {min: [0.35, 1.0, 0.6], typical: [0.5, 1.7, 0.9], max: [0.6, 1.9, 1.1]}
  roles: [instrument]
  shape: {family: instrument, params: {form: harp}}
- name: double_bass
  kind: floor
  synonyms: [upright bass, contrabass, string bass, bass fiddle]
  size: {min: [0.55, 1.6, 0.35], typical: [0.65, 1.85, 0.4], max: [0.75, 2.0, 0.5]}
  roles: [instrument]
  shape: {family: instrument, params: {form: cello, color: brown}}
- name: microphone
  kind: small
  synonyms: [mic, desk microphone, table microphone, podcast microphone, studio microphone]
  size: {min: [0.08, 0.15, 0.08], typical: [0.12, 0.3, 0.12], max: [0.2, 0.45, 0.2]}
  surfaces: [desk, role:table_like, lectern, mixing_console]
  roles: [electronics]
  shape: {family: pole_stand, params: {base: disc, head: mic}}
- name: xylophone
  kind: floor
  synonyms: [wooden xylophone]
  size: {min: [0.6, 0.6, 0.35], typical: [1.0, 0.85, 0.45], max: [2.5, 0.95, 0.9]}
  roles: [instrument]
  shape: {family: instrument, params: {form: xylophone, colorful: true}}
- name: amplifier
  kind: floor
  synonyms: [amp, guitar amp, guitar amplifier, bass amp, combo amp]
  size: {min: [0.35, 0.3, 0.2], typical: [0.6, 0.5, 0.28], max: [0.8, 1.2, 0.4]}
  against_wall: true
  has_surface: true
  roles: [electronics, instrument]
  shape: {family: instrument, params: {form: amplifier}}
- name: microphone_stand
  kind: floor
  synonyms: [mic stand, boom stand, microphone boom, boom mic stand]
  size: {min: [0.4, 1.0, 0.4], typical: [0.6, 1.6, 0.6], max: [0.9, 2.0, 0.9]}
  roles: [electronics, instrument]
  shape: {family: pole_stand, params: {base: tripod, head: mic}}
- name: mixing_console
  kind: floor
  synonyms: [mixing desk, mixing board, sound board, soundboard, audio mixer, recording console, audio console]
  size: {min: [0.8, 0.8, 0.6], typical: [1.6, 0.95, 0.8], max: [3.0, 1.1, 1.2]}
  has_surface: true
  roles: [electronics, table_like]
  companions:
  - {category: speaker}
  - {category: office_chair, motif: in_front_of}
  shape: {family: worktable, params: {base: panel, console: true, color: black}}
- name: skeleton_model
  kind: floor
  synonyms: [anatomical skeleton, skeleton, human skeleton model, anatomy skeleton]
  size: {min: [0.4, 1.5, 0.35], typical: [0.5, 1.75, 0.4], max: [0.6, 1.9, 0.5]}
  roles: [medical, decor]
  shape: {family: figure, params: {form: skeleton}}
- name: statue
  kind: floor
  synonyms: [floor statue, marble statue, bronze statue]
  size: {min: [0.4, 1.2, 0.4], typical: [0.6, 2.0, 0.6], max: [1.2, 3.0, 1.2]}
  roles: [decor]
  shape: {family: figure, params: {form: statue}}
- name: display_pedestal
  kind: floor
  synonyms: [pedestal, plinth, display plinth, exhibition plinth, museum plinth]
  size: {min: [0.3, 0.6, 0.3], typical: [0.45, 1.0, 0.45], max: [0.8, 1.2, 0.8]}
  has_surface: true
  roles: [display_surface]
  shape: {family: casework, params: {rows: [panel], base: plinth, handle: none, material: light}}
- name: locker
  kind: floor
  synonyms: [school locker, gym locker, metal locker, storage locker, locker bank, bank of lockers, staff locker]
  size: {min: [0.3, 0.9, 0.3], typical: [0.9, 1.8, 0.45], max: [3.0, 2.0, 0.6]}
  against_wall: true
  has_surface: true
  roles: [storage]
  shape: {family: casework, params: {rows: ["vent:3"], material: metal, color: blue, handle: recess, base: none}}
