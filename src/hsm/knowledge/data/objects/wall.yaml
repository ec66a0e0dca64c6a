# Object types of the built-in knowledge base (wall): see docs/knowledge.md for the format.
objects:
- name: painting
  kind: wall
  synonyms: [picture, artwork, art, canvas, wall art, print, framed art]
  size:
    min: [0.63, 0.42, 0.028]
    typical: [0.9, 0.6, 0.04]
    max: [1.26, 0.84, 0.056]
  roles: [decor, wall_display]
  shape: {family: painting}
- name: poster
  kind: wall
  size:
    min: [0.42, 0.63, 0.007]
    typical: [0.6, 0.9, 0.01]
    max: [0.84, 1.26, 0.014]
  roles: [wall_display]
  parent: painting
  shape: {family: poster}
- name: mirror
  kind: wall
  synonyms: [wall mirror, vanity mirror]
  size:
    min: [0.42, 0.63, 0.021]
    typical: [0.6, 0.9, 0.03]
    max: [0.84, 1.26, 0.042]
  roles: [wall_display]
  shape: {family: mirror}
- name: tv
  kind: wall
  synonyms: [television, flat screen, flat-screen tv, smart tv, tv screen, wall-mounted tv, telly]
  size:
    min: [0.875, 0.504, 0.042]
    typical: [1.25, 0.72, 0.06]
    max: [1.75, 1.008, 0.084]
  roles: [wall_display]
  shape: {family: tv}
- name: clock
  kind: wall
  synonyms: [wall clock]
  size:
    min: [0.245, 0.245, 0.035]
    typical: [0.35, 0.35, 0.05]
    max: [0.49, 0.49, 0.07]
  roles: [wall_display]
  shape: {family: clock}
- name: whiteboard
  kind: wall
  synonyms: [white board, dry erase board, dry-erase board, marker board]
  size:
    min: [0.84, 0.63, 0.021]
    typical: [1.2, 0.9, 0.03]
    max: [1.68, 1.26, 0.042]
  roles: [wall_display]
  shape: {family: whiteboard}
- name: sconce
  kind: wall
  synonyms: [wall sconce, wall lamp, wall light]
  size:
    min: [0.105, 0.21, 0.105]
    typical: [0.15, 0.3, 0.15]
    max: [0.21, 0.42, 0.21]
  roles: [lighting]
  shape: {family: sconce}
- name: wall_shelf
  kind: wall
  synonyms: [wall shelf, floating shelf, wall-mounted shelf]
  size:
    min: [0.56, 0.14, 0.154]
    typical: [0.8, 0.2, 0.22]
    max: [1.12, 0.28, 0.308]
  has_surface: true
  roles: [container, storage]
  companions:
  - {category: book}
  - {category: potted_plant}
  shape: {family: wall_shelf}
- name: wall_cabinet
  kind: wall
  synonyms: [wall cabinet, upper cabinet, kitchen wall cabinet]
  size:
    min: [0.56, 0.49, 0.245]
    typical: [0.8, 0.7, 0.35]
    max: [1.12, 0.98, 0.49]
  has_surface: true
  roles: [storage]
  companions:
  - {category: jar}
  shape: {family: wall_cabinet}
- name: curtain
  kind: wall
  synonyms: [curtains, drapes, draperies]
  size:
    min: [0.98, 1.54, 0.056]
    typical: [1.4, 2.2, 0.08]
    max: [1.96, 3.08, 0.112]
  roles: [textile]
  shape: {family: curtain}
- name: coat_hook
  kind: wall
  synonyms: [coat hook, wall hook, hooks]
  size:
    min: [0.35, 0.105, 0.056]
    typical: [0.5, 0.15, 0.08]
    max: [0.7, 0.21, 0.112]
  shape: {family: coat_hook}
- name: air_conditioner
  kind: wall
  synonyms: [ac unit, air conditioning unit, split air conditioner, aircon]
  size:
    min: [0.63, 0.21, 0.175]
    typical: [0.9, 0.3, 0.25]
    max: [1.26, 0.42, 0.35]
  roles: [appliance]
  shape: {family: wall_device, params: {form: split_ac}}
- name: projector_screen
  kind: wall
  synonyms: [projection screen, pull-down screen]
  size:
    min: [1.4, 0.84, 0.035]
    typical: [2.0, 1.2, 0.05]
    max: [2.8, 1.68, 0.07]
  roles: [wall_display]
  shape: {family: wall_board, params: {surface: roller, frame: none}}
