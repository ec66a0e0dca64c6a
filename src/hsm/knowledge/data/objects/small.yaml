# Object types of the built-in knowledge base (small): see docs/knowledge.md for the format.
objects:
- name: book
  kind: small
  synonyms: [novel, textbook, hardcover book, paperback]
  size:
    min: [0.105, 0.154, 0.021]
    typical: [0.15, 0.22, 0.03]
    max: [0.21, 0.308, 0.042]
  roles: [stackable]
  shape: {family: book}
- name: plate
  kind: small
  synonyms: [dish, dinner plate, saucer]
  size:
    min: [0.182, 0.014, 0.182]
    typical: [0.26, 0.02, 0.26]
    max: [0.364, 0.028, 0.364]
  roles: [container, stackable, tableware]
  shape: {family: plate}
- name: bowl
  kind: small
  synonyms: [salad bowl, cereal bowl]
  size:
    min: [0.112, 0.049, 0.112]
    typical: [0.16, 0.07, 0.16]
    max: [0.224, 0.098, 0.224]
  roles: [container, stackable, tableware]
  shape: {family: bowl}
- name: fruit_bowl
  kind: small
  synonyms: [fruit bowl, bowl of fruit]
  size:
    min: [0.196, 0.084, 0.196]
    typical: [0.28, 0.12, 0.28]
    max: [0.392, 0.168, 0.392]
  parent: bowl
  shape: {family: fruit_bowl}
- name: cup
  kind: small
  synonyms: [teacup, tea cup, coffee cup]
  size:
    min: [0.056, 0.063, 0.056]
    typical: [0.08, 0.09, 0.08]
    max: [0.112, 0.126, 0.112]
  roles: [container, tableware]
  shape: {family: cup}
- name: mug
  kind: small
  synonyms: [coffee mug]
  size:
    min: [0.063, 0.07, 0.063]
    typical: [0.09, 0.1, 0.09]
    max: [0.126, 0.14, 0.126]
  roles: [container, tableware]
  parent: cup
  shape: {family: mug}
- name: glass
  kind: small
  synonyms: [wine glass, drinking glass, tumbler, water glass]
  size:
    min: [0.049, 0.091, 0.049]
    typical: [0.07, 0.13, 0.07]
    max: [0.098, 0.182, 0.098]
  roles: [tableware]
  parent: cup
  shape: {family: glass}
- name: bottle
  kind: small
  synonyms: [wine bottle, water bottle, soap bottle, shampoo]
  size:
    min: [0.049, 0.196, 0.049]
    typical: [0.07, 0.28, 0.07]
    max: [0.098, 0.392, 0.098]
  shape: {family: bottle}
- name: fork
  kind: small
  size:
    min: [0.017, 0.007, 0.133]
    typical: [0.025, 0.01, 0.19]
    max: [0.035, 0.014, 0.266]
  roles: [tableware]
  parent: utensil
  shape: {family: fork}
- name: knife
  kind: small
  synonyms: [butter knife]
  size:
    min: [0.014, 0.007, 0.154]
    typical: [0.02, 0.01, 0.22]
    max: [0.028, 0.014, 0.308]
  roles: [tableware]
  parent: utensil
  shape: {family: knife}
- name: spoon
  kind: small
  synonyms: [teaspoon]
  size:
    min: [0.025, 0.007, 0.119]
    typical: [0.035, 0.01, 0.17]
    max: [0.049, 0.014, 0.238]
  roles: [tableware]
  parent: utensil
  shape: {family: spoon}
- name: utensil
  kind: small
  synonyms: [cutlery, silverware, utensils]
  size:
    min: [0.021, 0.007, 0.133]
    typical: [0.03, 0.01, 0.19]
    max: [0.042, 0.014, 0.266]
  roles: [tableware]
  shape: {family: utensil}
- name: vase
  kind: small
  synonyms: [flower vase, vase of flowers]
  size:
    min: [0.098, 0.21, 0.098]
    typical: [0.14, 0.3, 0.14]
    max: [0.196, 0.42, 0.196]
  roles: [container, decor]
  shape: {family: vase}
- name: candle
  kind: small
  synonyms: [candles, candlestick, pillar candle, tea light]
  size:
    min: [0.049, 0.105, 0.049]
    typical: [0.07, 0.15, 0.07]
    max: [0.098, 0.21, 0.098]
  roles: [decor]
  shape: {family: candle}
