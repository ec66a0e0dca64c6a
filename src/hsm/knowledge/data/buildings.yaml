# Buildings: how room types sit in a floor plan, which ones join, and the kinds of building a text may
# name. Read by hsm.building (the reader and the floor-plan solver); see docs/buildings.md.
wall_thickness: 0.12          # interior walls (m); rooms are inset by half of it on each shared side
exterior_wall_thickness: 0.2
room_height: 2.7
door_height: 2.1
entrance_width: 1.0
door_corner_clearance: 0.15   # a door's leaf stays this far from the corner of its wall
door_at_wall_end: true        # an interior door at an end of its shared wall, the rest of the wall left whole
window_width: 1.2
window_height: 1.2
window_sill: 0.9
content_area_factor: 3.0      # a room is at least 3x the footprint of the floor furniture it must hold

attach_words: [en-suite, ensuite, en suite, attached, adjoining, connecting, its own, their own, own, private]
reference_phrases: [adjacent to, next to, beside, "off", opposite, across from, near, connected to, opens onto,
  opening onto, leads to, leading to, behind, beyond, between]
ordinals: {first: 1, second: 2, third: 3, fourth: 4, fifth: 5, sixth: 6, seventh: 7, eighth: 8, ninth: 9,
  tenth: 10, last: -1}
size_words: {small: 0.8, tiny: 0.65, compact: 0.8, large: 1.3, big: 1.3, spacious: 1.35, huge: 1.6, master: 1.25,
  grand: 1.5}
search_nodes: 4096            # layouts the floor-plan search scores at most (deterministic, never a time limit)

rooms:
- {name: living room, public: true}
- {name: dining room, public: true}
- {name: kitchen}
- {name: bedroom, private: true}
- {name: kids room, private: true}
- {name: study, private: true}
- {name: office, private: true}
- {name: den}
- {name: bathroom, private: true, needs_window: false, attach_to: [bedroom, kids room, hotel room, exam room],
   area: {min: 3, typical: 5, max: 10}, door_width: 0.8, min_side: 1.5}
- {name: walk-in closet, private: true, needs_window: false, attach_to: [bedroom], door_width: 0.8, min_side: 1.2}
- {name: laundry room, needs_window: false, door_width: 0.8, min_side: 1.4}
- {name: hallway, circulation: true, needs_window: false, min_side: 1.2,
   passage: "a hallway with a doormat, a mirror on the wall and a ceiling lamp"}
- {name: waiting room, public: true, area: {min: 12, typical: 20, max: 60}}
- {name: exam room, private: true, area: {min: 9, typical: 12, max: 20}}
- {name: dental office, private: true}
- {name: hotel lobby, public: true, area: {min: 20, typical: 35, max: 120}}
- {name: hotel room, private: true, area: {min: 12, typical: 16, max: 40}}
- {name: office lobby, public: true, area: {min: 12, typical: 20, max: 80}}
- {name: conference room, area: {min: 12, typical: 20, max: 60}}
- {name: open plan office, public: true, area: {min: 30, typical: 50, max: 300}}
- {name: server room, needs_window: false, area: {min: 4, typical: 8, max: 40}}
- {name: classroom, area: {min: 30, typical: 45, max: 90}}
- {name: library, area: {min: 25, typical: 40, max: 200}}
- {name: computer lab, area: {min: 25, typical: 40, max: 90}}
- {name: restaurant, public: true, area: {min: 30, typical: 60, max: 400}}
- {name: restaurant kitchen, needs_window: false, area: {min: 12, typical: 25, max: 200}}
- {name: cafe, public: true}

adjacency:
- {a: kitchen, b: dining room, weight: 3}
- {a: kitchen, b: living room, weight: 1.5}
- {a: dining room, b: living room, weight: 2}
- {a: restaurant kitchen, b: restaurant, weight: 4}
- {a: restaurant kitchen, b: cafe, weight: 4}
- {a: bathroom, b: bedroom, weight: 1, door: false}
- {a: walk-in closet, b: bedroom, weight: 4}
- {a: laundry room, b: kitchen, weight: 1, door: false}
- {a: waiting room, b: exam room, weight: 1.5}
- {a: hotel lobby, b: hotel room, weight: 0.5, door: false}
- {a: conference room, b: open plan office, weight: 1.5}
- {a: server room, b: open plan office, weight: 1, door: false}

kinds:
- name: apartment
  nouns: [apartment, flat, condo, condominium, studio apartment, penthouse]
  default_rooms: [living room, kitchen, bedroom, bathroom]
  corridor_from: 5
  corridor_width: 1.3
- name: house
  nouns: [house, family home, cottage, bungalow, villa, townhouse, farmhouse]
  default_rooms: [living room, kitchen, dining room, bedroom, bedroom, bathroom]
  corridor_from: 5
  corridor_width: 1.3
- name: clinic
  marker_rooms: [exam room, dental office, waiting room]
  nouns: [clinic, dental practice, dental clinic, medical practice, doctor's office, doctors office, health centre, health center, surgery]
  default_rooms: [waiting room, exam room, exam room, bathroom]
  corridor_from: 3
  corridor_width: 1.6
- name: office floor
  marker_rooms: [open plan office, conference room, office lobby, server room]
  nouns: [office floor, office suite, office space, coworking space, company floor, startup office]
  default_rooms: [office lobby, open plan office, conference room, kitchen, bathroom]
  corridor_from: 3
  corridor_width: 1.5
- name: hotel floor
  marker_rooms: [hotel room, hotel lobby]
  nouns: [hotel floor, hotel, motel, guest house, guesthouse, inn, hostel, bed and breakfast]
  default_rooms: [hotel lobby, hotel room, hotel room, hotel room, bathroom]
  room_map: {office lobby: hotel lobby, bedroom: hotel room}
  corridor_from: 3
  corridor_width: 1.6
- name: school wing
  marker_rooms: [classroom, computer lab]
  nouns: [school wing, school, school building, wing of a school, primary school, elementary school]
  default_rooms: [classroom, classroom, library, bathroom]
  corridor_from: 3
  corridor_width: 2.4
- name: restaurant
  marker_rooms: [restaurant, cafe, restaurant kitchen, pizzeria, pub]
  nouns: [restaurant building, diner building]
  default_rooms: [restaurant, restaurant kitchen, bathroom]
  room_map: {kitchen: restaurant kitchen}
  corridor_from: 6
  corridor_width: 1.4
