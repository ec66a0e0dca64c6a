# Room types that exist only as parts of a building (hsm.building): see docs/buildings.md.
rooms:
- name: walk-in closet
  synonyms: [walk-in wardrobe, dressing room]
  domain: home
  area: {min: 2, typical: 4, max: 10}
  essential:
  - {category: wardrobe, count: 2}
  optional:
  - {category: mirror}
  - {category: bench}
  templates:
  - {arrangement: along_walls, objects: [wardrobe]}
