# Room types of the built-in knowledge base (homes): see docs/knowledge.md for the format.
rooms:
- name: kids room
  synonyms: [kids bedroom, kid's bedroom, kids' bedroom, children's bedroom, child's bedroom, kid's room, kids'
      room, child's room, children's room, nursery, playroom, play room, boy's room, girl's room]
  domain: home
  area: {min: 8, typical: 12, max: 20}
  essential:
  - {category: bed}
  - {category: toy_chest}
  - {category: bookshelf}
  - {category: rug}
  optional:
  - {category: bean_bag}
  - {category: desk}
  - {category: shelving_unit}
  - {category: play_mat}
- name: living room
  synonyms: [lounge, family room, sitting room, living area, living space, tv room, front room, drawing room]
  domain: home
  area: {min: 12, typical: 20, max: 40}
  essential:
  - {category: sofa}
  - {category: coffee_table}
  - {category: tv_stand}
  - {category: armchair}
  - {category: rug}
  optional:
  - {category: side_table}
  - {category: bookshelf}
  - {category: floor_lamp}
  - {category: plant}
  - {category: console_table}
  zones:
  - {name: seating, location: sofa against the longest wall facing the media wall}
  - {name: media, location: on the wall opposite the sofa}
  - {name: reading, location: in a corner by the window}
- name: bedroom
  synonyms: [guest room, master bedroom, master room, dorm room, dorm, sleeping area, bedsit, spare room]
  domain: home
  area: {min: 8, typical: 14, max: 30}
  essential:
  - {category: bed}
  - {category: nightstand, count: 2}
  - {category: wardrobe}
  optional:
  - {category: dresser}
  - {category: armchair}
  - {category: desk}
  - {category: plant}
  - {category: bench}
  zones:
  - {name: sleeping, location: bed against the wall opposite the door}
  - {name: storage, location: along a side wall}
  - {name: dressing, location: near the door}
- name: dining room
  synonyms: [dining area, dining hall, breakfast nook]
  domain: home
  prefer: {table: dining_table}   # a plain table here is a dining table
  area: {min: 9, typical: 14, max: 30}
  essential:
  - {category: dining_table}
  - {category: dining_chair, count: 4}
  - {category: sideboard}
  optional:
  - {category: plant}
  - {category: cabinet}
  - {category: console_table}
  - {category: bookshelf}
  zones:
  - {name: dining, location: table in the middle of the room}
  - {name: serving, location: sideboard against a wall}
- name: kitchen
  synonyms: [kitchenette, pantry, office kitchen, staff kitchen, break room, breakroom, tea kitchen]
  domain: home
  prefer: {table: dining_table}   # a plain table here is a dining table
  area: {min: 6, typical: 12, max: 30}
  essential:
  - {category: counter}
  - {category: refrigerator}
  - {category: stove}
  - {category: sink}
  optional:
  - {category: dining_table}
  - {category: cabinet}
  - {category: trash_can}
  - {category: oven}
  - {category: range_hood}
  - {category: dishwasher}
  - {category: microwave}
  - {category: bar_stool, count: 2, max: 4}
  - {category: kitchen_island}
  zones:
  - {name: cooking, location: counters along the walls}
  - {name: eating, location: table or island in the middle}
- name: bathroom
  synonyms: [restroom, washroom, toilet room, powder room, ensuite, en-suite]
  domain: home
  area: {min: 3, typical: 6, max: 15}
  essential:
  - {category: toilet}
  - {category: sink}
  - {category: bathtub, alternatives: [shower]}
  - {category: mirror}
  optional:
  - {category: vanity, alternatives: [sink]}
  - {category: towel_rack}
  - {category: towel_warmer}
  - {category: laundry_basket}
  - {category: trash_can}
  - {category: bath_mat}
  - {category: medicine_cabinet}
  - {category: plant}
  zones:
  - {name: bathing, location: tub or shower along the far wall}
  - {name: washing, location: sink near the door}
- name: study
  synonyms: [study room]
  domain: home
  area: {min: 6, typical: 10, max: 20}
  essential:
  - {category: desk}
  - {category: office_chair}
  - {category: bookshelf}
  optional:
  - {category: armchair}
  - {category: floor_lamp}
  - {category: plant}
  - {category: side_table}
- name: office
  synonyms: [home office, workspace, workroom, study office]
  domain: home
  area: {min: 6, typical: 12, max: 40}
  essential:
  - {category: desk}
  - {category: office_chair}
  - {category: bookshelf}
  - {category: filing_cabinet}
  optional:
  - {category: plant}
  - {category: armchair}
  - {category: side_table}
  - {category: cabinet}
  zones:
  - {name: work, location: desk by the window}
  - {name: storage, location: shelves against a wall}
  - {name: meeting, location: open middle}
- name: gaming room
  synonyms: [gaming setup, gamer room, video game room, esports room]
  domain: home
  area: {min: 8, typical: 14, max: 30}
  essential:
  - {category: desk}
  - {category: office_chair}
  - {category: tv_stand}
  - {category: sofa}
  optional:
  - {category: bean_bag}
  - {category: shelving_unit}
  - {category: side_table}
  - {category: plant}
- name: basement
  synonyms: [cellar]
  domain: home
  area: {min: 12, typical: 25, max: 60}
  essential:
  - {category: sofa}
  - {category: shelving_unit}
  optional:
  - {category: cabinet}
  - {category: plant}
- name: gym
  synonyms: [home gym, fitness room, workout room, exercise room]
  domain: home
  area: {min: 10, typical: 20, max: 60}
  essential:
  - {category: dumbbell_rack, count: 1, max: 3}
  - {category: treadmill}
  - {category: exercise_bike}
  - {category: weight_bench}
  - {category: mirror}
  optional:
  - {category: bench}
  - {category: shelving_unit}
  - {category: plant}
  - {category: cabinet}
- name: den
  synonyms: [reading nook, reading corner, nook, snug]
  domain: home
  area: {min: 8, typical: 14, max: 25}
  essential:
  - {category: armchair, count: 2}
  - {category: bookshelf}
  - {category: side_table}
  - {category: floor_lamp}
  optional:
  - {category: plant}
- name: laundry room
  synonyms: [laundry, utility room]
  domain: home
  area: {min: 4, typical: 7, max: 15}
  essential:
  - {category: washing_machine}
  - {category: cabinet}
  - {category: laundry_basket}
  optional:
  - {category: dryer}
  - {category: ironing_board}
  - {category: drying_rack}
  - {category: vanity}
  templates:
  - {arrangement: along_walls, objects: [washing_machine, dryer, cabinet]}
- name: hallway
  synonyms: [entryway, foyer, corridor, mudroom, hall]
  domain: home
  area: {min: 3, typical: 6, max: 15}
  essential:
  - {category: console_table}
  - {category: coat_rack}
  - {category: shoe_rack}
  optional:
  - {category: mirror}
  - {category: umbrella_stand}
  - {category: doormat}
  - {category: bench}
  templates:
  - {arrangement: along_walls, objects: [console_table, shoe_rack, coat_rack]}
