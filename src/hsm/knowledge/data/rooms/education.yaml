# Room types of schools and libraries (see docs/knowledge.md for the format).
rooms:
- name: classroom
  synonyms: [class room, schoolroom, school classroom, primary classroom, teaching room, seminar room]
  domain: education
  prefer: {monitor: projector_screen}
  area: {min: 30, typical: 55, max: 90}
  height: 3.0
  people: 24
  essential:
  - {category: student_desk, per_person: 1.0, min: 6, max: 36}
  - {category: school_chair, per_person: 1.0, min: 6, max: 36}
  - {category: teacher_desk, count: 1}
  - {category: office_chair, count: 1}
  - {category: whiteboard, count: 1}
  optional:
  - {category: bookshelf, per_area: 0.02, min: 1, max: 3}
  - {category: bulletin_board, count: 1}
  - {category: clock, count: 1}
  - {category: projector, count: 1}
  - {category: map, count: 1}
  - {category: trash_can, count: 1}
  - {category: globe, count: 1}
  - {category: filing_cabinet, count: 1}
  - {category: locker, count: 1, max: 4}
  templates:
  - {arrangement: rows_facing_front, objects: [teacher_desk, student_desk, school_chair], params: {aisle: 0.6}}
  - {arrangement: front_wall, objects: [whiteboard]}
  - {arrangement: along_walls, objects: [bookshelf, filing_cabinet]}
  zones:
  - {name: teaching, location: front wall with the board and the teacher's desk}
  - {name: pupils, location: rows of desks facing the board}
- name: kindergarten
  synonyms: [kindergarten classroom, preschool, preschool classroom, nursery school, daycare, day care, playgroup room, reception class, early years classroom]
  domain: education
  area: {min: 25, typical: 45, max: 90}
  height: 2.8
  people: 16
  essential:
  - {category: toy, count: 6, max: 30}
  - {category: kids_table, per_person: 0.25, min: 2, max: 8}
  - {category: kids_chair, per_person: 1.0, min: 4, max: 32}
  - {category: play_mat, count: 1, max: 2}
  - {category: shelving_unit, count: 2, max: 4}
  - {category: toy_chest, count: 1, max: 2}
  optional:
  - {category: nap_mat, per_person: 0.5, max: 12}
  - {category: bean_bag, count: 2, max: 4}
  - {category: easel, count: 1}
  - {category: bookshelf, count: 1}
  - {category: teacher_desk, count: 1}
  - {category: bulletin_board, count: 1}
  - {category: play_kitchen, count: 1}
  - {category: building_blocks, count: 2}
  - {category: sand_table, count: 1}
  templates:
  - {arrangement: tables_with_chairs, objects: [kids_table, kids_chair], params: {per_table: 4}}
  - {arrangement: along_walls, objects: [shelving_unit, toy_chest, bookshelf]}
  - {arrangement: corner, objects: [play_mat, bean_bag]}
  zones:
  - {name: activity, location: small tables in the middle}
  - {name: story corner, location: a mat with cushions in a corner}
  - {name: play, location: toys and shelves along the walls}
- name: lecture hall
  synonyms: [lecture theatre, lecture theater, auditorium, lecture room, lecture hall, aula, conference hall, assembly hall]
  domain: education
  prefer: {monitor: projector_screen}   # "a screen" at the front is a projection screen
  area: {min: 60, typical: 150, max: 600}
  height: 4.0
  people: 80
  essential:
  - {category: theater_seat, per_person: 1.0, min: 20, max: 300}
  - {category: lectern, count: 1}
  - {category: projector_screen, count: 1}
  - {category: projector, count: 1}
  optional:
  - {category: whiteboard, count: 1, max: 2}
  - {category: desk, count: 1}
  - {category: ceiling_speaker, count: 2, max: 6}
  - {category: exit_sign, count: 1, max: 2}
  - {category: panel_light, per_area: 0.05, min: 2, max: 20}
  templates:
  - {arrangement: rows_facing_front, objects: [lectern, theater_seat], params: {aisle: 1.0}}
  - {arrangement: front_wall, objects: [projector_screen, whiteboard]}
  zones:
  - {name: stage, location: lectern and screen at the front}
  - {name: audience, location: rows of seats facing the front}
- name: library
  synonyms: [school library, public library, reading room, library room, study hall, media center, learning center]
  domain: education
  area: {min: 30, typical: 80, max: 400}
  height: 3.2
  people: 16
  essential:
  - {category: library_shelf, per_area: 0.06, min: 3, max: 30}
  - {category: reading_table, per_person: 0.2, min: 1, max: 10}
  - {category: chair, per_person: 1.0, min: 4, max: 60}
  - {category: service_counter, count: 1}
  optional:
  - {category: armchair, count: 2, max: 6}
  - {category: study_carrel, per_area: 0.03, max: 10}
  - {category: book_cart, count: 1, max: 2}
  - {category: card_catalog, count: 1}
  - {category: globe, count: 1}
  - {category: desk_lamp, count: 2, max: 10}
  - {category: magazine_rack, count: 1}
  - {category: monitor, count: 2, max: 6}
  templates:
  - {arrangement: rows_facing_front, objects: [library_shelf], params: {aisle: 1.2}}
  - {arrangement: tables_with_chairs, objects: [reading_table, chair], params: {per_table: 6}}
  - {arrangement: reception_by_door, objects: [service_counter]}
  zones:
  - {name: stacks, location: rows of shelves}
  - {name: reading, location: tables near the windows}
  - {name: issue desk, location: counter by the entrance}
- name: computer lab
  synonyms: [computer room, computer classroom, it lab, it suite, computer lab, ict room, computing lab, media lab]
  domain: education
  area: {min: 30, typical: 60, max: 120}
  height: 3.0
  people: 20
  essential:
  - {category: projector_screen, count: 1}
  - {category: desk, per_person: 1.0, min: 6, max: 40}
  - {category: monitor, per_person: 1.0, min: 6, max: 40}
  - {category: keyboard, per_person: 1.0, min: 6, max: 40}
  - {category: office_chair, per_person: 1.0, min: 6, max: 40}
  - {category: teacher_desk, count: 1}
  - {category: whiteboard, count: 1}
  optional:
  - {category: printer, count: 1}
  - {category: pc_tower, per_person: 1.0, max: 40}
  - {category: projector, count: 1}
  - {category: air_conditioner, count: 1}
  - {category: headphones, per_person: 1.0, max: 40}
  templates:
  - {arrangement: rows_facing_front, objects: [teacher_desk, desk, office_chair], params: {aisle: 0.8}}
  - {arrangement: u_shape, objects: [desk, office_chair]}
  zones:
  - {name: workstations, location: rows of desks facing the board}
- name: art room
  synonyms: [art studio, art classroom, art class, painting studio, studio for painting, craft room]
  domain: education
  area: {min: 25, typical: 50, max: 100}
  height: 3.2
  people: 16
  essential:
  - {category: drying_rack, count: 1}
  - {category: easel, per_person: 0.5, min: 2, max: 16}
  - {category: reading_table, per_person: 0.2, min: 1, max: 6}
  - {category: tall_stool, per_person: 1.0, min: 4, max: 30}
  - {category: commercial_sink, count: 1}
  - {category: shelving_unit, count: 2, max: 4}
  optional:
  - {category: art_drying_rack, count: 1}
  - {category: storage_bin, count: 2, max: 6}
  - {category: painting, count: 2, max: 6}
  - {category: bulletin_board, count: 1}
  - {category: kiln, count: 1}
  - {category: pottery_wheel, count: 1, max: 4}
  templates:
  - {arrangement: tables_with_chairs, objects: [reading_table, tall_stool], params: {per_table: 6}}
  - {arrangement: circle, objects: [easel]}
  - {arrangement: along_walls, objects: [shelving_unit, commercial_sink, art_drying_rack]}
  zones:
  - {name: painting, location: easels by the windows}
  - {name: work tables, location: big tables in the middle}
- name: music room
  synonyms: [music classroom, band room, rehearsal room, practice room, music studio room, orchestra room]
  domain: education
  area: {min: 20, typical: 45, max: 120}
  height: 3.2
  people: 16
  essential:
  - {category: piano, count: 1}
  - {category: school_chair, per_person: 1.0, min: 4, max: 40}
  - {category: music_stand, per_person: 0.7, min: 2, max: 30}
  - {category: drum_kit, count: 1}
  optional:
  - {category: digital_piano, count: 1, max: 4}
  - {category: guitar, count: 2, max: 8}
  - {category: amplifier, count: 1, max: 3}
  - {category: xylophone, count: 1}
  - {category: cello, count: 1, max: 4}
  - {category: acoustic_panel, count: 2, max: 8}
  - {category: whiteboard, count: 1}
  - {category: shelving_unit, count: 1}
  templates:
  - {arrangement: circle, objects: [piano, school_chair, music_stand]}
  - {arrangement: along_walls, objects: [digital_piano, shelving_unit, amplifier]}
  zones:
  - {name: ensemble, location: chairs with stands in a semicircle}
  - {name: instruments, location: piano and drums along the walls}
- name: science lab
  synonyms: [science laboratory, chemistry lab, chemistry laboratory, biology lab, physics lab, laboratory, lab, school lab, research lab, wet lab]
  domain: lab
  area: {min: 30, typical: 60, max: 150}
  height: 3.0
  people: 16
  essential:
  - {category: sink, count: 1, max: 4}
  - {category: lab_bench, per_person: 0.2, min: 2, max: 10}
  - {category: tall_stool, per_person: 1.0, min: 4, max: 36}
  - {category: fume_hood, count: 1, max: 3}
  - {category: chemical_cabinet, count: 1}
  - {category: whiteboard, count: 1}
  optional:
  - {category: lab_cabinet, count: 2, max: 4}
  - {category: microscope, count: 2, max: 12}
  - {category: skeleton_model, count: 1}
  - {category: fire_extinguisher, count: 1}
  - {category: first_aid_kit, count: 1}
  - {category: teacher_desk, count: 1}
  - {category: refrigerator, count: 1}
  - {category: centrifuge, count: 1}
  templates:
  - {arrangement: islands, objects: [lab_bench, tall_stool], params: {per_island: 4}}
  - {arrangement: along_walls, objects: [fume_hood, chemical_cabinet, lab_cabinet]}
  zones:
  - {name: benches, location: islands of benches in the middle}
  - {name: hoods, location: fume hoods and storage along a wall}
