# Contact properties of the materials objects are made of (hsm simulate, export-mjcf/urdf/usd).
# friction: Coulomb sliding coefficient against a typical household surface (dry);
# restitution: coefficient of restitution (0: no bounce).
# An object's material: its asset's style `material` when it names one here, else the material of its first
# role listed in `role_materials`, else `default`.
materials:
  wood:    {friction: 0.5,  restitution: 0.2}
  metal:   {friction: 0.4,  restitution: 0.3}
  fabric:  {friction: 0.8,  restitution: 0.05}
  plastic: {friction: 0.45, restitution: 0.35}
  ceramic: {friction: 0.5,  restitution: 0.25}
  glass:   {friction: 0.4,  restitution: 0.25}
  stone:   {friction: 0.6,  restitution: 0.15}
  paper:   {friction: 0.55, restitution: 0.05}
  rubber:  {friction: 0.9,  restitution: 0.5}
  food:    {friction: 0.6,  restitution: 0.05}
role_materials:
  textile: fabric
  floor_covering: fabric
  clothing: fabric
  bed: fabric
  tableware: ceramic
  plumbing: ceramic
  kitchenware: metal
  plant: ceramic
  appliance: metal
  machine: metal
  electronics: plastic
  lighting: metal
  toy: plastic
  office_supply: paper
  food: food
  tool: metal
  exercise: rubber
  medical: plastic
  laboratory: glass
  cleaning: plastic
default: wood
