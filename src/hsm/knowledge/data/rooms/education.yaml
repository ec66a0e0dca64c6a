# Room types of the built-in knowledge base (schools): see docs/knowledge.md for the format.
rooms:
- name: classroom
  synonyms: [class room]
  domain: education
  area: {min: 30, typical: 55, max: 90}
  essential:
  - {category: desk}
  - {category: chair}
  - {category: whiteboard}
  optional: []
