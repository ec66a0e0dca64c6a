# Object types of laboratories, workshops, garages, studios and server rooms: see docs/knowledge.md.
objects:
- name: lab_bench
  kind: floor
  synonyms: [laboratory bench, lab table, laboratory table, lab counter, science bench, lab workbench, chemistry bench]
  size: {min: [1.2, 0.9, 0.6], typical: [2.4, 1.6, 0.75], max: [3.6, 1.9, 1.5]}
  has_surface: true
  roles: [table_like, laboratory, counter]
  companions:
  - {category: microscope}
  - {category: beaker}
  - {category: flask}
  - {category: test_tube_rack}
  - {category: tall_stool, motif: row}
  shape: {family: counter_unit, params: {front: cabinets, sink: true, shelf_top: true, top: stone, material: light}}
- name: fume_hood
  kind: floor
  synonyms: [fume cupboard, fume cabinet, extraction hood, chemical hood, laboratory fume hood]
  size: {min: [1.0, 2.0, 0.75], typical: [1.5, 2.3, 0.85], max: [2.4, 2.6, 1.0]}
  against_wall: true
  roles: [laboratory]
  shape: {family: counter_unit, params: {front: cabinets, glass: hood, material: light}}
- name: chemical_cabinet
  kind: floor
  synonyms: [flammables cabinet, safety cabinet, chemical storage cabinet, flammable storage cabinet, acid cabinet, hazmat cabinet]
  size: {min: [0.6, 0.9, 0.45], typical: [1.1, 1.65, 0.55], max: [1.5, 1.9, 0.65]}
  against_wall: true
  has_surface: true
  roles: [storage, laboratory, safety]
  parent: cabinet
  shape: {family: casework, params: {rows: ["door:2"], color: yellow, sign: hazard, base: none}}
- name: lab_cabinet
  kind: floor
  synonyms: [glassware cabinet, laboratory cabinet, lab storage cabinet, specimen cabinet, glass-front lab cabinet]
  size: {min: [0.8, 1.6, 0.4], typical: [1.0, 1.9, 0.45], max: [1.4, 2.2, 0.6]}
  against_wall: true
  roles: [storage, laboratory]
  parent: cabinet
  shape: {family: casework, params: {rows: ["door:2*2", "glass:2*4"], items: jars, material: light, base: plinth}}
- name: beaker
  kind: small
  synonyms: [glass beaker, lab beaker, measuring beaker, beakers]
  size: {min: [0.05, 0.07, 0.05], typical: [0.08, 0.11, 0.08], max: [0.12, 0.18, 0.12]}
  surfaces: [lab_bench, role:table_like, role:counter]
  roles: [laboratory, container]
  front: none
  shape: {family: labware, params: {form: beaker}}
- name: flask
  kind: small
  synonyms: [erlenmeyer flask, conical flask, laboratory flask, round-bottom flask, volumetric flask]
  size: {min: [0.06, 0.1, 0.06], typical: [0.1, 0.18, 0.1], max: [0.15, 0.3, 0.15]}
  surfaces: [lab_bench, role:table_like, role:counter]
  roles: [laboratory, container]
  front: none
  shape: {family: labware, params: {form: flask}}
- name: test_tube_rack
  kind: small
  synonyms: [test tube rack, test tubes, test tube holder, tube rack, test tube stand]
  size: {min: [0.12, 0.08, 0.05], typical: [0.2, 0.12, 0.07], max: [0.3, 0.18, 0.1]}
  surfaces: [lab_bench, role:table_like, role:counter]
  roles: [laboratory]
  shape: {family: labware, params: {form: tube_rack}}
- name: bunsen_burner
  kind: small
  synonyms: [lab burner, bunsen, laboratory burner]
  size: {min: [0.07, 0.12, 0.07], typical: [0.09, 0.18, 0.09], max: [0.12, 0.25, 0.12]}
  surfaces: [lab_bench, role:table_like]
  roles: [laboratory]
  front: none
  shape: {family: labware, params: {form: bunsen}}
- name: petri_dish
  kind: small
  synonyms: [petri dishes, culture dish, petri plate]
  plurals: [petri dishes]
  size: {min: [0.06, 0.01, 0.06], typical: [0.09, 0.015, 0.09], max: [0.15, 0.025, 0.15]}
  surfaces: [lab_bench, role:table_like]
  roles: [laboratory, stackable]
  front: none
  shape: {family: labware, params: {form: petri_dish}}
- name: centrifuge
  kind: small
  synonyms: [lab centrifuge, benchtop centrifuge, microcentrifuge]
  size: {min: [0.25, 0.2, 0.3], typical: [0.35, 0.28, 0.42], max: [0.6, 0.5, 0.7]}
  surfaces: [lab_bench, role:table_like, role:counter]
  roles: [laboratory, machine]
  shape: {family: labware, params: {form: centrifuge}}
