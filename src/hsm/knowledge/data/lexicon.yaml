# Words of the built-in knowledge base that are not object or room names: see docs/knowledge.md.
number_words:
  a: 1
  an: 1
  one: 1
  single: 1
  two: 2
  three: 3
  four: 4
  five: 5
  six: 6
  seven: 7
  eight: 8
  nine: 9
  ten: 10
  eleven: 11
  twelve: 12
  thirteen: 13
  fourteen: 14
  fifteen: 15
  sixteen: 16
  seventeen: 17
  eighteen: 18
  nineteen: 19
  twenty: 20
  thirty: 30
  forty: 40
  fifty: 50
  sixty: 60
  seventy: 70
  eighty: 80
  ninety: 90
  hundred: 100
  both: 2
  several: 4
  few: 3
  many: 6
  multiple: 3
  some: 3
  numerous: 8
  dozen: 12
  another: 1
quantifiers: [a, an, another, both, several, few, many, multiple, some, numerous]
  # number words that are articles or vague quantifiers: they give a count, but no numeral ("some shelves")
collectives:
  pair: 2
  couple: 2
  few: 3
  stack: 3
  pile: 3
  row: 3
  set: 4
  bunch: 5
  collection: 5
  line: 3
  group: 3
  cluster: 3
  column: 3
  grid: 4
  bouquet: 1
  handful: 3
  lot: 6
  lots: 6
  variety: 4
  assortment: 4
  selection: 4
  series: 3
  dozen: 12
  trio: 3
collective_motifs:
  stack: stack
  pile: pile
  row: row
  line: row
  column: wall_vertical_column
  grid: grid
  pyramid: pyramid
filled_count: 8
attribute_words:
  size: [small, large, big, tall, short, low, high, long, wide, narrow, tiny, huge, compact, oversized, mini, slim,
    deep, shallow, medium, little, giant]
  shape: [round, square, rectangular, oval, circular, l-shaped, u-shaped, curved, hexagonal, octagonal, triangular,
    cylindrical, corner]
  material: [wooden, wood, oak, walnut, pine, teak, maple, birch, cherry, mahogany, bamboo, metal, steel, iron,
    brass, copper, chrome, aluminum, aluminium, glass, leather, fabric, velvet, linen, cotton, wool, woolen, marble,
    granite, stone, concrete, plastic, wicker, rattan, ceramic, porcelain, upholstered, acrylic, cane, jute, suede,
    tufted, woven, knitted, silk]
  colour: [white, black, grey, gray, brown, red, blue, green, yellow, beige, pink, purple, orange, navy, cream,
    ivory, gold, golden, silver, teal, turquoise, olive, charcoal, tan, mustard, burgundy, maroon, colorful, colourful,
    pastel, dark, light, natural, walnut-colored, striped, patterned, floral, plaid]
  style: [modern, vintage, rustic, minimalist, cozy, industrial, scandinavian, mid-century, contemporary, traditional,
    classic, antique, retro, bohemian, elegant, luxurious, farmhouse, coastal, victorian, art-deco, sleek, simple,
    decorative, ornate, framed, freestanding, free-standing, built-in, wall-mounted, floating, adjustable, folding,
    foldable, reclining, swivel, padded, cushioned, open, glass-front, standing, electric, potted, fluffy, soft,
    plush, leafy, abstract, empty, matching, comfortable, comfy, sturdy, stylish, ergonomic, cute]
  type: [single, double, queen, king, twin, bunk, queen-size, king-size, queen-sized, king-sized, full-size, three-seat,
    two-seat, 3-seat, 2-seat, three-seater, two-seater, sectional, picture, folded, hardcover, paperback, grand,
    upright, baby]
compound_suffixes: [shaped, seat, seater, size, sized, level, tier, tiered, door, drawer, person, shelf, legged,
  top, topped, back, backed, style, styled, panel, piece, arm, armed]
feature_nouns: [compartment, compartments, door, doors, drawer, drawers, leg, legs, level, levels,
  panel, panels, seat, seats, shelf, shelves, tier, tiers]
