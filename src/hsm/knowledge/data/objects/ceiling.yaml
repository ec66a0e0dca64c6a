# Object types of the built-in knowledge base (ceiling): see docs/knowledge.md for the format.
objects:
- name: pendant_light
  kind: ceiling
  synonyms: [pendant, pendant lamp, hanging lamp, hanging light]
  size:
    min: [0.28, 0.35, 0.28]
    typical: [0.4, 0.5, 0.4]
    max: [0.56, 0.7, 0.56]
  roles: [lighting]
  parent: ceiling_lamp
  shape: {family: pendant_light}
- name: chandelier
  kind: ceiling
  size:
    min: [0.49, 0.42, 0.49]
    typical: [0.7, 0.6, 0.7]
    max: [0.98, 0.84, 0.98]
  roles: [lighting]
  parent: ceiling_lamp
  shape: {family: chandelier}
- name: ceiling_fan
  kind: ceiling
  synonyms: [ceiling fan, fan]
  size:
    min: [0.84, 0.28, 0.84]
    typical: [1.2, 0.4, 1.2]
    max: [1.68, 0.56, 1.68]
  shape: {family: ceiling_fan}
- name: ceiling_lamp
  kind: ceiling
  synonyms: [ceiling lamp, ceiling light, light fixture, overhead light, overhead lamp, flush mount light]
  size:
    min: [0.315, 0.105, 0.315]
    typical: [0.45, 0.15, 0.45]
    max: [0.63, 0.21, 0.63]
  roles: [lighting]
  shape: {family: ceiling_lamp}
- name: punching_bag
  kind: ceiling
  synonyms: [boxing bag, heavy bag]
  size:
    min: [0.245, 0.84, 0.245]
    typical: [0.35, 1.2, 0.35]
    max: [0.49, 1.68, 0.49]
  roles: [exercise]
  shape: {family: ceiling_fixture, params: {form: bag}}
- name: projector
  kind: ceiling
  size: {min: [0.25, 0.25, 0.22], typical: [0.35, 0.4, 0.3], max: [0.5, 0.8, 0.45]}
  shape: {family: ceiling_fixture, params: {form: projector}}
  synonyms: [ceiling projector, video projector, beamer]
  roles: [electronics]