- name: lab_balance
  kind: small
  synonyms: [analytical balance, precision balance, laboratory scale, lab scale, balance scale]
  size: {min: [0.18, 0.2, 0.28], typical: [0.22, 0.3, 0.35], max: [0.3, 0.4, 0.45]}
  surfaces: [lab_bench, role:table_like, role:counter]
  roles: [laboratory]
  shape: {family: labware, params: {form: balance}}
- name: printer_3d
  kind: small
  synonyms: [3d printer, 3-d printer, three-d printer, resin printer]
  size: {min: [0.3, 0.35, 0.3], typical: [0.45, 0.5, 0.45], max: [0.7, 0.8, 0.7]}
  surfaces: [workbench, role:table_like]
  roles: [machine, electronics]
  shape: {family: machine, params: {form: printer_3d}}
- name: workbench
  kind: floor
  synonyms: [work bench, carpenter's bench, woodworking bench, tool bench, workshop bench, garage workbench]
  size: {min: [1.2, 0.85, 0.6], typical: [1.8, 1.8, 0.75], max: [2.5, 2.1, 0.9]}
  against_wall: true
  has_surface: true
  roles: [table_like, tool]
  parent: table
  companions:
  - {category: toolbox}
  - {category: tall_stool, motif: in_front_of}
  shape: {family: worktable, params: {base: legs, top_t: 0.06, shelf: true, pegboard: true, vise: true}}
- name: table_saw
  kind: floor
  synonyms: [table saw, circular saw table, saw bench, cabinet saw, contractor saw]
  size: {min: [0.6, 0.85, 0.6], typical: [0.8, 1.0, 0.7], max: [1.4, 1.1, 1.0]}
  roles: [machine, tool]
  shape: {family: machine, params: {form: table_saw, color: grey}}
- name: band_saw
  kind: floor
  synonyms: [bandsaw, band saws]
  size: {min: [0.5, 1.4, 0.5], typical: [0.6, 1.8, 0.6], max: [0.9, 2.1, 0.9]}
  roles: [machine, tool]
  shape: {family: machine, params: {form: band_saw}}
- name: drill_press
  kind: floor
  synonyms: [pillar drill, drill stand, bench drill, drilling machine]
  size: {min: [0.3, 1.0, 0.45], typical: [0.4, 1.6, 0.6], max: [0.6, 1.9, 0.8]}
  roles: [machine, tool]
  shape: {family: machine, params: {form: drill_press, color: green}}
- name: lathe
  kind: floor
  synonyms: [wood lathe, metal lathe, turning lathe]
  size: {min: [0.9, 1.0, 0.4], typical: [1.5, 1.2, 0.5], max: [2.5, 1.4, 0.8]}
  against_wall: true
  roles: [machine, tool]
  shape: {family: machine, params: {form: lathe}}
- name: air_compressor
  kind: floor
  synonyms: [compressor, air pump, shop compressor]
  size: {min: [0.4, 0.4, 0.3], typical: [0.7, 0.7, 0.4], max: [1.2, 1.2, 0.6]}
  roles: [machine, tool]
  shape: {family: machine, params: {form: compressor}}
- name: shop_vac
  kind: floor
  synonyms: [shop vacuum, wet-dry vac, wet dry vacuum, workshop vacuum, dust extractor, canister vacuum]
  size: {min: [0.3, 0.45, 0.3], typical: [0.45, 0.65, 0.45], max: [0.6, 0.9, 0.6]}
  roles: [machine, cleaning]
  front: none
  shape: {family: machine, params: {form: shop_vac, color: yellow}}
- name: sawhorse
  kind: floor
  synonyms: [saw horse, sawhorses, trestle, work trestle, saw buck]
  size: {min: [0.6, 0.6, 0.4], typical: [0.9, 0.75, 0.55], max: [1.2, 0.9, 0.7]}
  roles: [tool]
  shape: {family: rail_frame, params: {form: sawhorse}}
- name: lawn_mower
  kind: floor
  synonyms: [lawnmower, mower, push mower, grass cutter]
  size: {min: [0.45, 0.9, 1.1], typical: [0.55, 1.0, 1.4], max: [0.7, 1.15, 1.7]}
  roles: [machine, tool]
  shape: {family: machine, params: {form: lawn_mower}}
- name: bicycle
  kind: floor
  synonyms: [bike, push bike, cycle, road bike, mountain bike, bicycles]
  size: {min: [0.45, 0.9, 1.5], typical: [0.6, 1.05, 1.75], max: [0.7, 1.2, 1.9]}
  roles: [mobility]
  shape: {family: mobility, params: {form: bicycle}}