non_objects_abstract: [design, experience, vibe, vibes, feel, feeling, aesthetic, aesthetics, mood, ambiance, ambience,
  comfort, warmth, charm, character, personality, elegance, luxury, function, balance, harmony, contrast, texture,
  palette, scheme, flow, privacy, relaxation, productivity, fun, entertainment, play, sleep, rest, taste, quality,
  option, options, choice, choices, need, needs, idea, ideas, concept, approach, environment, aura, glow, energy,
  spirit, air, sound, audio, noise, purpose, use, usage, storage space, seating area, vision, inspiration, emphasis,
  hello, hi, hey, thanks, thank, please, okay, "ok", "yes", "no", something, anything, everything, nothing, stuff, thing,
  things, item, items, object, objects, furniture, decoration, decorations, essentials, amenities, equipment,
  supplies, accessories, appliances, fixtures, elements, pieces, piece, detail, details, feature, features, colors,
  colours, shades, tones, hues, materials, finishes, wood, metal, fabric, leather, glass surfaces, plenty, abundance,
  overview, sense of space, openness, cosiness, coziness, minimalism, clutter, order, organization, organisation]
non_objects: [accent, accents, apartment, arc, area, armrest, armrests, arrangement, assortment, atmosphere, back,
  backrest, base, bit, bottom, bright, bunch, busy, calm, ceiling, center, centerpiece, centre, child, children,
  circle, clean, clearance, cluster, cm, coffee, collection, color, colour, column, comfortable, configuration,
  cool, corner, corners, couple, cozy, dedicated, deep, depth, distance, door, doors, doorway, drawers, each, edge,
  end, entire, entrance, family, feel, few, finish, first, floor, flowers, focus, food, foot, footboard, formation,
  frame, front, fruit, functional, gap, good, great, grid, group, guest, guests, handful, handle, handles, head,
  headboard, height, high, home, host, house, inviting, it, kid, kids, kind, knob, knobs, last, layout, left, leg,
  legs, length, level, levels, light, lighting, line, little, long, look, lot, lots, m, main, meter, meters, metre,
  metres, middle, mix, modern, more, most, much, new, next, nice, nook, number, old, one, open, opposite, other,
  pair, part, pattern, people, perfect, person, pile, place, plan, plenty, quiet, quite, range, relaxing, right,
  ring, room, row, rows, same, seat, seats, second, selection, semicircle, sense, separate, series, set, setting,
  settings, shape, shared, shelves, side, sides, simple, size, space, spacious, spot, stack, studio, style, such,
  sunlight, surface, tabletop, tall, tea, teenager, them, theme, third, tidy, tone, top, total, touch, trio, type,
  u-shape, upholstery, user, users, variety, very, view, wall, walls, warm, water, way, well, whole, wide, width,
  window, window sill, windows, wine, x, zone]
group_nouns:
  place setting: setting
  table setting: setting
  setting: setting
  place: seat
  person: seat
  guest: seat
arrangement_phrases:
  # phrases after an object that arrange its copies (grid, row, circle, u_shape, back_to_back, along_walls)
  in rows: grid
  in neat rows: grid
  in straight rows: grid
  in parallel rows: grid
  in a grid: grid
  in a grid pattern: grid
  arranged in rows: grid
  lined up in rows: grid
  in a row: row
  in a line: row
  in a straight line: row
  lined up: row
  in a circle: circle
  in a ring: circle
  in a semicircle: circle
  in a semi-circle: circle
  in a half circle: circle
  in a u: u_shape
  in a u shape: u_shape
  in a u-shape: u_shape
  in a horseshoe: u_shape
  back to back: back_to_back
  along the walls: along_walls
  along all walls: along_walls
  around the walls: along_walls
  lining the walls: along_walls
  against the walls: along_walls
motif_phrases:
  # words of a motif description and the motif program they name, checked in this order
  around: surround
  surround: surround
  surrounded: surround
  encircl: surround
  on each side: on_each_side
  on either side: on_each_side
  on both sides: on_each_side
  flanked: on_each_side
  stack: stack
  pile: pile
  heap: pile
  row: row
  line: row
  grid: grid
  pyramid: pyramid
  column: wall_vertical_column
  in front of: in_front_of
  facing: face_to_face
  opposite: face_to_face
  next to: next_to
  beside: next_to
  side by side: row
  left of: left_of
  on top of: on_top
standing_variants:
  # an object type that stands on furniture, and its floor-standing kind, used when the text puts it on the floor
  lamp: floor_lamp
  table_lamp: floor_lamp
  potted_plant: plant
host_variants:
  # a floor object type and its kind that stands on furniture, used when the text gives furniture the object
  sink: vessel_sink
wall_variants:
  # an object type and its wall-mounted kind, used when the text puts it on a wall
  bookshelf: wall_shelf
  shelving_unit: wall_shelf
  cabinet: wall_cabinet
  lamp: sconce
  table_lamp: sconce
  floor_lamp: sconce
  monitor: tv
