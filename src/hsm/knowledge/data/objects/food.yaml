# Object types of restaurants, cafés, bars, fast-food places, pizzerias, buffets and commercial kitchens.
# See docs/knowledge.md.
objects:
- name: bar_counter
  kind: floor
  synonyms: [bar top, pub counter, drinks counter, serving bar, wet bar, cocktail bar counter]
  size: {min: [1.5, 1.0, 0.6], typical: [3.0, 1.1, 0.75], max: [8.0, 1.2, 1.0]}
  has_surface: true
  roles: [counter, table_like]
  companions:
  - {category: bar_stool, motif: row}
  - {category: glass}
  - {category: beer_tap}
  parent: counter
  shape: {family: counter_unit, params: {front: slats, footrail: true, top: wood}}
- name: liquor_shelf
  kind: floor
  synonyms: [back bar, back bar shelf, bottle shelf, spirits shelf, liquor shelves, bottle display, bar shelving]
  size: {min: [1.0, 1.2, 0.25], typical: [1.8, 1.6, 0.3], max: [4.0, 2.4, 0.45]}
  against_wall: true
  has_surface: true
  roles: [storage, display_surface]
  shape: {family: rack, params: {frame: panel, back: mirror, levels: 4, items: bottles}}
- name: beer_tap
  kind: small
  synonyms: [beer tower, draught tap, draft tap, tap tower, beer taps, beer dispenser, beer font]
  size: {min: [0.2, 0.35, 0.2], typical: [0.5, 0.5, 0.3], max: [1.0, 0.65, 0.4]}
  surfaces: [bar_counter, role:counter, counter]
  roles: [appliance]
  shape: {family: countertop_appliance, params: {form: beer_tap}}
- name: bar_table
  kind: floor
  synonyms: [high-top table, high top table, pub table, poseur table, bar height table, high table, counter height table]
  size: {min: [0.55, 1.0, 0.55], typical: [0.7, 1.05, 0.7], max: [1.2, 1.1, 1.2]}
  has_surface: true
  roles: [table_like]
  parent: table
  front: none
  companions:
  - {category: bar_stool, motif: surround}
  shape: {family: worktable, params: {base: pedestal, shape: round}}
- name: bistro_table
  kind: floor
  synonyms: [cafe table, café table, small round table, bistro tables, coffee shop table, patio table]
  size: {min: [0.5, 0.7, 0.5], typical: [0.6, 0.74, 0.6], max: [0.8, 0.76, 0.8]}
  has_surface: true
  roles: [table_like]
  parent: table
  front: none
  companions:
  - {category: bistro_chair, motif: surround, count: 2}
  - {category: cup}
  shape: {family: worktable, params: {base: pedestal, shape: round, material: metal}}
- name: bistro_chair
  kind: floor
  synonyms: [cafe chair, café chair, bentwood chair, bistro chairs, cafe chairs]
  size: {min: [0.4, 0.8, 0.45], typical: [0.45, 0.85, 0.5], max: [0.5, 0.95, 0.55]}
  roles: [seat, stackable]
  parent: chair
  shape: {family: seat, params: {base: legs, back: spindles, material: metal, seat_h: 0.46}}
- name: banquet_table
  kind: floor
  synonyms: [buffet table, catering table, skirted table, event table]
  size: {min: [1.2, 0.72, 0.6], typical: [1.8, 0.75, 0.75], max: [2.5, 0.78, 0.9]}
  has_surface: true
  roles: [table_like]
  parent: table
  companions:
  - {category: chafing_dish}
  - {category: plate}
  shape: {family: worktable, params: {base: frame, skirt: true}}
- name: booth
  kind: floor
  synonyms: [restaurant booth, booth seating, booth seat, banquette, diner booth, booth bench]
  size: {min: [1.0, 1.0, 0.55], typical: [1.3, 1.1, 0.65], max: [2.4, 1.3, 0.8]}
  against_wall: true
  roles: [seat]
  parent: sofa
  companions:
  - {category: dining_table, motif: in_front_of}
  shape: {family: row_seating, params: {form: booth, seats: 2}}
