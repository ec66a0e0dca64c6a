# Room types of public services: waiting rooms, laundromats, post offices, banks (see docs/knowledge.md).
rooms:
- name: waiting room
  synonyms: [waiting area, waiting lounge, patient waiting room, waiting hall, departure lounge, reception waiting area, clinic waiting room]
  domain: public
  area: {min: 12, typical: 30, max: 150}
  height: 2.8
  people: 12
  essential:
  - {category: beam_seating, per_person: 0.3, min: 2, max: 20}
  - {category: coffee_table, count: 1, max: 3}
  - {category: magazine_rack, count: 1}
  - {category: plant, count: 1, max: 4}
  - {category: reception_desk, count: 1}
  optional:
  - {category: water_cooler, count: 1}
  - {category: tv, count: 1}
  - {category: guest_chair, count: 2, max: 10}
  - {category: brochure_rack, count: 1}
  - {category: clock, count: 1}
  - {category: vending_machine, count: 1}
  - {category: trash_can, count: 1}
  - {category: toy_chest, count: 1}
  - {category: painting, count: 1, max: 4}
  - {category: sanitizer_dispenser, count: 1}
  templates:
  - {arrangement: along_walls, objects: [beam_seating, guest_chair]}
  - {arrangement: reception_by_door, objects: [reception_desk]}
  - {arrangement: center, objects: [coffee_table, magazine_rack]}
  zones:
  - {name: seating, location: rows of seats along the walls}
  - {name: reception, location: desk by the entrance}
- name: laundromat
  synonyms: [launderette, laundrette, coin laundry, self-service laundry, laundry shop, wash house, washateria]
  domain: public
  area: {min: 25, typical: 60, max: 200}
  height: 3.0
  people: 6
  essential:
  - {category: guest_chair, count: 3, max: 10}
  - {category: washing_machine, per_area: 0.15, min: 4, max: 30}
  - {category: dryer, per_area: 0.12, min: 3, max: 24}
  - {category: folding_table, count: 1, max: 4}
  - {category: laundry_cart, count: 2, max: 8}
  - {category: beam_seating, count: 1, max: 3}
  optional:
  - {category: vending_machine, count: 1, max: 2}
  - {category: trash_can, count: 1, max: 3}
  - {category: bulletin_board, count: 1}
  - {category: tv, count: 1}
  - {category: laundry_basket, count: 2, max: 6}
  - {category: clock, count: 1}
  templates:
  - {arrangement: along_walls, objects: [washing_machine, dryer]}
  - {arrangement: islands, objects: [folding_table, laundry_cart]}
  zones:
  - {name: machines, location: washers and dryers in rows along the walls}
  - {name: folding, location: folding tables in the middle}
  - {name: waiting, location: chairs by the window}
- name: post office
  synonyms: [post office branch, postal office, mail room, mailroom, postal counter, parcel shop, courier office]
  domain: public
  area: {min: 25, typical: 60, max: 300}
  height: 3.0
  people: 8
  essential:
  - {category: service_counter, count: 1, max: 3}
  - {category: queue_barrier, count: 2, max: 6}
  - {category: mailbox, count: 1}
  - {category: food_scale, count: 1}
  - {category: pigeonholes, count: 1}
  optional:
  - {category: parcel_locker, count: 1}
  - {category: brochure_rack, count: 1}
  - {category: wall_shelving, count: 1, max: 3}
  - {category: order_kiosk, count: 1}
  - {category: storage_bin, count: 2, max: 10}
  - {category: trash_can, count: 1}
  - {category: clock, count: 1}
  templates:
  - {arrangement: front_wall, objects: [service_counter, food_scale]}
  - {arrangement: rows_facing_front, objects: [queue_barrier]}
  - {arrangement: along_walls, objects: [pigeonholes, parcel_locker, wall_shelving]}
  zones:
  - {name: counters, location: service counters across the back}
  - {name: queue, location: barriers leading to the counters}
  - {name: self service, location: post box and lockers by the door}
- name: bank
  synonyms: [bank branch, bank lobby, banking hall, bank office, credit union, savings bank branch]
  domain: public
  area: {min: 40, typical: 120, max: 500}
  height: 3.5
  people: 10
  essential:
  - {category: service_counter, count: 1, max: 4}
  - {category: queue_barrier, count: 2, max: 8}
  - {category: atm, count: 1, max: 6}
  - {category: desk, count: 1, max: 6}
  - {category: office_chair, count: 1, max: 6}
  - {category: guest_chair, count: 2, max: 12}
  optional:
  - {category: safe, count: 1}
  - {category: brochure_rack, count: 1}
  - {category: beam_seating, count: 1, max: 3}
  - {category: plant, count: 2, max: 6}
  - {category: security_camera, count: 2, max: 8}
  - {category: clock, count: 1}
  - {category: painting, count: 1, max: 4}
  templates:
  - {arrangement: front_wall, objects: [service_counter]}
  - {arrangement: rows_facing_front, objects: [queue_barrier]}
  - {arrangement: along_walls, objects: [atm, desk, office_chair, guest_chair]}
  zones:
  - {name: tellers, location: teller counters across the back}
  - {name: advisers, location: desks with chairs along a side wall}
  - {name: atms, location: cash machines by the entrance}