default_room_type: living room
size_scales:
  small: [0.8, 0.85, 0.8]
  tiny: [0.6, 0.7, 0.6]
  compact: [0.8, 0.9, 0.8]
  mini: [0.6, 0.7, 0.6]
  little: [0.8, 0.85, 0.8]
  large: [1.25, 1.05, 1.2]
  big: [1.25, 1.05, 1.2]
  huge: [1.5, 1.1, 1.4]
  spacious: [1.25, 1.0, 1.25]
  grand: [1.3, 1.1, 1.3]
  oversized: [1.4, 1.05, 1.3]
  tall: [1.0, 1.3, 1.0]
  short: [1.0, 0.75, 1.0]
  low: [1.0, 0.7, 1.0]
  long: [1.4, 1.0, 1.0]
  wide: [1.3, 1.0, 1.0]
  narrow: [0.75, 1.0, 0.85]
  slim: [0.85, 1.0, 0.8]
people_nouns: [people, person, persons, pupil, pupils, student, students, child, children, kid, kids, guest, guests,
  diner, diners, seat, seats, seater, employee, employees, worker, workers, attendee, attendees, participant,
  participants, customer, customers, patient, patients, user, users, learner, learners, member, members,
  player, players, visitor, visitors, staff, colleague, colleagues, occupant, occupants, resident, residents]
roles:
- {name: seat, description: "something people sit on"}
- {name: table_like, description: "a table or desk people sit or work at"}
- {name: storage, description: "furniture that stores things (cabinets, shelves, racks)"}
- {name: container, description: "holds other objects (trays, boxes, bowls, baskets)"}
- {name: stackable, description: "copies can be stacked on each other"}
- {name: appliance, description: "an electric household or commercial appliance"}
- {name: electronics, description: "an electronic device"}
- {name: decor, description: "decoration"}
- {name: lighting, description: "a light source"}
- {name: bed, description: "something to sleep on"}
- {name: floor_covering, description: "a flat covering others may stand on"}
- {name: plant, description: "a living plant"}
- {name: plumbing, description: "a fixture connected to water"}
- {name: textile, description: "soft goods (towels, pillows, blankets, curtains)"}
- {name: toy, description: "a toy or game"}
- {name: exercise, description: "exercise equipment"}
- {name: tableware, description: "plates, cups, cutlery"}
- {name: wall_display, description: "something hung on a wall to be looked at"}
- {name: display_surface, description: "a surface to show goods on (shop tables, display cases)"}
- {name: machine, description: "a machine or large tool on a stand"}
- {name: instrument, description: "a musical instrument"}
- {name: office_supply, description: "small office items"}
- {name: kitchenware, description: "cookware and kitchen utensils"}
- {name: medical, description: "medical equipment"}
- {name: counter, description: "a service or sales counter"}
- {name: laboratory, description: "laboratory equipment and glassware"}
- {name: safety, description: "safety equipment (extinguishers, first-aid kits, exit signs, detectors)"}
- {name: signage, description: "a sign, board or chart that shows information"}
- {name: food, description: "food on display or on a plate"}
- {name: clothing, description: "garments, shoes, bags and other things people wear or carry"}
- {name: tool, description: "a hand tool, tool storage or workshop equipment"}
- {name: pet, description: "pet furniture and supplies"}
- {name: baby, description: "nursery and baby equipment"}
- {name: cleaning, description: "cleaning and laundry equipment"}
- {name: mobility, description: "something on wheels that moves people or goods (wheelchairs, carts, trolleys)"}
- {name: game, description: "a game table or machine"}
- {name: retail_fixture, description: "shop fittings that hold or show goods (gondolas, racks, display cases)"}
- {name: piled, description: "several copies lie in a stack unless the text says otherwise (books, plates, towels)"}
- {name: place_setting, description: "laid at each seat of a table, one per seat (plates, glasses)"}
on_furniture_words: [table, desk, tabletop, small, mini, bedside, nightstand, tiny]
  # words that put a lamp or a plant (a standing variant) on furniture: "a table lamp", "a small plant"
abstract_suffixes: [tion, sion, ness, ity, ment, ance, ence, ism, ship, hood, ology, ency, acy, ure, ics, dom, ility]
  # endings of abstract nouns ("functionality"): an unknown noun with one is no object ...
concrete_words: [apparatus, dispenser, fixture, furniture, ironing, partition, pottery, station, terrarium, ventilation]
  # ... unless it is one of these or a name of the knowledge base ("cushion", "sculpture")
