# Room types of offices (see docs/knowledge.md for the format).
rooms:
- name: conference room
  synonyms: [meeting room, boardroom, board room, meeting space, huddle room]
  domain: office
  prefer: {table: conference_table, monitor: tv}   # "a long table", "a screen"
  area: {min: 12, typical: 30, max: 80}
  height: 2.8
  people: 10
  essential:
  - {category: conference_table, count: 1}
  - {category: office_chair, per_person: 1.0, min: 4, max: 24}
  - {category: tv, count: 1}
  - {category: whiteboard, count: 1}
  optional:
  - {category: conference_phone, count: 1}
  - {category: projector, count: 1}
  - {category: projector_screen, count: 1}
  - {category: sideboard, count: 1, max: 1}
  - {category: plant, count: 1, max: 2}
  - {category: water_cooler, count: 1, max: 1}
  - {category: clock, count: 1}
  templates:
  - {arrangement: tables_with_chairs, objects: [conference_table, office_chair], params: {per_table: 10}}
  - {arrangement: front_wall, objects: [tv, whiteboard, projector_screen]}
  zones:
  - {name: meeting, location: table in the middle of the room}
  - {name: presentation, location: screen on the short wall facing the table}
- name: open plan office
  synonyms: [open-plan office, office floor, office space, coworking space, co-working space, shared office, cubicle farm, open office, corporate office]
  domain: office
  area: {min: 30, typical: 80, max: 400}
  height: 2.8
  people: 12
  essential:
  - {category: desk, per_person: 1.0, min: 4, max: 60}
  - {category: office_chair, per_person: 1.0, min: 4, max: 60}
  - {category: monitor, per_person: 1.0, min: 4, max: 60}
  - {category: filing_cabinet, per_area: 0.03, min: 1, max: 8}
  - {category: panel_light, per_area: 0.08, min: 2, max: 30}
  optional:
  - {category: photocopier, count: 1}
  - {category: water_cooler, count: 1}
  - {category: plant, per_area: 0.03, min: 1, max: 8}
  - {category: whiteboard, count: 1}
  - {category: trash_can, per_area: 0.03, min: 1, max: 8}
  - {category: bookshelf, per_area: 0.02, max: 4}
  - {category: printer, count: 1}
  templates:
  - {arrangement: grid, objects: [desk, office_chair], params: {per_island: 4}}
  - {arrangement: along_walls, objects: [filing_cabinet, bookshelf, photocopier]}
  zones:
  - {name: workstations, location: desks in islands in the open middle}
  - {name: services, location: "copier, water and storage along a wall"}
- name: office lobby
  synonyms: [reception area, lobby, reception, front office, entrance lobby, building lobby, corporate lobby]
  domain: office
  area: {min: 15, typical: 40, max: 150}
  height: 3.0
  people: 6
  essential:
  - {category: reception_desk, count: 1}
  - {category: office_chair, count: 1}
  - {category: sofa, count: 1, max: 3}
  - {category: guest_chair, count: 2, max: 6}
  - {category: coffee_table, count: 1}
  - {category: plant, count: 2, max: 6}
  optional:
  - {category: magazine_rack, count: 1}
  - {category: water_cooler, count: 1}
  - {category: directory_board, count: 1}
  - {category: painting, count: 1, max: 3}
  - {category: rug, count: 1}
  - {category: turnstile, count: 2, max: 4}
  templates:
  - {arrangement: reception_by_door, objects: [reception_desk, office_chair]}
  - {arrangement: center, objects: [coffee_table, sofa, guest_chair]}
  zones:
  - {name: reception, location: desk facing the entrance}
  - {name: waiting, location: seating group away from the door}
- name: server room
  synonyms: [data center, data centre, data room, it room, network room, server closet, comms room, server hall]
  domain: office
  area: {min: 6, typical: 20, max: 200}
  height: 3.0
  essential:
  - {category: desk, count: 1}
  - {category: office_chair, count: 1}
  - {category: server_rack, per_area: 0.12, min: 2, max: 40}
  - {category: air_conditioner, count: 1, max: 4}
  - {category: fire_extinguisher, count: 1}
  optional:
  - {category: desk, count: 1}
  - {category: office_chair, count: 1}
  - {category: monitor, count: 1}
  - {category: storage_bin, count: 2, max: 4}
  - {category: wire_shelving, count: 1, max: 2}
  - {category: panel_light, per_area: 0.05, min: 1, max: 10}
  templates:
  - {arrangement: rows_facing_front, objects: [server_rack], params: {aisle: 1.2}}
  - {arrangement: along_walls, objects: [wire_shelving, air_conditioner]}
  zones:
  - {name: racks, location: rows of racks with aisles between them}
  - {name: workbench, location: a desk by the door}