- name: table_lamp
  kind: small
  synonyms: [bedside lamp, reading lamp, night light]
  size:
    min: [0.21, 0.35, 0.21]
    typical: [0.3, 0.5, 0.3]
    max: [0.42, 0.7, 0.42]
  roles: [lighting]
  parent: lamp
  shape: {family: table_lamp}
- name: desk_lamp
  kind: small
  synonyms: [desk lamp, task lamp, study lamp]
  size:
    min: [0.126, 0.294, 0.175]
    typical: [0.18, 0.42, 0.25]
    max: [0.252, 0.588, 0.35]
  roles: [lighting]
  parent: table_lamp
  shape: {family: desk_lamp}
- name: lamp
  kind: small
  size:
    min: [0.21, 0.35, 0.21]
    typical: [0.3, 0.5, 0.3]
    max: [0.42, 0.7, 0.42]
  roles: [lighting]
  prefer: table_lamp
  shape: {family: lamp}
- name: laptop
  kind: small
  synonyms: [notebook computer, macbook]
  size:
    min: [0.238, 0.161, 0.175]
    typical: [0.34, 0.23, 0.25]
    max: [0.476, 0.322, 0.35]
  roles: [electronics]
  shape: {family: laptop}
- name: monitor
  kind: small
  synonyms: [computer monitor, screen, display, computer, desktop computer, computer screen]
  size:
    min: [0.385, 0.294, 0.126]
    typical: [0.55, 0.42, 0.18]
    max: [0.77, 0.588, 0.252]
  roles: [electronics]
  shape: {family: monitor}
- name: keyboard
  kind: small
  synonyms: [computer keyboard]
  size:
    min: [0.308, 0.021, 0.098]
    typical: [0.44, 0.03, 0.14]
    max: [0.616, 0.042, 0.196]
  roles: [electronics]
  shape: {family: keyboard}
- name: mouse
  kind: small
  synonyms: [computer mouse]
  size:
    min: [0.045, 0.025, 0.077]
    typical: [0.065, 0.035, 0.11]
    max: [0.091, 0.049, 0.154]
  roles: [electronics]
  shape: {family: mouse}
- name: phone
  kind: small
  synonyms: [smartphone, cell phone, mobile phone, cellphone]
  size:
    min: [0.052, 0.007, 0.105]
    typical: [0.075, 0.01, 0.15]
    max: [0.105, 0.014, 0.21]
  roles: [electronics]
  shape: {family: phone}
- name: remote
  kind: small
  synonyms: [remote control, tv remote]
  size:
    min: [0.035, 0.014, 0.126]
    typical: [0.05, 0.02, 0.18]
    max: [0.07, 0.028, 0.252]
  roles: [electronics]
  shape: {family: remote}
- name: picture_frame
  kind: small
  synonyms: [picture frame, photo frame, framed photo, photo]
  size:
    min: [0.126, 0.154, 0.042]
    typical: [0.18, 0.22, 0.06]
    max: [0.252, 0.308, 0.084]
  roles: [decor]
  shape: {family: picture_frame}
- name: potted_plant
  kind: small
  synonyms: [small plant, plant pot, small potted plant, pot plant]
  size:
    min: [0.112, 0.196, 0.112]
    typical: [0.16, 0.28, 0.16]
    max: [0.224, 0.392, 0.224]
  roles: [decor, plant]
  shape: {family: potted_plant}
- name: tray
  kind: small
  synonyms: [serving tray, cafeteria tray]
  size:
    min: [0.315, 0.028, 0.224]
    typical: [0.45, 0.04, 0.32]
    max: [0.63, 0.056, 0.448]
  has_surface: true
  roles: [container]
  shape: {family: tray}
- name: towel
  kind: small
  synonyms: [bath towel, hand towel, folded towel]
  size:
    min: [0.21, 0.042, 0.175]
    typical: [0.3, 0.06, 0.25]
    max: [0.42, 0.084, 0.35]
  roles: [stackable, textile]
  shape: {family: towel}