- name: host_stand
  kind: floor
  synonyms: [hostess stand, host podium, maitre d stand, reservation desk, greeter stand]
  size: {min: [0.45, 1.0, 0.35], typical: [0.6, 1.15, 0.45], max: [0.9, 1.25, 0.6]}
  has_surface: true
  roles: [table_like]
  shape: {family: podium, params: {form: host}}
- name: menu_board
  kind: wall
  synonyms: [menu, chalk menu board, digital menu board, menu display, price board, specials board]
  size: {min: [0.6, 0.4, 0.02], typical: [1.5, 0.9, 0.03], max: [4.0, 1.5, 0.08]}
  roles: [wall_display, signage]
  wall_height: 1.9
  shape: {family: wall_board, params: {surface: menu}}
- name: buffet_counter
  kind: floor
  parent: counter
  synonyms: [buffet station, buffet line, hot food counter, food station, steam table, carvery, serving counter, buffet bar]
  size: {min: [1.2, 1.2, 0.7], typical: [2.4, 1.35, 0.8], max: [5.0, 1.5, 1.0]}
  roles: [counter]
  shape: {family: counter_unit, params: {front: panel, glass: sneeze, items: pans, top: steel}}
- name: salad_bar
  kind: floor
  synonyms: [salad station, salad counter, salad buffet, cold buffet]
  size: {min: [1.2, 1.2, 0.7], typical: [1.8, 1.35, 0.8], max: [4.0, 1.5, 1.2]}
  roles: [counter]
  shape: {family: counter_unit, params: {front: panel, glass: sneeze, items: salad}}
- name: chafing_dish
  kind: small
  synonyms: [chafer, chafing dishes, food warmer, warming tray, bain-marie]
  size: {min: [0.35, 0.25, 0.3], typical: [0.6, 0.35, 0.4], max: [0.7, 0.45, 0.5]}
  surfaces: [banquet_table, buffet_counter, role:table_like, role:counter]
  roles: [kitchenware, tableware]
  shape: {family: kitchenware, params: {form: chafing_dish}}
- name: drink_dispenser
  kind: small
  synonyms: [beverage dispenser, juice dispenser, drinks dispenser, lemonade dispenser, water dispenser jar]
  size: {min: [0.2, 0.4, 0.2], typical: [0.45, 0.55, 0.3], max: [0.7, 0.75, 0.45]}
  surfaces: [role:counter, banquet_table, role:table_like, counter]
  roles: [appliance, container]
  shape: {family: countertop_appliance, params: {form: drink_dispenser}}
- name: coffee_urn
  kind: small
  synonyms: [coffee dispenser, hot water urn, tea urn, samovar, catering urn, coffee urns]
  size: {min: [0.2, 0.4, 0.2], typical: [0.3, 0.55, 0.3], max: [0.4, 0.75, 0.4]}
  surfaces: [role:counter, banquet_table, role:table_like, counter]
  roles: [appliance, container]
  front: none
  shape: {family: countertop_appliance, params: {form: coffee_urn}}
- name: espresso_machine
  kind: small
  synonyms: [espresso maker, barista machine, cappuccino machine, coffee espresso machine, commercial coffee machine]
  size: {min: [0.3, 0.35, 0.35], typical: [0.6, 0.5, 0.55], max: [1.0, 0.6, 0.65]}
  surfaces: [counter, role:counter, bar_counter]
  roles: [appliance]
  companions:
  - {category: cup}
  shape: {family: countertop_appliance, params: {form: espresso}}
- name: coffee_grinder
  kind: small
  synonyms: [coffee mill, burr grinder, espresso grinder, bean grinder]
  size: {min: [0.12, 0.25, 0.15], typical: [0.18, 0.4, 0.22], max: [0.25, 0.6, 0.35]}
  surfaces: [counter, role:counter, bar_counter]
  roles: [appliance]
  shape: {family: countertop_appliance, params: {form: grinder, color: black}}
