# Room types of shops, salons and services (see docs/knowledge.md for the format).
rooms:
- name: pharmacy
  synonyms: [chemist, chemist's, drugstore, drug store, apothecary, pharmacy shop, dispensary]
  domain: retail
  area: {min: 25, typical: 60, max: 200}
  height: 3.0
  people: 4
  essential:
  - {category: display_case, count: 1, max: 4}
  - {category: guest_chair, count: 2, max: 6}
  - {category: service_counter, count: 1}
  - {category: gondola_shelving, per_area: 0.04, min: 2, max: 12}
  - {category: wall_shelving, per_area: 0.04, min: 2, max: 10}
  - {category: cash_register, count: 1}
  - {category: pill_bottle, count: 6, max: 30}
  optional:
  - {category: checkout_counter, count: 1}
  - {category: card_catalog, count: 1}
  - {category: beam_seating, count: 1}
  - {category: physician_scale, count: 1}
  - {category: cooler, count: 1}
  - {category: brochure_rack, count: 1}
  - {category: queue_barrier, count: 1, max: 2}
  - {category: security_gate, count: 1}
  templates:
  - {arrangement: along_walls, objects: [wall_shelving]}
  - {arrangement: rows_facing_front, objects: [service_counter, gondola_shelving], params: {aisle: 1.2}}
  - {arrangement: reception_by_door, objects: [checkout_counter, cash_register]}
  zones:
  - {name: dispensary, location: counter at the back with shelves behind it}
  - {name: aisles, location: gondolas of products in the middle}
- name: bookstore
  synonyms: [bookshop, book store, book shop, bookseller, secondhand bookshop, used bookstore]
  domain: retail
  area: {min: 25, typical: 70, max: 300}
  height: 3.0
  people: 6
  essential:
  - {category: bookshelf, per_area: 0.08, min: 4, max: 30}
  - {category: display_table, per_area: 0.02, min: 1, max: 6}
  - {category: checkout_counter, count: 1}
  - {category: cash_register, count: 1}
  - {category: book, count: 12, max: 60}
  optional:
  - {category: armchair, count: 1, max: 4}
  - {category: stepladder, count: 1}
  - {category: book_cart, count: 1}
  - {category: magazine_rack, count: 1}
  - {category: rug, count: 1}
  - {category: floor_lamp, count: 1}
  - {category: plant, count: 1}
  templates:
  - {arrangement: along_walls, objects: [bookshelf]}
  - {arrangement: islands, objects: [display_table]}
  - {arrangement: reception_by_door, objects: [checkout_counter, cash_register]}
  zones:
  - {name: shelves, location: bookcases along every wall}
  - {name: new releases, location: display tables in the middle}
  - {name: till, location: counter by the door}
- name: florist
  synonyms: [flower shop, florist's, florist shop, flower store, floristry, flower stall]
  domain: retail
  area: {min: 15, typical: 35, max: 100}
  height: 3.0
  people: 3
  essential:
  - {category: flower_bucket, per_area: 0.25, min: 4, max: 30}
  - {category: flower_stand, count: 1, max: 3}
  - {category: checkout_counter, count: 1}
  - {category: cooler, count: 1, max: 3}
  - {category: prep_table, count: 1}
  optional:
  - {category: bouquet, count: 3, max: 10}
  - {category: potted_plant, count: 4, max: 16}
  - {category: indoor_tree, count: 1, max: 3}
  - {category: vase, count: 4, max: 12}
  - {category: display_table, count: 1}
  - {category: cash_register, count: 1}
  - {category: planter, count: 1}
  templates:
  - {arrangement: along_walls, objects: [flower_stand, cooler, flower_bucket]}
  - {arrangement: reception_by_door, objects: [checkout_counter, cash_register]}
  - {arrangement: islands, objects: [display_table]}
  zones:
  - {name: buckets, location: buckets and tiered stands along the walls}
  - {name: workbench, location: arranging table behind the counter}
- name: bakery
  synonyms: [bakeshop, patisserie, bake shop, cake shop, pastry shop, boulangerie, bakers, baker's]
  domain: food
  area: {min: 15, typical: 40, max: 120}
  height: 3.0
  people: 6
  essential:
  - {category: display_case, count: 1, max: 4}
  - {category: oven, count: 1, max: 3}
  - {category: bakery_display, count: 1, max: 3}
  - {category: bread_rack, count: 1, max: 4}
  - {category: checkout_counter, count: 1}
  - {category: cash_register, count: 1}
  optional:
  - {category: bistro_table, count: 2, max: 6}
  - {category: bistro_chair, count: 4, max: 12}
  - {category: espresso_machine, count: 1}
  - {category: cake_stand, count: 2, max: 6}
  - {category: speed_rack, count: 1}
  - {category: menu_board, count: 1}
  - {category: bread, count: 6, max: 30}
  templates:
  - {arrangement: along_walls, objects: [bread_rack, bakery_display]}
  - {arrangement: tables_with_chairs, objects: [bistro_table, bistro_chair], params: {per_table: 2}}
  zones:
  - {name: counter, location: pastry case and till across the room}
  - {name: bread wall, location: bread racks behind the counter}
  - {name: seating, location: a few small tables by the window}
- name: deli
  synonyms: [delicatessen, deli shop, sandwich shop, sandwich bar, charcuterie, butcher shop, butcher's, cheese shop]
  domain: food
  area: {min: 15, typical: 40, max: 120}
  height: 3.0
  people: 6
  essential:
  - {category: bistro_chair, count: 4, max: 8}
  - {category: display_case, count: 1, max: 3}
  - {category: deli_counter, count: 1, max: 3}
  - {category: meat_slicer, count: 1}
  - {category: food_scale, count: 1}
  - {category: cooler, count: 1, max: 4}
  - {category: cash_register, count: 1}
  - {category: wall_shelving, count: 1, max: 4}
  optional:
  - {category: checkout_counter, count: 1}
  - {category: bistro_table, count: 1, max: 4}
  - {category: menu_board, count: 1}
  - {category: prep_table, count: 1}
  - {category: bread_rack, count: 1}
  templates:
  - {arrangement: along_walls, objects: [cooler, wall_shelving]}
  - {arrangement: front_wall, objects: [deli_counter, meat_slicer]}
  zones:
  - {name: counter, location: refrigerated counter with the slicer and scale}
  - {name: shelves, location: shelves and coolers along the walls}
- name: clothing store
  synonyms: [clothes shop, clothes store, clothing shop, boutique, fashion store, fashion boutique, apparel store, dress shop, menswear store, shoe store, shoe shop]
  domain: retail
  area: {min: 25, typical: 80, max: 400}
  height: 3.2
  people: 8
  essential:
  - {category: mirror, count: 1, max: 4}
  - {category: clothing_rack, per_area: 0.06, min: 2, max: 20}
  - {category: mannequin, count: 2, max: 8}
  - {category: display_table, count: 1, max: 6}
  - {category: checkout_counter, count: 1}
  - {category: floor_mirror, count: 1, max: 4}
  optional:
  - {category: wall_shelving, count: 1, max: 6}
  - {category: shoe_display, count: 1}
  - {category: fitting_room_bench, count: 1, max: 3}
  - {category: folded_clothes, count: 4, max: 20}
  - {category: cash_register, count: 1}
  - {category: security_gate, count: 1}
  - {category: handbag, count: 2, max: 8}
  - {category: rug, count: 1}
  templates:
  - {arrangement: islands, objects: [display_table, clothing_rack]}
  - {arrangement: along_walls, objects: [wall_shelving, shoe_display, floor_mirror]}
  - {arrangement: reception_by_door, objects: [checkout_counter, cash_register, security_gate]}
  zones:
  - {name: window, location: mannequins by the entrance}
  - {name: racks, location: clothing rails in the middle}
  - {name: till, location: counter near the door}
- name: supermarket
  synonyms: [grocery store, grocery, grocer's, grocers, convenience store, corner shop, mini market, minimart, food store, market, food market, greengrocer, greengrocer's]
  domain: retail
  area: {min: 40, typical: 200, max: 3000}
  height: 3.5
  people: 15
  essential:
  - {category: gondola_shelving, per_area: 0.04, min: 3, max: 60}
  - {category: checkout_counter, per_area: 0.006, min: 1, max: 12}
  - {category: cash_register, per_area: 0.006, min: 1, max: 12}
  - {category: cooler, per_area: 0.015, min: 1, max: 20}
  - {category: produce_stand, count: 1, max: 6}
  - {category: shopping_cart, count: 4, max: 30}
  optional:
  - {category: shopping_basket, count: 4, max: 20}
  - {category: chest_freezer, count: 1, max: 6}
  - {category: wall_shelving, per_area: 0.01, max: 12}
  - {category: ice_cream_freezer, count: 1, max: 3}
  - {category: bread_rack, count: 1, max: 3}
  - {category: deli_counter, count: 1}
  - {category: hanging_sign, count: 2, max: 10}
  - {category: security_gate, count: 1}
  templates:
  - {arrangement: rows_facing_front, objects: [gondola_shelving], params: {aisle: 1.6}}
  - {arrangement: along_walls, objects: [cooler, wall_shelving, chest_freezer]}
  - {arrangement: reception_by_door, objects: [checkout_counter, cash_register]}
  - {arrangement: islands, objects: [produce_stand]}
  zones:
  - {name: aisles, location: parallel gondola aisles}
  - {name: chilled, location: coolers along the back wall}
  - {name: checkouts, location: tills by the entrance}
  - {name: produce, location: fruit and vegetable stands near the entrance}
- name: hardware store
  synonyms: [hardware shop, diy store, diy shop, home improvement store, tool shop, tool store, ironmonger, ironmonger's]
  domain: retail
  area: {min: 40, typical: 150, max: 2000}
  height: 3.6
  people: 6
  essential:
  - {category: gondola_shelving, per_area: 0.03, min: 2, max: 40}
  - {category: pegboard, count: 2, max: 10}
  - {category: wire_shelving, per_area: 0.02, min: 1, max: 20}
  - {category: checkout_counter, count: 1, max: 4}
  - {category: cash_register, count: 1}
  optional:
  - {category: tool_chest, count: 1, max: 4}
  - {category: stepladder, count: 1, max: 3}
  - {category: shopping_cart, count: 2, max: 10}
  - {category: toolbox, count: 2, max: 6}
  - {category: storage_bin, count: 4, max: 20}
  - {category: workbench, count: 1}
  - {category: lawn_mower, count: 1, max: 3}
  templates:
  - {arrangement: rows_facing_front, objects: [gondola_shelving], params: {aisle: 1.5}}
  - {arrangement: along_walls, objects: [pegboard, wire_shelving]}
  - {arrangement: reception_by_door, objects: [checkout_counter, cash_register]}
  zones:
  - {name: aisles, location: gondolas of tools and parts}
  - {name: walls, location: pegboards and racking along the walls}
- name: electronics store
  synonyms: [electronics shop, phone shop, phone store, mobile phone shop, tech store, computer shop, computer store, gadget shop, electrical store, appliance store]
  domain: retail
  area: {min: 30, typical: 100, max: 1000}
  height: 3.2
  people: 8
  essential:
  - {category: display_table, per_area: 0.03, min: 2, max: 12}
  - {category: wall_shelving, count: 2, max: 12}
  - {category: tv, count: 3, max: 20}
  - {category: checkout_counter, count: 1}
  - {category: cash_register, count: 1}
  - {category: laptop, count: 3, max: 20}
  optional:
  - {category: display_case, count: 1, max: 6}
  - {category: phone, count: 4, max: 20}
  - {category: tablet, count: 2, max: 12}
  - {category: headphones, count: 2, max: 12}
  - {category: speaker, count: 2, max: 8}
  - {category: security_gate, count: 1}
  - {category: tall_stool, count: 2, max: 8}
  templates:
  - {arrangement: islands, objects: [display_table]}
  - {arrangement: along_walls, objects: [wall_shelving, display_case]}
  - {arrangement: front_wall, objects: [tv]}
  - {arrangement: reception_by_door, objects: [checkout_counter, cash_register]}
  zones:
  - {name: tables, location: demo tables with laptops and phones in the middle}
  - {name: tv wall, location: screens along the back wall}
- name: hair salon
  synonyms: [salon, hairdresser, hairdresser's, hairdressers, beauty salon, hair studio, salon studio, hairdressing salon, nail salon, beauty parlour, beauty parlor]
  domain: retail
  area: {min: 20, typical: 45, max: 150}
  height: 3.0
  people: 4
  essential:
  - {category: mirror, count: 2, max: 8}
  - {category: styling_station, per_person: 1.0, min: 2, max: 12}
  - {category: salon_chair, per_person: 1.0, min: 2, max: 12}
  - {category: shampoo_station, count: 1, max: 4}
  - {category: reception_desk, count: 1}
  - {category: guest_chair, count: 2, max: 6}
  optional:
  - {category: hair_dryer_chair, count: 1, max: 3}
  - {category: salon_trolley, count: 1, max: 4}
  - {category: hair_dryer, count: 2, max: 12}
  - {category: wall_shelving, count: 1}
  - {category: manicure_table, count: 1, max: 3}
  - {category: pedicure_chair, count: 1, max: 2}
  - {category: plant, count: 1, max: 3}
  - {category: magazine_rack, count: 1}
  templates:
  - {arrangement: along_walls, objects: [styling_station, salon_chair]}
  - {arrangement: reception_by_door, objects: [reception_desk, guest_chair]}
  - {arrangement: corner, objects: [shampoo_station, hair_dryer_chair]}
  zones:
  - {name: styling, location: mirrored stations along one wall}
  - {name: washing, location: backwash basins at the back}
  - {name: reception, location: desk and waiting chairs by the door}
- name: barber shop
  synonyms: [barbershop, barber's, barbers, barber, barber salon, men's barber]
  domain: retail
  area: {min: 15, typical: 35, max: 100}
  height: 3.0
  people: 3
  essential:
  - {category: barber_chair, per_person: 1.0, min: 1, max: 8}
  - {category: styling_station, per_person: 1.0, min: 1, max: 8}
  - {category: guest_chair, count: 3, max: 8}
  - {category: barber_pole, count: 1}
  optional:
  - {category: shampoo_station, count: 1}
  - {category: coat_rack, count: 1}
  - {category: magazine_rack, count: 1}
  - {category: tv, count: 1}
  - {category: cash_register, count: 1}
  - {category: salon_trolley, count: 1, max: 3}
  - {category: sofa, count: 1}
  templates:
  - {arrangement: along_walls, objects: [styling_station, barber_chair]}
  - {arrangement: reception_by_door, objects: [guest_chair, coat_rack]}
  zones:
  - {name: chairs, location: barber chairs facing the mirrors}
  - {name: waiting, location: chairs near the entrance}