- name: pillow
  kind: small
  synonyms: [cushion, throw pillow]
  size:
    min: [0.35, 0.105, 0.245]
    typical: [0.5, 0.15, 0.35]
    max: [0.7, 0.21, 0.49]
  roles: [textile]
  shape: {family: pillow}
- name: box
  kind: small
  synonyms: [storage box, cardboard box, shoebox, carton]
  size:
    min: [0.21, 0.14, 0.175]
    typical: [0.3, 0.2, 0.25]
    max: [0.42, 0.28, 0.35]
  roles: [container, stackable]
  shape: {family: box}
- name: toy
  kind: small
  synonyms: [toys, plush, stuffed animal, soft toy, plush toy, cuddly toy, stuffed toy]
  size:
    min: [0.105, 0.105, 0.105]
    typical: [0.15, 0.15, 0.15]
    max: [0.21, 0.21, 0.21]
  roles: [stackable, toy]
  shape: {family: toy}
- name: speaker
  kind: small
  synonyms: [loudspeaker, bluetooth speaker]
  size:
    min: [0.105, 0.175, 0.105]
    typical: [0.15, 0.25, 0.15]
    max: [0.21, 0.35, 0.21]
  roles: [electronics]
  shape: {family: speaker}
- name: game_console
  kind: small
  synonyms: [game console, games console, video game console, playstation, xbox]
  size:
    min: [0.21, 0.049, 0.175]
    typical: [0.3, 0.07, 0.25]
    max: [0.42, 0.098, 0.35]
  roles: [electronics]
  shape: {family: game_console}
- name: alarm_clock
  kind: small
  synonyms: [alarm clock]
  size:
    min: [0.084, 0.07, 0.042]
    typical: [0.12, 0.1, 0.06]
    max: [0.168, 0.14, 0.084]
  shape: {family: alarm_clock}
- name: pen_holder
  kind: small
  synonyms: [pen holder, pencil cup, pencil holder, pens]
  size:
    min: [0.056, 0.077, 0.056]
    typical: [0.08, 0.11, 0.08]
    max: [0.112, 0.154, 0.112]
  shape: {family: pen_holder}
- name: kettle
  kind: small
  synonyms: [electric kettle, tea kettle]
  size:
    min: [0.14, 0.175, 0.112]
    typical: [0.2, 0.25, 0.16]
    max: [0.28, 0.35, 0.224]
  roles: [appliance]
  shape: {family: kettle}
- name: cutting_board
  kind: small
  synonyms: [cutting board, chopping board]
  size:
    min: [0.28, 0.014, 0.196]
    typical: [0.4, 0.02, 0.28]
    max: [0.56, 0.028, 0.392]
  shape: {family: cutting_board}
- name: pot
  kind: small
  synonyms: [cooking pot, saucepan, stock pot, stockpot]
  size:
    min: [0.182, 0.112, 0.182]
    typical: [0.26, 0.16, 0.26]
    max: [0.364, 0.224, 0.364]
  roles: [container]
  shape: {family: pot}
- name: jar
  kind: small
  synonyms: [canister, cookie jar, spice jar]
  size:
    min: [0.07, 0.105, 0.07]
    typical: [0.1, 0.15, 0.1]
    max: [0.14, 0.21, 0.14]
  roles: [container]
  shape: {family: jar}
- name: soap_dispenser
  kind: small
  synonyms: [soap dispenser, soap]
  size:
    min: [0.049, 0.126, 0.049]
    typical: [0.07, 0.18, 0.07]
    max: [0.098, 0.252, 0.098]
  shape: {family: soap_dispenser}
- name: toothbrush_holder
  kind: small
  synonyms: [toothbrush holder, toothbrush cup]
  size:
    min: [0.049, 0.084, 0.049]
    typical: [0.07, 0.12, 0.07]
    max: [0.098, 0.168, 0.098]
  shape: {family: toothbrush_holder}
- name: sculpture
  kind: small
  synonyms: [statuette, ornament, decorative object, figure sculpture]
  size:
    min: [0.105, 0.21, 0.105]
    typical: [0.15, 0.3, 0.15]
    max: [0.21, 0.42, 0.21]
  roles: [decor]
  shape: {family: sculpture}
- name: microwave
  kind: small
  synonyms: [microwave oven]
  size:
    min: [0.35, 0.21, 0.266]
    typical: [0.5, 0.3, 0.38]
    max: [0.7, 0.42, 0.532]
  roles: [appliance, electronics]
  shape: {family: microwave}
