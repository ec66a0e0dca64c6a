# Object types that container phrases resolve to ("a DJ setup", "an aquarium stand"; the lexicon's contents and
# container_hosts), issue 25.
objects:
- name: dj_table
  kind: floor
  synonyms: [dj booth, dj desk, dj console table]
  size: {min: [1.0, 0.85, 0.5], typical: [1.6, 0.95, 0.7], max: [2.4, 1.1, 0.9]}
  against_wall: true
  has_surface: true
  roles: [table_like]
  parent: table
  companions:
  - {category: record_player, count: 2}
  - {category: dj_mixer}
  shape: {family: worktable, params: {base: panel}}
  description: a DJ's table that holds the decks and the mixer
- name: dj_mixer
  kind: small
  synonyms: [dj controller, dj mixer]
  size: {min: [0.25, 0.06, 0.25], typical: [0.35, 0.1, 0.4], max: [0.8, 0.15, 0.5]}
  surfaces: [dj_table, role:table_like]
  roles: [electronics]
  shape: {family: device}
  description: a DJ mixer or controller
- name: stand
  kind: floor
  synonyms: [display stand, pedestal stand]
  size: {min: [0.4, 0.5, 0.3], typical: [0.9, 0.75, 0.45], max: [1.8, 1.1, 0.7]}
  against_wall: true
  has_surface: true
  roles: [storage]
  parent: cabinet
  shape: {family: nightstand}
  description: a low cabinet stand that holds something on its top (an aquarium, a printer)
