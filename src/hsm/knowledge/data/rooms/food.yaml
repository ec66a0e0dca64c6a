# Room types of restaurants, cafés, bars and commercial kitchens (see docs/knowledge.md for the format).
rooms:
- name: restaurant
  synonyms: [restaurant dining room, dining area of a restaurant, bistro, brasserie, eatery, diner, trattoria, steakhouse, restaurant floor]
  domain: food
  prefer: {table: dining_table}   # a table here is laid for a meal
  area: {min: 30, typical: 80, max: 400}
  height: 3.0
  people: 32
  essential:
  - {category: dining_table, per_person: 0.25, min: 3, max: 40}
  - {category: dining_chair, per_person: 1.0, min: 8, max: 160}
  - {category: host_stand, count: 1}
  - {category: plate, per_person: 1.0, min: 4, max: 80}
  - {category: glass, per_person: 1.0, min: 4, max: 80}
  optional:
  - {category: booth, count: 2, max: 8}
  - {category: bar_counter, count: 1}
  - {category: bar_stool, count: 3, max: 10}
  - {category: sideboard, count: 1, max: 2}
  - {category: pendant_light, per_area: 0.05, min: 2, max: 20}
  - {category: plant, count: 2, max: 6}
  - {category: candle, count: 4, max: 20}
  - {category: painting, count: 2, max: 8}
  - {category: high_chair, count: 1}
  templates:
  - {arrangement: tables_with_chairs, objects: [dining_table, dining_chair], params: {per_table: 4}}
  - {arrangement: along_walls, objects: [booth, sideboard]}
  - {arrangement: reception_by_door, objects: [host_stand]}
  zones:
  - {name: dining, location: tables with chairs across the room}
  - {name: entrance, location: host stand by the door}
- name: cafe
  synonyms: [café, coffee shop, coffeehouse, coffee house, coffee bar, tea room, tearoom, tea house, espresso bar, cafe bar]
  domain: food
  area: {min: 20, typical: 50, max: 200}
  height: 3.0
  people: 16
  essential:
  - {category: counter, count: 1}
  - {category: espresso_machine, count: 1}
  - {category: bakery_display, count: 1}
  - {category: cash_register, count: 1}
  - {category: bistro_table, per_person: 0.3, min: 2, max: 20}
  - {category: bistro_chair, per_person: 1.0, min: 4, max: 60}
  optional:
  - {category: coffee_grinder, count: 1}
  - {category: menu_board, count: 1}
  - {category: sofa, count: 1, max: 2}
  - {category: armchair, count: 1, max: 4}
  - {category: cup, count: 4, max: 20}
  - {category: bar_stool, count: 2, max: 8}
  - {category: pendant_light, count: 2, max: 8}
  - {category: plant, count: 2, max: 6}
  - {category: cooler, count: 1}
  templates:
  - {arrangement: along_walls, objects: [counter, espresso_machine, bakery_display, cash_register]}
  - {arrangement: tables_with_chairs, objects: [bistro_table, bistro_chair], params: {per_table: 2}}
  zones:
  - {name: counter, location: service counter along the back wall}
  - {name: seating, location: small tables across the room}
- name: pub
  synonyms: [bar, bar room, cocktail bar, wine bar, tavern, sports bar, taproom, tap room, saloon, inn bar, bar and lounge, lounge bar, beer hall]
  domain: food
  area: {min: 30, typical: 80, max: 300}
  height: 3.0
  people: 30
  essential:
  - {category: bar_counter, count: 1}
  - {category: bar_stool, count: 6, max: 16}
  - {category: liquor_shelf, count: 1, max: 3}
  - {category: beer_tap, count: 1, max: 3}
  - {category: bar_table, per_person: 0.1, min: 2, max: 12}
  optional:
  - {category: booth, count: 2, max: 6}
  - {category: dartboard, count: 1}
  - {category: pool_table, count: 1}
  - {category: tv, count: 1, max: 4}
  - {category: jukebox, count: 1}
  - {category: neon_sign, count: 1, max: 3}
  - {category: wine_rack, count: 1}
  - {category: glass, count: 6, max: 30}
  - {category: dining_table, count: 2, max: 8}
  - {category: dining_chair, count: 4, max: 32}
  templates:
  - {arrangement: along_walls, objects: [bar_counter, bar_stool, liquor_shelf]}
  - {arrangement: islands, objects: [bar_table, bar_stool]}
  - {arrangement: along_walls, objects: [booth, dartboard, jukebox]}
  zones:
  - {name: bar, location: counter along a long wall with the back bar behind it}
  - {name: tables, location: high tables and booths in the rest of the room}