- name: coffee_maker
  kind: small
  synonyms: [coffee maker, coffee machine, drip coffee maker, filter coffee machine]
  size:
    min: [0.154, 0.245, 0.21]
    typical: [0.22, 0.35, 0.3]
    max: [0.308, 0.49, 0.42]
  roles: [appliance]
  shape: {family: coffee_maker}
- name: toaster
  kind: small
  size:
    min: [0.196, 0.14, 0.126]
    typical: [0.28, 0.2, 0.18]
    max: [0.392, 0.28, 0.252]
  roles: [appliance]
  shape: {family: toaster}
- name: trophy
  kind: small
  synonyms: [award]
  size:
    min: [0.084, 0.175, 0.084]
    typical: [0.12, 0.25, 0.12]
    max: [0.168, 0.35, 0.168]
  shape: {family: decor_piece, params: {form: trophy}}
  roles: [decor]
- name: printer
  kind: small
  size:
    min: [0.315, 0.175, 0.266]
    typical: [0.45, 0.25, 0.38]
    max: [0.63, 0.35, 0.532]
  roles: [electronics, office_supply]
  shape: {family: countertop_appliance, params: {form: printer}}
  synonyms: [inkjet printer, laser printer]
- name: globe
  kind: small
  size:
    min: [0.21, 0.28, 0.21]
    typical: [0.3, 0.4, 0.3]
    max: [0.42, 0.56, 0.42]
  shape: {family: orb, params: {form: globe}}
  synonyms: [desk globe, world globe, terrestrial globe]
  roles: [decor]
- name: coaster
  kind: small
  size:
    min: [0.07, 0.007, 0.07]
    typical: [0.1, 0.01, 0.1]
    max: [0.14, 0.014, 0.14]
  shape: {family: kitchenware, params: {form: coaster}}
  roles: [tableware]
- name: napkin
  kind: small
  synonyms: [napkins, serviette, table napkin, cloth napkin]
  size:
    min: [0.14, 0.007, 0.14]
    typical: [0.2, 0.01, 0.2]
    max: [0.28, 0.014, 0.28]
  shape: {family: soft_goods, params: {form: napkin, color: white}}
  roles: [tableware, textile]
- name: blanket
  kind: small
  synonyms: [throw, throw blanket, quilt]
  size:
    min: [0.42, 0.056, 0.28]
    typical: [0.6, 0.08, 0.4]
    max: [0.84, 0.112, 0.56]
  roles: [textile]
  shape: {family: soft_goods, params: {form: folded}}
- name: headphones
  kind: small
  synonyms: [headset]
  size:
    min: [0.126, 0.14, 0.056]
    typical: [0.18, 0.2, 0.08]
    max: [0.252, 0.28, 0.112]
  shape: {family: device, params: {form: headphones}}
  roles: [electronics]
- name: tablet
  kind: small
  synonyms: [ipad, tablet computer]
  size:
    min: [0.175, 0.007, 0.119]
    typical: [0.25, 0.01, 0.17]
    max: [0.35, 0.014, 0.238]
  shape: {family: device, params: {form: tablet}}
  roles: [electronics]
- name: board_game
  kind: small
  synonyms: [board games]
  size:
    min: [0.28, 0.056, 0.189]
    typical: [0.4, 0.08, 0.27]
    max: [0.56, 0.112, 0.378]
  roles: [toy]
  shape: {family: toy, params: {form: board_game}}
- name: aquarium
  kind: small
  synonyms: [fish tank, fishbowl tank]
  size:
    min: [0.42, 0.28, 0.21]
    typical: [0.6, 0.4, 0.3]
    max: [0.84, 0.56, 0.42]
  shape: {family: container, params: {form: tank}}
  roles: [decor, pet, container]
- name: plate_rack
  kind: small
  synonyms: [dish rack, dish drainer, dish drying rack, plate drainer]
  size:
    min: [0.315, 0.21, 0.175]
    typical: [0.45, 0.3, 0.25]
    max: [0.63, 0.42, 0.35]
  shape: {family: kitchenware, params: {form: dish_rack}}
  roles: [kitchenware]