- name: soda_fountain
  kind: small
  synonyms: [fountain drink machine, beverage fountain, soda dispenser, soft drink dispenser, fizzy drinks machine, drinks fountain]
  size: {min: [0.4, 0.6, 0.5], typical: [0.6, 0.75, 0.6], max: [1.0, 0.9, 0.75]}
  surfaces: [counter, role:counter]
  roles: [appliance]
  shape: {family: countertop_appliance, params: {form: soda_fountain}}
- name: meat_slicer
  kind: small
  synonyms: [deli slicer, food slicer, bacon slicer, slicer, slicing machine]
  size: {min: [0.4, 0.35, 0.4], typical: [0.55, 0.45, 0.5], max: [0.7, 0.6, 0.65]}
  surfaces: [counter, role:counter, prep_table]
  roles: [appliance, machine]
  shape: {family: countertop_appliance, params: {form: slicer}}
- name: pizza
  kind: small
  synonyms: [pizzas, pizza on a board, whole pizza]
  size: {min: [0.25, 0.02, 0.25], typical: [0.35, 0.03, 0.35], max: [0.5, 0.05, 0.5]}
  surfaces: [role:table_like, role:counter, counter]
  roles: [food]
  front: none
  shape: {family: kitchenware, params: {form: pizza}}
- name: ice_bucket
  kind: small
  synonyms: [champagne bucket, wine bucket, wine cooler bucket, ice pail]
  size: {min: [0.15, 0.2, 0.15], typical: [0.22, 0.35, 0.22], max: [0.3, 0.45, 0.3]}
  surfaces: [role:table_like, bar_counter, role:counter]
  roles: [tableware, container]
  front: none
  shape: {family: kitchenware, params: {form: ice_bucket}}
- name: order_kiosk
  kind: floor
  synonyms: [self-order kiosk, self-service kiosk, ordering kiosk, touchscreen kiosk, self-checkout kiosk, digital kiosk]
  size: {min: [0.45, 1.5, 0.35], typical: [0.6, 1.8, 0.45], max: [0.8, 2.0, 0.6]}
  roles: [electronics, machine]
  shape: {family: kiosk, params: {form: order}}
- name: vending_machine
  kind: floor
  synonyms: [snack machine, drinks machine, soda machine, vending machines, candy machine, snack vending machine, drink vending machine]
  size: {min: [0.7, 1.6, 0.65], typical: [0.95, 1.83, 0.85], max: [1.3, 2.0, 0.95]}
  against_wall: true
  roles: [appliance, machine]
  shape: {family: appliance, params: {rows: ["slot*0.5", "glass*4.5"], side: keypad, items: snacks, color: red}}
- name: pizza_oven
  kind: floor
  synonyms: [brick oven, wood-fired oven, wood fired oven, pizza deck oven, deck oven, stone oven]
  size: {min: [0.9, 1.2, 0.8], typical: [1.3, 1.6, 1.1], max: [2.0, 2.2, 1.8]}
  against_wall: true
  roles: [appliance]
  shape: {family: hearth, params: {form: pizza_oven}}
- name: deep_fryer
  kind: floor
  synonyms: [fryer, deep fat fryer, deep-fat fryer, chip fryer, commercial fryer, frier]
  size: {min: [0.35, 0.9, 0.6], typical: [0.4, 1.15, 0.8], max: [0.8, 1.2, 0.9]}
  against_wall: true
  roles: [appliance]
  shape: {family: appliance, params: {rows: [door, "controls*0.3"], top: fryer, material: metal, base: legs}}
- name: griddle
  kind: floor
  synonyms: [flat top grill, flat-top grill, hotplate, plancha, commercial griddle, teppanyaki grill]
  size: {min: [0.6, 0.85, 0.6], typical: [0.9, 1.0, 0.8], max: [1.5, 1.1, 0.9]}
  against_wall: true
  roles: [appliance]
  shape: {family: appliance, params: {rows: ["door:2", "controls*0.25"], top: griddle, material: metal, base: legs}}
- name: commercial_range
  kind: floor
  synonyms: [restaurant range, commercial stove, commercial cooker, gas range, professional range, range cooker, six-burner range]
  size: {min: [0.6, 0.9, 0.7], typical: [0.9, 1.1, 0.8], max: [1.8, 1.2, 0.95]}
  against_wall: true
  roles: [appliance]
  parent: stove
  companions:
  - {category: pot}
  - {category: frying_pan}
  shape: {family: appliance, params: {rows: ["oven:2*3", controls], top: burners, material: metal, base: legs}}
