# Room types of hotels (see docs/knowledge.md for the format).
rooms:
- name: hotel lobby
  synonyms: [hotel reception, hotel entrance, hotel foyer, lobby lounge, hotel lounge, front desk area, motel lobby, hostel reception]
  domain: hospitality
  area: {min: 30, typical: 80, max: 400}
  height: 3.5
  people: 10
  essential:
  - {category: reception_desk, count: 1}
  - {category: office_chair, count: 1, max: 3}
  - {category: sofa, count: 1, max: 4}
  - {category: armchair, count: 2, max: 8}
  - {category: coffee_table, count: 1, max: 4}
  - {category: luggage_cart, count: 1, max: 3}
  - {category: plant, count: 2, max: 8}
  optional:
  - {category: chandelier, count: 1}
  - {category: rug, count: 1, max: 3}
  - {category: service_bell, count: 1}
  - {category: brochure_rack, count: 1}
  - {category: console_table, count: 1}
  - {category: painting, count: 2, max: 6}
  - {category: grandfather_clock, count: 1}
  - {category: indoor_tree, count: 1, max: 4}
  templates:
  - {arrangement: reception_by_door, objects: [reception_desk, office_chair, service_bell]}
  - {arrangement: center, objects: [coffee_table, sofa, armchair, rug]}
  zones:
  - {name: front desk, location: reception desk facing the entrance}
  - {name: lounge, location: seating group in the middle of the room}
- name: hotel room
  synonyms: [hotel bedroom, motel room, inn room, hostel room, hotel suite, guest suite, b&b room, guesthouse room, hotel room with a double bed]
  domain: hospitality
  area: {min: 12, typical: 22, max: 50}
  height: 2.7
  people: 2
  essential:
  - {category: bed, count: 1}
  - {category: nightstand, count: 2}
  - {category: desk, count: 1}
  - {category: chair, count: 1}
  - {category: tv, count: 1}
  - {category: luggage_rack, count: 1}
  - {category: wardrobe, count: 1}
  optional:
  - {category: armchair, count: 1}
  - {category: minibar, count: 1}
  - {category: safe, count: 1}
  - {category: floor_lamp, count: 1}
  - {category: table_lamp, count: 2}
  - {category: kettle, count: 1}
  - {category: mirror, count: 1}
  - {category: painting, count: 1, max: 2}
  - {category: curtain, count: 1}
  - {category: ironing_board, count: 1}
  - {category: coffee_table, count: 1}
  templates:
  - {arrangement: along_walls, objects: [bed, nightstand]}
  - {arrangement: along_walls, objects: [desk, chair, tv, minibar]}
  - {arrangement: reception_by_door, objects: [wardrobe, luggage_rack]}
  zones:
  - {name: sleeping, location: bed against the wall with a nightstand each side}
  - {name: work, location: desk and TV on the opposite wall}
  - {name: entry, location: wardrobe and luggage rack by the door}