- name: fast food restaurant
  synonyms: [fast-food restaurant, fast food place, burger joint, burger restaurant, burger bar, fast food outlet, takeaway, take-away, fried chicken shop]
  domain: food
  area: {min: 40, typical: 100, max: 400}
  height: 3.0
  people: 30
  essential:
  - {category: counter, count: 1}
  - {category: cash_register, count: 2, max: 6}
  - {category: order_kiosk, count: 2, max: 8}
  - {category: soda_fountain, count: 1}
  - {category: menu_board, count: 1, max: 3}
  - {category: booth, count: 2, max: 12}
  - {category: dining_table, per_person: 0.15, min: 2, max: 30}
  - {category: chair, per_person: 0.7, min: 4, max: 80}
  optional:
  - {category: trash_can, count: 2, max: 6}
  - {category: tray, count: 4, max: 20}
  - {category: high_chair, count: 1, max: 2}
  - {category: bar_stool, count: 3, max: 10}
  - {category: deep_fryer, count: 1, max: 3}
  - {category: queue_barrier, count: 1, max: 3}
  templates:
  - {arrangement: along_walls, objects: [counter, cash_register, soda_fountain]}
  - {arrangement: tables_with_chairs, objects: [dining_table, chair], params: {per_table: 4}}
  - {arrangement: along_walls, objects: [booth]}
  - {arrangement: reception_by_door, objects: [order_kiosk]}
  zones:
  - {name: ordering, location: counter and kiosks facing the entrance}
  - {name: dining, location: booths along the walls and tables in the middle}
- name: pizzeria
  synonyms: [pizza restaurant, pizza place, pizza parlor, pizza parlour, pizza shop, pizza kitchen, pizza bar]
  domain: food
  prefer: {table: dining_table}   # a table here is laid for a meal
  area: {min: 30, typical: 70, max: 250}
  height: 3.0
  people: 24
  essential:
  - {category: pizza_oven, count: 1}
  - {category: prep_table, count: 1, max: 3}
  - {category: counter, count: 1}
  - {category: dining_table, per_person: 0.25, min: 3, max: 24}
  - {category: dining_chair, per_person: 1.0, min: 8, max: 96}
  - {category: pizza, count: 2, max: 10}
  optional:
  - {category: cash_register, count: 1}
  - {category: menu_board, count: 1}
  - {category: booth, count: 2, max: 6}
  - {category: cooler, count: 1}
  - {category: wine_rack, count: 1}
  - {category: pendant_light, count: 3, max: 12}
  - {category: commercial_fridge, count: 1}
  templates:
  - {arrangement: along_walls, objects: [pizza_oven, prep_table, counter]}
  - {arrangement: tables_with_chairs, objects: [dining_table, dining_chair], params: {per_table: 4}}
  zones:
  - {name: oven, location: wood-fired oven behind the counter}
  - {name: dining, location: tables in the rest of the room}