wall_height: 1.55  # m, centre of a wall object whose type gives no wall_height (eye level)
default_density: 550.0  # kg/m3 of the solid parts of wooden furniture
role_densities:
  # kg/m3 of a type that gives no density, by the first of its roles listed here
  textile: 90.0
  floor_covering: 90.0
  plant: 350.0
  tableware: 1500.0
  lighting: 400.0
  electronics: 500.0
  appliance: 500.0
  wall_display: 600.0
part_nouns: [backboard, headboard, footboard, headrest, armrest, backrest, shade, lampshade, drawer, leg, door, shelf,
  cushion, seat, base, top, tabletop, frame, handle, knob, pull, caster, castor, wheel, hutch, trundle, canopy, canopies,
  skirt, plinth, panel, tier, compartment, upholstery, finish, feet, mattress]
  # parts of furniture: "a bed with a padded backboard", "a lamp with a linen shade", "a sofa with deep cushions" are
  # attributes of their host, never objects (a part noun that also names an object, "cushion", "mattress", is a part
  # only when it has no place of its own: "a stool with a cushion on it" is a cushion)
container_nouns: [setup, set, station, display, corner, area, collection, nook, zone, stand]
  # nouns that stand for what they hold: "a DJ setup" is its contents (below); "a beanbag area" is bean bags;
  # "an aquarium stand" is a stand with an aquarium on it; a container the text fills itself ("a reading corner
  # with an armchair") adds nothing; one the knowledge base cannot fill is an approximate object, reported
container_hosts: {display: display_table, stand: stand}
  # the furniture a container of small things is ("a hat display": a display table with hats on it)
contents:
  # what a container phrase holds, keyed by its modifier: [count] object type, the host first
  dj: [dj_table, 2 record_player, dj_mixer, 2 speaker]
  podcast: [table, 2 microphone, 2 headphones, 2 chair]
  podcasting: [table, 2 microphone, 2 headphones, 2 chair]
  recording: [desk, microphone, headphones, 2 speaker, office_chair]
  gaming: [desk, monitor, keyboard, mouse, headphones, gaming_chair]
  video conferencing: [tv, conference_phone]
  video conference: [tv, conference_phone]
  coffee: [coffee_maker, 2 mug]
  tea: [teapot, 4 cup]
  dinner: [4 plate, 4 glass]
  bistro: [bistro_table, 2 bistro_chair]
  patio: [table, 4 chair]
  reading: [armchair, floor_lamp, side_table]
  play: [play_mat, 3 toy]
  seating: [sofa, 2 armchair, coffee_table]
  lounge: [sofa, 2 armchair, coffee_table]
  work: [desk, office_chair]
  study: [desk, chair, desk_lamp]
  home office: [desk, office_chair]
  homework: [desk, chair, desk_lamp]
  dining: [dining_table, 4 chair]
  breakfast: [table, 2 chair]
  music: [music_stand, chair]
  sound: [amplifier, 2 speaker]
  stereo: [2 speaker, amplifier]
  hifi: [2 speaker, amplifier, record_player]
  pizza: [pizza_oven, prep_table]
  drinks: [bar_cart, 4 glass]
  cocktail: [bar_cart, 4 glass]
  juice: [blender, 4 glass]
  changing: [changing_table, diaper_pail]
  nursing: [rocking_chair, side_table]
  makeup: [dressing_table, mirror, stool]
  vanity: [dressing_table, mirror, stool]
  exercise: [yoga_mat, dumbbell_rack]
  workout: [yoga_mat, dumbbell_rack]
  craft: [table, 2 storage_bin]
  art: [easel, table]
  sewing: [sewing_table, sewing_machine, chair]
  computer: [desk, monitor, keyboard, mouse, office_chair]
  charging: [table, 2 tablet]
  printing: [printer, paper_shredder]
  printer: [printer]
  kids: [play_mat, 3 toy]
  toy: [toy_chest, 3 toy]
room_head_nouns: [shop, store, studio, workshop, hall, lab, laboratory, office, salon, parlour, parlor, boutique,
  clinic, gallery, centre, center, restaurant, lounge, suite, showroom, taproom, brewery, bakery, pharmacy, surgery,
  foyer, lobby, reception, dojo, arcade, cafe, cafeteria, canteen, diner, bistro, pub, tavern, chapel, church, museum,
  ward, dorm, dormitory, classroom, nursery, daycare, kitchenette, garage, basement, attic, loft, pantry, closet]
  # the head of a room's own name ("a jewellery shop", "a tattoo studio"): the room, never an object