- name: commercial_fridge
  kind: floor
  synonyms: [commercial refrigerator, reach-in refrigerator, reach-in fridge, restaurant fridge, double door fridge, catering fridge]
  size: {min: [0.7, 1.8, 0.7], typical: [1.3, 2.0, 0.8], max: [2.0, 2.2, 0.9]}
  against_wall: true
  roles: [appliance]
  parent: refrigerator
  shape: {family: appliance, params: {rows: ["door:2"], header: true, material: metal, base: legs}}
- name: prep_table
  kind: floor
  synonyms: [stainless steel table, prep counter, preparation table, steel work table, stainless steel prep table, kitchen work table]
  size: {min: [0.9, 0.85, 0.6], typical: [1.5, 1.0, 0.75], max: [2.4, 1.1, 0.9]}
  against_wall: true
  has_surface: true
  roles: [table_like, kitchenware]
  parent: table
  companions:
  - {category: cutting_board}
  - {category: knife_block}
  shape: {family: worktable, params: {base: frame, top: steel, shelf: true, splash: true, frame_color: chrome}}
- name: commercial_sink
  kind: floor
  parent: sink
  synonyms: [three compartment sink, prep sink, pot sink, utility sink, steel sink, catering sink]
  size: {min: [0.6, 0.9, 0.5], typical: [1.5, 1.2, 0.6], max: [2.5, 1.3, 0.75]}
  against_wall: true
  roles: [plumbing]
  parent: sink
  shape: {family: counter_unit, params: {front: legs, sink: true, top: steel}}
- name: ice_machine
  kind: floor
  synonyms: [ice maker, ice machine, commercial ice maker, ice dispenser]
  size: {min: [0.5, 0.8, 0.6], typical: [0.8, 1.8, 0.75], max: [1.2, 2.0, 0.85]}
  against_wall: true
  roles: [appliance]
  shape: {family: appliance, params: {rows: ["door*2", "vent*1.2"], material: metal, base: legs}}
- name: speed_rack
  kind: floor
  synonyms: [sheet pan rack, bun pan rack, bakery speed rack, tray rack, pan rack trolley, baking rack]
  size: {min: [0.45, 1.2, 0.6], typical: [0.55, 1.75, 0.7], max: [0.7, 1.9, 0.8]}
  roles: [storage, kitchenware]
  shape: {family: rack, params: {frame: posts, levels: 12, items: trays, base: casters, material: metal}}
- name: mop_bucket
  kind: floor
  synonyms: [mop and bucket, janitor bucket, mop bucket with wringer, wringer bucket]
  size: {min: [0.35, 0.8, 0.3], typical: [0.45, 1.2, 0.4], max: [0.6, 1.4, 0.5]}
  roles: [cleaning]
  shape: {family: container, params: {form: mop_bucket}}
- name: barrel
  kind: floor
  synonyms: [cask, wine barrel, oak barrel, wooden barrel, whiskey barrel]
  size: {min: [0.35, 0.5, 0.35], typical: [0.6, 0.9, 0.6], max: [0.8, 1.2, 0.8]}
  roles: [container, decor]
  front: none
  shape: {family: container, params: {form: barrel}}
- name: crate
  kind: floor
  synonyms: [wooden crate, fruit crate, produce crate, wooden box]
  size: {min: [0.3, 0.2, 0.25], typical: [0.5, 0.3, 0.35], max: [1.2, 0.8, 1.0]}
  has_surface: true
  roles: [container, stackable]
  shape: {family: container, params: {form: crate, contents: fruit}}
- name: tall_stool
  kind: floor
  synonyms: [tall stool, drafting stool, lab stool, laboratory stool, work stool, shop stool]
  size: {min: [0.35, 0.6, 0.35], typical: [0.4, 0.7, 0.4], max: [0.5, 0.85, 0.5]}
  roles: [seat]
  parent: stool
  front: none
  shape: {family: stool}
