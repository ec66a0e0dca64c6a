# Room types of clinics, hospitals and therapy practices (see docs/knowledge.md for the format).
rooms:
- name: exam room
  synonyms: [examination room, clinic exam room, consulting room, consultation room, doctor's office, doctors office, treatment room, clinic room, gp surgery, clinic, medical office]
  domain: health
  area: {min: 9, typical: 14, max: 25}
  height: 2.8
  people: 2
  essential:
  - {category: cabinet, count: 1, max: 2}
  - {category: exam_table, count: 1}
  - {category: desk, count: 1}
  - {category: office_chair, count: 1}
  - {category: guest_chair, count: 1, max: 2}
  - {category: medical_cart, count: 1}
  - {category: commercial_sink, count: 1}
  optional:
  - {category: rolling_stool, count: 1}
  - {category: exam_lamp, count: 1}
  - {category: physician_scale, count: 1}
  - {category: eye_chart, count: 1}
  - {category: sanitizer_dispenser, count: 1}
  - {category: monitor, count: 1}
  - {category: room_divider, count: 1}
  - {category: sharps_container, count: 1}
  - {category: wall_cabinet, count: 1}
  - {category: trash_can, count: 1}
  templates:
  - {arrangement: along_walls, objects: [exam_table, medical_cart, commercial_sink]}
  - {arrangement: corner, objects: [desk, office_chair, guest_chair]}
  zones:
  - {name: examination, location: "exam table against a wall, lamp beside it"}
  - {name: consultation, location: desk with chairs near the door}
- name: dental office
  synonyms: [dentist, dentist's, dentist's office, dentist's room, dentist's treatment room, dental treatment room, dentists office, dental clinic, dental surgery, dental practice, dentistry, dental room, orthodontist]
  domain: health
  area: {min: 10, typical: 16, max: 30}
  height: 2.8
  people: 3
  prefer: {table_lamp: surgical_light, floor_lamp: surgical_light}   # its lamp hangs over the chair
  essential:
  - {category: dentist_chair, count: 1}
  - {category: medical_cart, count: 1}
  - {category: rolling_stool, count: 2}
  - {category: counter, count: 1}
  - {category: commercial_sink, count: 1}
  optional:
  - {category: xray_viewer, count: 1}
  - {category: monitor, count: 1}
  - {category: wall_cabinet, count: 2}
  - {category: sanitizer_dispenser, count: 1}
  - {category: sharps_container, count: 1}
  - {category: desk, count: 1}
  - {category: plant, count: 1}
  templates:
  - {arrangement: center, objects: [dentist_chair, rolling_stool, medical_cart]}
  - {arrangement: along_walls, objects: [counter, commercial_sink, wall_cabinet]}
  zones:
  - {name: treatment, location: chair in the middle with the lamp over it}
  - {name: cabinets, location: counters and sink along a wall}
- name: hospital ward
  synonyms: [hospital room, ward, patient room, hospital ward room, recovery room, sick room, infirmary, hospital]
  domain: health
  area: {min: 12, typical: 30, max: 120}
  height: 2.9
  people: 4
  essential:
  - {category: hospital_bed, per_person: 1.0, min: 1, max: 12}
  - {category: bedside_locker, per_person: 1.0, min: 1, max: 12}
  - {category: iv_stand, per_person: 0.5, min: 1, max: 12}
  - {category: guest_chair, per_person: 1.0, min: 1, max: 12}
  - {category: patient_monitor, per_person: 0.5, min: 1, max: 12}
  optional:
  - {category: overbed_table, per_person: 1.0, max: 12}
  - {category: room_divider, per_person: 0.5, max: 6}
  - {category: wheelchair, count: 1}
  - {category: sanitizer_dispenser, count: 1}
  - {category: tv, count: 1}
  - {category: medical_cart, count: 1}
  - {category: sink, count: 1}
  - {category: curtain, count: 1}
  templates:
  - {arrangement: along_walls, objects: [hospital_bed, bedside_locker, iv_stand, guest_chair], params: {spacing: 1.0}}
  zones:
  - {name: beds, location: beds with their heads against the long walls}
  - {name: aisle, location: clear space down the middle}
- name: operating room
  synonyms: [operating theatre, operating theater, surgery room, surgical suite, operating suite, surgical theatre]
  domain: health
  area: {min: 25, typical: 40, max: 70}
  height: 3.2
  people: 5
  essential:
  - {category: operating_table, count: 1}
  - {category: surgical_light, count: 1}
  - {category: patient_monitor, count: 1, max: 2}
  - {category: medical_cart, count: 2, max: 4}
  - {category: iv_stand, count: 1, max: 2}
  optional:
  - {category: rolling_stool, count: 2}
  - {category: oxygen_tank, count: 1, max: 2}
  - {category: prep_table, count: 1, max: 2}
  - {category: trash_can, count: 1}
  - {category: xray_viewer, count: 1}
  templates:
  - {arrangement: center, objects: [operating_table, surgical_light, patient_monitor, iv_stand]}
  - {arrangement: along_walls, objects: [medical_cart, prep_table]}
  zones:
  - {name: sterile field, location: table in the middle under the light}
- name: physiotherapy room
  synonyms: [physio room, physical therapy room, physiotherapy clinic, physio clinic, rehab room, rehabilitation room, physiotherapy, physical therapy clinic, sports therapy room]
  domain: health
  area: {min: 15, typical: 35, max: 120}
  height: 2.9
  people: 4
  essential:
  - {category: massage_table, count: 2, max: 6}
  - {category: parallel_bars, count: 1}
  - {category: exercise_ball, count: 1, max: 4}
  - {category: exercise_bike, count: 1, max: 3}
  - {category: yoga_mat, count: 2, max: 8}
  optional:
  - {category: treadmill, count: 1}
  - {category: dumbbell_rack, count: 1}
  - {category: mirror, count: 1, max: 3}
  - {category: wall_shelving, count: 1}
  - {category: desk, count: 1}
  - {category: office_chair, count: 1}
  - {category: room_divider, count: 1, max: 3}
  - {category: aerobic_step, count: 1, max: 4}
  templates:
  - {arrangement: along_walls, objects: [massage_table, room_divider]}
  - {arrangement: center, objects: [parallel_bars]}
  zones:
  - {name: treatment, location: "plinths along a wall, screened"}
  - {name: exercise, location: bars and equipment in the open floor}
- name: vet clinic
  synonyms: [veterinary clinic, vet, vet's, vets, vet's office, veterinary surgery, animal hospital, veterinary practice, animal clinic, vet practice]
  domain: health
  area: {min: 12, typical: 25, max: 80}
  height: 2.8
  people: 3
  essential:
  - {category: vet_table, count: 1, max: 3}
  - {category: counter, count: 1}
  - {category: commercial_sink, count: 1}
  - {category: dog_crate, count: 2, max: 8}
  - {category: medical_cart, count: 1}
  optional:
  - {category: wall_cabinet, count: 1, max: 3}
  - {category: rolling_stool, count: 1}
  - {category: physician_scale, count: 1}
  - {category: desk, count: 1}
  - {category: office_chair, count: 1}
  - {category: exam_lamp, count: 1}
  - {category: pet_bowl, count: 2}
  templates:
  - {arrangement: center, objects: [vet_table, exam_lamp]}
  - {arrangement: along_walls, objects: [counter, commercial_sink, dog_crate, wall_cabinet]}
  zones:
  - {name: exam, location: steel table in the middle}
  - {name: kennels, location: crates stacked along a wall}
