# Object types of clinics, hospital wards, dentists, physiotherapy, veterinary practices and spas.
# See docs/knowledge.md.
objects:
- name: hospital_bed
  kind: floor
  synonyms: [medical bed, patient bed, hospital beds, adjustable bed, ward bed, icu bed]
  size: {min: [0.9, 1.0, 2.0], typical: [1.0, 1.2, 2.2], max: [1.1, 1.4, 2.4]}
  against_wall: true
  has_surface: true
  roles: [bed, medical]
  parent: bed
  companions:
  - {category: iv_stand, motif: next_to}
  - {category: bedside_locker, motif: next_to}
  shape: {family: bed_frame, params: {form: hospital}}
- name: exam_table
  kind: floor
  synonyms: [examination table, examination couch, exam couch, treatment table, treatment couch, medical examination table, doctor's table, exam bed]
  size: {min: [0.6, 0.75, 1.7], typical: [0.7, 1.0, 1.9], max: [0.8, 1.2, 2.1]}
  against_wall: true
  has_surface: true
  roles: [medical, bed]
  shape: {family: padded_table, params: {base: cabinet, backrest: 30, paper: true, material: light}}
- name: massage_table
  kind: floor
  synonyms: [massage bed, massage couch, spa table, treatment bed, physio table, physiotherapy table, therapy table]
  size: {min: [0.6, 0.6, 1.8], typical: [0.75, 0.8, 2.1], max: [0.85, 0.95, 2.3]}
  has_surface: true
  roles: [medical, bed]
  shape: {family: padded_table, params: {base: legs, face_hole: true}}
- name: stretcher
  kind: floor
  synonyms: [gurney, trolley bed, patient trolley, hospital stretcher, ambulance stretcher]
  size: {min: [0.55, 0.8, 1.8], typical: [0.65, 1.0, 2.0], max: [0.75, 1.2, 2.2]}
  roles: [medical, mobility]
  shape: {family: padded_table, params: {base: wheels, backrest: 20, rails: true, color: navy}}
- name: operating_table
  kind: floor
  synonyms: [surgical table, operating room table, surgery table, or table]
  size: {min: [0.5, 0.7, 1.8], typical: [0.55, 0.95, 2.0], max: [0.65, 1.1, 2.2]}
  roles: [medical]
  shape: {family: padded_table, params: {base: pedestal, color: teal}}
- name: vet_table
  kind: floor
  synonyms: [veterinary table, vet exam table, veterinary examination table, animal examination table, grooming table]
  size: {min: [0.5, 0.75, 0.9], typical: [0.65, 0.9, 1.2], max: [0.8, 1.0, 1.5]}
  has_surface: true
  roles: [medical, pet]
  shape: {family: padded_table, params: {base: pedestal, steel: true}}
- name: dentist_chair
  kind: floor
  synonyms: [dental chair, dentist's chair, dental unit, dentistry chair]
  size: {min: [0.9, 1.6, 1.5], typical: [1.1, 1.9, 1.8], max: [1.4, 2.2, 2.1]}
  roles: [medical, seat]
  shape: {family: treatment_chair, params: {form: dentist}}
- name: massage_chair
  kind: floor
  synonyms: [shiatsu chair, massage recliner, robotic massage chair]
  size: {min: [0.75, 1.05, 1.2], typical: [0.85, 1.15, 1.4], max: [0.95, 1.25, 1.9]}
  roles: [seat]
  parent: recliner
  shape: {family: treatment_chair, params: {form: massage, color: black}}
- name: iv_stand
  kind: floor
  synonyms: [iv pole, drip stand, iv drip stand, infusion stand, drip pole]
  size: {min: [0.5, 1.6, 0.5], typical: [0.6, 2.0, 0.6], max: [0.7, 2.3, 0.7]}
  roles: [medical]
  front: none
  shape: {family: pole_stand, params: {base: star, head: iv}}
- name: wheelchair
  kind: floor
  synonyms: [wheel chair, wheelchairs, manual wheelchair]
  size: {min: [0.55, 0.85, 0.9], typical: [0.65, 0.95, 1.05], max: [0.75, 1.05, 1.2]}
  roles: [seat, mobility, medical]
  shape: {family: mobility, params: {form: wheelchair}}
- name: walker
  kind: floor
  synonyms: [walking frame, zimmer frame, rollator, walking aid, mobility walker]
  size: {min: [0.5, 0.8, 0.5], typical: [0.6, 0.9, 0.65], max: [0.7, 1.0, 0.75]}
  roles: [mobility, medical]
  shape: {family: mobility, params: {form: walker}}
- name: medical_cart
  kind: floor
  synonyms: [crash cart, procedure cart, medicine cart, emergency cart, medication cart, anesthesia cart, treatment trolley]
  size: {min: [0.55, 0.9, 0.45], typical: [0.75, 1.05, 0.55], max: [1.0, 1.2, 0.65]}
  has_surface: true
  roles: [medical, storage, mobility]
  shape: {family: casework, params: {rows: ["drawer*1.5", drawer, drawer, drawer, drawer], base: casters, color: blue, top: gallery, sign: cross}}
- name: patient_monitor
  kind: floor
  synonyms: [vital signs monitor, heart monitor, cardiac monitor, ecg monitor, medical monitor]
  size: {min: [0.45, 1.2, 0.45], typical: [0.55, 1.5, 0.55], max: [0.65, 1.8, 0.65]}
  roles: [medical, electronics]
  shape: {family: pole_stand, params: {base: star, head: monitor}}
- name: exam_lamp
  kind: floor
  synonyms: [examination lamp, examination light, exam light, procedure lamp, gooseneck exam lamp]
  size: {min: [0.4, 1.2, 0.4], typical: [0.5, 1.5, 0.5], max: [0.6, 1.9, 0.7]}
  roles: [medical, lighting]
  shape: {family: pole_stand, params: {base: star, head: lamp}}
- name: surgical_light
  kind: ceiling
  synonyms: [operating light, surgical lamp, operating lamp, or light, theatre light, dental light, dental lamp,
    dentist's lamp, dentist lamp, operatory light]
  size: {min: [0.8, 0.6, 0.5], typical: [1.6, 1.0, 0.7], max: [2.2, 1.4, 0.9]}
  roles: [medical, lighting]
  shape: {family: ceiling_fixture, params: {form: surgical}}
- name: physician_scale
  kind: floor
  synonyms: [doctor's scale, balance beam scale, medical scale, height and weight scale, weighing machine, beam scale]
  size: {min: [0.3, 1.3, 0.4], typical: [0.4, 1.5, 0.5], max: [0.5, 2.1, 0.6]}
  against_wall: true
  roles: [medical]
  shape: {family: pole_stand, params: {head: scale}}
- name: bathroom_scale
  kind: floor
  synonyms: [bathroom scales, body scale, personal scale, floor scale]
  size: {min: [0.26, 0.02, 0.26], typical: [0.3, 0.03, 0.3], max: [0.35, 0.05, 0.35]}
  floor_covering: true
  roles: [medical]
  shape: {family: countertop_appliance, params: {form: scale}}
- name: bedside_locker
  kind: floor
  synonyms: [hospital bedside cabinet, patient locker, medical bedside table, hospital nightstand, hospital locker]
  size: {min: [0.4, 0.75, 0.4], typical: [0.5, 0.85, 0.45], max: [0.6, 1.0, 0.55]}
  has_surface: true
  roles: [storage, medical]
  parent: nightstand
  shape: {family: casework, params: {rows: ["door*2", "open", drawer], base: casters, material: light}}
- name: overbed_table
  kind: floor
  synonyms: [over-bed table, over bed table, hospital table, bed table, tray table]
  size: {min: [0.7, 0.7, 0.35], typical: [0.85, 0.9, 0.4], max: [1.0, 1.15, 0.5]}
  has_surface: true
  roles: [table_like, medical]
  parent: table
  shape: {family: worktable, params: {base: cframe, top: laminate}}
- name: oxygen_tank
  kind: floor
  synonyms: [oxygen cylinder, gas cylinder, oxygen bottle, o2 tank]
  size: {min: [0.12, 0.5, 0.12], typical: [0.2, 1.0, 0.2], max: [0.3, 1.6, 0.3]}
  roles: [medical]
  front: none
  shape: {family: wall_device, params: {form: extinguisher, color: green}}
- name: sharps_container
  kind: small
  synonyms: [sharps bin, needle disposal box, sharps box, needle bin]
  size: {min: [0.12, 0.12, 0.12], typical: [0.2, 0.25, 0.15], max: [0.3, 0.45, 0.25]}
  surfaces: [role:counter, counter, medical_cart, role:table_like]
  roles: [medical, container]
  shape: {family: container, params: {form: sharps, color: red}}
- name: eye_chart
  kind: wall
  synonyms: [snellen chart, vision chart, eye test chart, sight chart]
  size: {min: [0.25, 0.4, 0.005], typical: [0.35, 0.6, 0.01], max: [0.6, 1.0, 0.03]}
  roles: [medical, wall_display]
  wall_height: 1.5
  shape: {family: wall_board, params: {surface: eye_chart, frame: none}}
- name: xray_viewer
  kind: wall
  synonyms: [x-ray viewer, x-ray light box, light box, negatoscope, film viewer, x ray viewer]
  size: {min: [0.4, 0.4, 0.06], typical: [0.8, 0.5, 0.1], max: [1.6, 0.6, 0.15]}
  roles: [medical, wall_display]
  wall_height: 1.5
  shape: {family: wall_board, params: {surface: lightbox, frame: metal}}
- name: parallel_bars
  kind: floor
  synonyms: [physiotherapy parallel bars, walking bars, rehab bars, gait bars]
  size: {min: [2.0, 0.7, 0.6], typical: [3.0, 0.95, 0.8], max: [4.0, 1.1, 1.0]}
  roles: [medical, exercise]
  shape: {family: rail_frame, params: {form: parallel_bars}}
- name: microscope
  kind: small
  synonyms: [light microscope, compound microscope, laboratory microscope, microscopes]
  size: {min: [0.15, 0.28, 0.2], typical: [0.2, 0.38, 0.28], max: [0.35, 0.6, 0.45]}
  surfaces: [lab_bench, role:table_like, role:counter]
  roles: [laboratory, medical]
  shape: {family: labware, params: {form: microscope}}
- name: rolling_stool
  kind: floor
  synonyms: [doctor's stool, technician stool, pedicure stool, nail technician stool, rolling stool, exam stool]
  size: {min: [0.35, 0.4, 0.35], typical: [0.45, 0.55, 0.45], max: [0.55, 0.7, 0.55]}
  roles: [seat]
  parent: stool
  front: none
  shape: {family: seat, params: {base: swivel, back: none, upholstered: true, seat_h: 0.5, color: black}}