- name: buffet restaurant
  synonyms: [buffet, buffet room, all-you-can-eat restaurant, buffet hall, breakfast room, breakfast buffet, carvery restaurant]
  domain: food
  prefer: {table: dining_table}   # a table here is laid for a meal
  area: {min: 50, typical: 120, max: 500}
  height: 3.2
  people: 40
  essential:
  - {category: buffet_counter, count: 2, max: 8}
  - {category: salad_bar, count: 1, max: 3}
  - {category: dining_table, per_person: 0.25, min: 4, max: 40}
  - {category: dining_chair, per_person: 1.0, min: 12, max: 160}
  - {category: chafing_dish, count: 4, max: 20}
  optional:
  - {category: drink_dispenser, count: 1, max: 4}
  - {category: coffee_urn, count: 1, max: 3}
  - {category: banquet_table, count: 1, max: 4}
  - {category: plate, count: 12, max: 60}
  - {category: bakery_display, count: 1}
  - {category: host_stand, count: 1}
  - {category: tray, count: 6, max: 30}
  templates:
  - {arrangement: along_walls, objects: [buffet_counter, salad_bar, banquet_table]}
  - {arrangement: tables_with_chairs, objects: [dining_table, dining_chair], params: {per_table: 4}}
  zones:
  - {name: buffet, location: serving counters along a wall}
  - {name: dining, location: tables across the rest of the room}
- name: cafeteria
  synonyms: [canteen, school cafeteria, staff canteen, mess hall, lunchroom, lunch room, refectory, staff restaurant, student cafeteria]
  domain: food
  prefer: {table: dining_table}   # a table here is laid for a meal
  area: {min: 50, typical: 150, max: 800}
  height: 3.2
  people: 60
  essential:
  - {category: buffet_counter, count: 1, max: 4}
  - {category: reading_table, per_person: 0.12, min: 3, max: 40}
  - {category: chair, per_person: 1.0, min: 12, max: 300}
  - {category: checkout_counter, count: 1, max: 3}
  - {category: tray, count: 8, max: 40}
  optional:
  - {category: vending_machine, count: 1, max: 4}
  - {category: cooler, count: 1, max: 3}
  - {category: trash_can, count: 2, max: 8}
  - {category: recycling_bin, count: 1, max: 4}
  - {category: microwave, count: 1, max: 4}
  - {category: water_cooler, count: 1}
  templates:
  - {arrangement: along_walls, objects: [buffet_counter, checkout_counter, cooler]}
  - {arrangement: tables_with_chairs, objects: [reading_table, chair], params: {per_table: 8}}
  zones:
  - {name: servery, location: counters along one wall}
  - {name: seating, location: long tables in rows}
- name: restaurant kitchen
  synonyms: [commercial kitchen, professional kitchen, catering kitchen, industrial kitchen, restaurant's kitchen, back of house, kitchen of a restaurant, hotel kitchen]
  domain: food
  area: {min: 15, typical: 40, max: 200}
  height: 3.0
  people: 4
  essential:
  - {category: commercial_range, count: 1, max: 4}
  - {category: prep_table, count: 2, max: 8}
  - {category: commercial_fridge, count: 1, max: 4}
  - {category: commercial_sink, count: 1, max: 3}
  - {category: range_hood, count: 1, max: 3}
  - {category: wire_shelving, count: 1, max: 6}
  optional:
  - {category: deep_fryer, count: 1, max: 3}
  - {category: griddle, count: 1, max: 2}
  - {category: ice_machine, count: 1}
  - {category: speed_rack, count: 1, max: 3}
  - {category: dishwasher, count: 1}
  - {category: mop_bucket, count: 1}
  - {category: trash_can, count: 1, max: 3}
  - {category: pot, count: 2, max: 10}
  - {category: frying_pan, count: 2, max: 10}
  - {category: fire_extinguisher, count: 1}
  templates:
  - {arrangement: along_walls, objects: [commercial_range, deep_fryer, griddle, commercial_fridge, commercial_sink]}
  - {arrangement: islands, objects: [prep_table]}
  zones:
  - {name: hot line, location: ranges and fryers under the hood along one wall}
  - {name: prep, location: steel tables in the middle}
  - {name: wash, location: sinks and the dishwasher near the door}
