# An ice-cream parlour robot: a wheeled base with one arm that fetches cones, cups and the
# milkshake glass, scoops flavours from the tubs of the freezer cabinet (lid open, arm raised to
# reach in), adds toppings, blends shakes, serves customers at their tables, prints receipts at
# the till and talks to the room. It drives only with its arm lowered.
name: icecream
description: An ice-cream parlour robot that scoops flavours from a freezer cabinet into cones and cups, adds toppings, blends milkshakes, serves customers at tables and prints receipts at the till.

types:
  place: {parent: object, description: a spot in the parlour the robot can drive to}
  table: {parent: place, description: a customer table}
  tub: {parent: object, description: a tub of one ice-cream flavour in the freezer cabinet}
  vessel: {parent: object, description: something ice cream is served in}
  cup: {parent: vessel, description: a paper or plastic ice-cream cup}
  cone: {parent: vessel, description: an edible cone}
  glass: {parent: vessel, description: a tall glass for milkshakes}
  topping: {parent: object, description: "a sauce, sprinkle or cream put on top"}
  customer: {parent: object, description: a person being served}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  hand_empty: {description: the robot's gripper holds nothing}
  holding: {args: [vessel], description: the robot holds the vessel in its gripper}
  vessel_at: {args: [vessel, place], description: the vessel stands at the place}
  arm_raised: {description: the robot's arm is raised high enough to reach into the freezer}
  freezer_open: {description: the lid of the freezer cabinet is open}
  in_stock: {args: [tub], description: the tub still has ice cream in it}
  contains: {args: [vessel, tub], description: the vessel has a scoop of the tub's flavour in it}
  topping_at: {args: [topping, place], description: the topping is kept at the place}
  topped: {args: [vessel, topping], description: the topping has been added to the vessel}
  milkshake: {args: [glass, tub], description: the glass holds a blended milkshake of the tub's flavour}
  seated: {args: [customer, table], description: the customer sits at the table}
  served: {args: [vessel, customer], description: the vessel has been handed to the customer}
  receipt_printed: {args: [customer], description: the till has printed the customer's receipt}
  said: {args: [text], description: the robot has said the message out loud}
  freezer_temperature: {args: [int], description: the freezer cabinet is set to this many degrees Celsius}

constants:
  freezer: place
  blender_station: place
  till: place

capabilities:
  - name: go_to
    description: Drives the robot to a place in the parlour. The arm must be lowered while driving.
    parameters:
      place: place
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), not arm_raised, from != place]
    effects: [robot_at(place), not robot_at(from)]
    cost: 2
    tags: [base]
    invoke: {ros_action: parlour/drive_to}
    phrases: ["go to the {place}", "drive to the {place}", "head to the {place}", "roll over to the {place}"]

  - name: open_freezer
    description: Opens the lid of the freezer cabinet. The robot must be at the freezer.
    preconditions: [robot_at(freezer), not freezer_open]
    effects: [freezer_open]
    tags: [freezer]
    invoke: {ros_service: parlour/freezer_lid_open}
    phrases: ["open the freezer", "open the freezer lid", "lift the freezer lid"]

  - name: close_freezer
    description: Closes the lid of the freezer cabinet. The robot must be at the freezer.
    preconditions: [robot_at(freezer), freezer_open]
    effects: [not freezer_open]
    tags: [freezer]
    invoke: {ros_service: parlour/freezer_lid_close}
    phrases: ["close the freezer", "close the freezer lid", "shut the freezer"]

  - name: raise_arm
    description: Raises the robot's arm so it can reach down into the freezer tubs.
    preconditions: [not arm_raised]
    effects: [arm_raised]
    tags: [arm]
    invoke: {ros_action: parlour/arm_up}
    phrases: ["raise your arm", "lift your arm", "put your arm up"]

  - name: lower_arm
    description: Lowers the robot's arm to its driving position.
    preconditions: [arm_raised]
    effects: [not arm_raised]
    tags: [arm]
    invoke: {ros_action: parlour/arm_down}
    phrases: ["lower your arm", "put your arm down", "bring your arm down"]

  - name: grab_vessel
    description: Picks up a cone, cup or glass where the robot is, with an empty gripper.
    parameters:
      vessel: vessel
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "vessel_at(vessel, at)", hand_empty]
    effects: [holding(vessel), not hand_empty, "not vessel_at(vessel, at)"]
    tags: [arm]
    invoke: {ros_action: parlour/grasp}
    phrases: ["grab the {vessel}", "pick up the {vessel}", "fetch the {vessel}"]

  - name: put_down
    description: Sets the held cone, cup or glass down at the robot's place.
    parameters:
      vessel: vessel
      place: place
    preconditions: [holding(vessel), robot_at(place)]
    effects: ["vessel_at(vessel, place)", hand_empty, not holding(vessel)]
    tags: [arm]
    invoke: {ros_action: parlour/release}
    phrases: ["put the {vessel} on the {place}", "set the {vessel} down on the {place}", "leave the {vessel} at the {place}"]

  - name: scoop
    description: Scoops ice cream from a tub into the held cone, cup or glass. The robot must be at the open freezer with its arm raised.
    parameters:
      tub: tub
      vessel: vessel
      scoops: {type: int, min: 1, max: 3, default: 1, description: number of scoops}
    preconditions: [robot_at(freezer), freezer_open, arm_raised, holding(vessel), in_stock(tub)]
    effects: ["contains(vessel, tub)"]
    tags: [serving]
    invoke: {ros_action: parlour/scoop}
    phrases: ["scoop {tub} into the {vessel}", "put a scoop of {tub} in the {vessel}", "fill the {vessel} with {tub}"]

  - name: add_topping
    description: Adds a topping to the held cone, cup or glass where the topping is kept.
    parameters:
      topping: topping
      vessel: vessel
      at: {type: place, planning_only: true}
    preconditions: [holding(vessel), robot_at(at), "topping_at(topping, at)"]
    effects: ["topped(vessel, topping)"]
    tags: [serving]
    invoke: {ros_action: parlour/top}
    phrases: ["top the {vessel} with {topping}", "add {topping} to the {vessel}", "put {topping} on the {vessel}"]

  - name: blend_shake
    description: Blends the ice cream in the held milkshake glass with milk into a milkshake, at the blender station.
    parameters:
      glass: glass
      flavour: tub
      seconds: {type: int, min: 10, max: 90, default: 30, description: blending time in seconds}
    preconditions: [robot_at(blender_station), holding(glass), "contains(glass, flavour)"]
    effects: ["milkshake(glass, flavour)"]
    tags: [serving]
    invoke: {ros_action: parlour/blend}
    phrases: ["make a {flavour} milkshake", "make a {flavour} shake", "blend a {flavour} shake in the {glass}"]

  - name: serve
    description: Hands the held cone, cup or glass to a customer at their table.
    parameters:
      vessel: vessel
      customer: customer
      table: {type: table, planning_only: true}
    preconditions: [holding(vessel), "seated(customer, table)", robot_at(table)]
    effects: ["served(vessel, customer)", hand_empty, not holding(vessel)]
    tags: [serving]
    invoke: {ros_action: parlour/hand_over}
    phrases: ["serve the {vessel} to {customer}", "give {customer} the {vessel}", "hand the {vessel} to {customer}"]

  - name: print_receipt
    description: Prints a customer's receipt at the till.
    parameters:
      customer: customer
    preconditions: [robot_at(till)]
    effects: [receipt_printed(customer)]
    tags: [till]
    invoke: {ros_service: parlour/print_receipt}
    phrases: ["print the receipt for {customer}", "print a receipt for {customer}"]

  - name: say
    description: Says a message out loud through the robot's speaker.
    parameters:
      message: {type: text, description: the words to say}
    effects: [said(message)]
    tags: [speech]
    invoke: {ros_service: parlour/speak}
    phrases: ["say {message}", "announce {message}", "call out {message}"]

  - name: set_freezer_temperature
    description: Sets the freezer cabinet's thermostat, in degrees Celsius. The robot must be at the freezer.
    parameters:
      degrees: {type: int, min: -30, max: -10, description: degrees Celsius}
    preconditions: [robot_at(freezer)]
    effects: [freezer_temperature(degrees)]
    tags: [freezer]
    invoke: {ros_service: parlour/set_thermostat}
    phrases: ["set the freezer to {degrees} degrees", "set the freezer temperature to {degrees}"]

world:
  objects:
    counter: {type: place, aliases: [front counter, cone stand]}
    freezer: {type: place, aliases: [freezer cabinet, cabinet, display freezer]}
    topping_bar: {type: place, aliases: [toppings bar, toppings station]}
    blender_station: {type: place, aliases: [blender, shake station]}
    till: {type: place, aliases: [register, cash register, checkout]}
    table_1: {type: table, attributes: {colour: pink}}
    table_2: {type: table, attributes: {colour: grey}}
    table_3: {type: table, attributes: {colour: white}}
    table_4: {type: table, attributes: {colour: blue}}
    vanilla_tub: {type: tub, aliases: [vanilla], attributes: {flavour: vanilla}}
    chocolate_tub: {type: tub, aliases: [chocolate], attributes: {flavour: chocolate}}
    strawberry_tub: {type: tub, aliases: [strawberry], attributes: {flavour: strawberry, diet: dairy}}
    vegan_strawberry_tub: {type: tub, aliases: [strawberry, vegan strawberry], attributes: {flavour: strawberry, diet: vegan}}
    mint_tub: {type: tub, aliases: [mint, mint choc chip], attributes: {flavour: mint}}
    pistachio_tub: {type: tub, aliases: [pistachio], attributes: {flavour: pistachio}}
    small_cup: {type: cup, attributes: {size: small}}
    medium_cup: {type: cup, attributes: {size: medium}}
    large_cup: {type: cup, attributes: {size: large}}
    takeaway_cup: {type: cup, aliases: [paper cup, to-go cup], attributes: {material: paper}}
    waffle_cone: {type: cone, attributes: {style: waffle, size: large}}
    sugar_cone: {type: cone, attributes: {style: sugar, size: small}}
    shake_glass: {type: glass, aliases: [milkshake glass, tall glass]}
    sprinkles: {type: topping, aliases: [rainbow sprinkles, hundreds and thousands]}
    chocolate_sauce: {type: topping, aliases: [fudge sauce], attributes: {kind: sauce, flavour: chocolate}}
    caramel_sauce: {type: topping, aliases: [caramel], attributes: {kind: sauce, flavour: caramel}}
    crushed_nuts: {type: topping, aliases: [nuts, chopped nuts]}
    whipped_cream: {type: topping, aliases: [cream, squirty cream]}
    maya: {type: customer}
    omar: {type: customer}
    leo: {type: customer, aliases: [kid, little boy]}
    priya: {type: customer}
  facts:
    - robot_at(counter)
    - hand_empty
    - "vessel_at(small_cup, counter)"
    - "vessel_at(medium_cup, counter)"
    - "vessel_at(large_cup, counter)"
    - "vessel_at(waffle_cone, counter)"
    - "vessel_at(sugar_cone, counter)"
    - "vessel_at(takeaway_cup, till)"
    - "vessel_at(shake_glass, blender_station)"
    - in_stock(vanilla_tub)
    - in_stock(chocolate_tub)
    - in_stock(strawberry_tub)
    - in_stock(vegan_strawberry_tub)
    - in_stock(mint_tub)
    - "topping_at(sprinkles, topping_bar)"
    - "topping_at(chocolate_sauce, topping_bar)"
    - "topping_at(caramel_sauce, topping_bar)"
    - "topping_at(crushed_nuts, topping_bar)"
    - "topping_at(whipped_cream, blender_station)"
    - "seated(maya, table_2)"
    - "seated(omar, table_2)"
    - "seated(leo, table_4)"
    - "seated(priya, table_1)"
