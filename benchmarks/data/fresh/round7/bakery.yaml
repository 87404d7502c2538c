# An industrial bakery robot: a mobile base with a two-finger gripper on a folding arm, a tray
# rack on its back and a dough scraper. It drives between the mixing room, the proofing cabinet,
# the three ovens, the cooling racks, the icing bench and the shop counter.
name: bakery
description: A mobile bakery robot that weighs and mixes dough, moves trays in and out of the proofer and ovens, sets ovens and timers, slices and bags loaves, ices cakes, labels boxes and talks to bakers and customers.

types:
  place: {parent: object, description: a place in the bakery the robot can drive to}
  station: {parent: place, description: a room or bench where trays can be set down}
  chamber: {parent: place, description: "a cabinet trays go into: the proofer or an oven"}
  oven: {parent: chamber, description: a baking oven}
  tray: {parent: object, description: a baking tray the robot carries on its rack}
  goods: {parent: object, description: a finished product or a box on a bench}
  loaf: {parent: goods, description: a baked loaf of bread}
  cake: {parent: goods, description: a cake to be iced}
  box: {parent: goods, description: a cardboard box for a customer order}
  dough: {parent: object, description: a batch of dough in a mixer}
  ingredient: {parent: object, description: a dry ingredient in a bin}
  person: {parent: object, description: someone in the bakery}
  baker: {parent: person, description: a member of the bakery staff}
  customer: {parent: person, description: a customer in the shop}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  arm_folded: {description: the robot's arm is folded against its base (needed for driving)}
  scraper_clean: {description: the robot's dough scraper is clean}
  beacon_on: {description: the amber warning beacon on the robot's mast is lit}
  tray_at: {args: [tray, station], description: the tray stands at the station}
  on_rack: {args: [tray], description: the tray is on the robot's own tray rack}
  inside: {args: [tray, chamber], description: the tray is inside the proofer or oven}
  goods_at: {args: [goods, station], description: the loaf or cake or box is at the station}
  dough_at: {args: [dough, station], description: the dough batch is in a mixer at the station}
  stored_at: {args: [ingredient, station], description: the ingredient's bin is at the station}
  person_at: {args: [person, place], description: the person is at the place}
  weighed: {args: [ingredient, int], description: that many grams of the ingredient have been weighed out}
  mixed: {args: [dough, int], description: the dough has been mixed for that many minutes}
  oven_temperature: {args: [oven, int], description: "the oven's thermostat is set to this temperature, in degrees Celsius"}
  timer_running: {args: [chamber, int], description: a timer of that many minutes is running for the proofer or oven}
  sliced: {args: [loaf], description: the loaf has been sliced}
  in_bag: {args: [loaf], description: the loaf is packed in a paper bag}
  plain: {args: [cake], description: the cake has no icing yet}
  iced: {args: [cake, text], description: the cake carries the message written in icing}
  label_text: {args: [box, text], description: the box carries a printed label with the text}
  told: {args: [person, text], description: the person has been given the message}

capabilities:
  - name: drive_to
    description: Drives the base to a place. The arm must be folded first.
    parameters:
      destination: place
      speed: {type: float, min: 0.1, max: 1.2, default: 0.6, description: metres per second}
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), arm_folded, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [base]
    invoke: {ros_action: bakery/drive_to}
    phrases: ["go to the {destination}", "drive to the {destination}", "move to the {destination}"]

  - name: fold_arm
    description: Folds the arm against the base so the robot may drive.
    effects: [arm_folded]
    tags: [arm]
    invoke: {ros_action: bakery/fold_arm}
    phrases: ["fold your arm", "tuck your arm in"]

  - name: clean_scraper
    description: Cleans the dough scraper with the built-in brush.
    effects: [scraper_clean, not arm_folded]
    tags: [arm, mixing]
    invoke: {ros_action: bakery/clean_scraper}
    phrases: ["clean the scraper", "clean your dough scraper"]

  - name: switch_beacon_on
    description: Switches on the amber warning beacon on the mast.
    effects: [beacon_on]
    tags: [signal]
    invoke: {ros_service: bakery/beacon_on}
    phrases: ["switch on your beacon", "turn the beacon on"]

  - name: switch_beacon_off
    description: Switches off the amber warning beacon on the mast.
    effects: [not beacon_on]
    tags: [signal]
    invoke: {ros_service: bakery/beacon_off}
    phrases: ["switch off your beacon", "turn the beacon off"]

  - name: weigh_ingredient
    description: Weighs out an amount of an ingredient from its bin on the scale.
    parameters:
      ingredient: ingredient
      grams: {type: int, min: 1, max: 25000, description: grams}
      at: {type: station, planning_only: true}
    preconditions: [robot_at(at), "stored_at(ingredient, at)"]
    effects: ["weighed(ingredient, grams)", not arm_folded]
    tags: [mixing]
    invoke: {ros_action: bakery/weigh}
    phrases: ["weigh {grams} grams of {ingredient}", "weigh out {grams} of the {ingredient}"]

  - name: mix_dough
    description: Runs the mixer on a dough batch for some minutes, working the dough down with the scraper.
    parameters:
      dough: dough
      minutes: {type: int, min: 1, max: 60, description: minutes}
      at: {type: station, planning_only: true}
    preconditions: [robot_at(at), "dough_at(dough, at)", scraper_clean]
    effects: ["mixed(dough, minutes)", not scraper_clean, not arm_folded]
    tags: [mixing]
    invoke: {ros_action: bakery/mix}
    phrases: ["mix the {dough} for {minutes} minutes", "run the mixer on the {dough}"]

  - name: rack_tray
    description: Picks up a tray from a station with the gripper and slides it onto the robot's tray rack.
    parameters:
      tray: tray
      at: {type: station, planning_only: true}
    preconditions: [robot_at(at), "tray_at(tray, at)"]
    effects: [on_rack(tray), "not tray_at(tray, at)", not arm_folded]
    tags: [trays]
    invoke: {ros_action: bakery/rack_tray}
    phrases: ["pick up the {tray}", "load the {tray} onto your rack"]

  - name: unrack_tray
    description: Takes a tray off the robot's rack and sets it down at the station where the robot is.
    parameters:
      tray: tray
      station: station
    preconditions: [on_rack(tray), robot_at(station)]
    effects: ["tray_at(tray, station)", not on_rack(tray), not arm_folded]
    tags: [trays]
    invoke: {ros_action: bakery/unrack_tray}
    phrases: ["put the {tray} on the {station}", "set the {tray} down at the {station}", "unload the {tray}"]

  - name: load_chamber
    description: Slides a tray from the robot's rack into the proofer or an oven.
    parameters:
      tray: tray
      chamber: chamber
    preconditions: [on_rack(tray), robot_at(chamber)]
    effects: ["inside(tray, chamber)", not on_rack(tray), not arm_folded]
    tags: [trays]
    invoke: {ros_action: bakery/load_chamber}
    phrases: ["put the {tray} in the {chamber}", "load the {tray} into the {chamber}"]

  - name: unload_chamber
    description: Pulls a tray out of the proofer or an oven onto the robot's rack.
    parameters:
      tray: tray
      chamber: chamber
    preconditions: ["inside(tray, chamber)", robot_at(chamber)]
    effects: [on_rack(tray), "not inside(tray, chamber)", not arm_folded]
    tags: [trays]
    invoke: {ros_action: bakery/unload_chamber}
    phrases: ["take the {tray} out of the {chamber}", "pull the {tray} out of the {chamber}"]

  - name: set_oven
    description: Sets an oven's thermostat, on the oven's panel.
    parameters:
      oven: oven
      celsius: {type: int, min: 50, max: 300, description: degrees Celsius}
    preconditions: [robot_at(oven)]
    effects: ["oven_temperature(oven, celsius)"]
    tags: [ovens]
    invoke: {ros_action: bakery/set_oven}
    phrases: ["set the {oven} to {celsius} degrees", "preheat the {oven} to {celsius}"]

  - name: start_timer
    description: Starts a countdown timer on the panel of the proofer or an oven.
    parameters:
      chamber: chamber
      minutes: {type: int, min: 1, max: 240, description: minutes}
    preconditions: [robot_at(chamber)]
    effects: ["timer_running(chamber, minutes)"]
    tags: [ovens]
    invoke: {ros_action: bakery/start_timer}
    phrases: ["start a {minutes} minute timer on the {chamber}", "set a timer for {minutes} minutes"]

  - name: slice_loaf
    description: Slices a loaf in the slicer at the station where it lies.
    parameters:
      loaf: loaf
      at: {type: station, planning_only: true}
    preconditions: [robot_at(at), "goods_at(loaf, at)", not in_bag(loaf)]
    effects: [sliced(loaf), not arm_folded]
    tags: [packing]
    invoke: {ros_action: bakery/slice}
    phrases: ["slice the {loaf}", "cut the {loaf} into slices"]

  - name: pack_loaf
    description: Packs a loaf into a paper bag.
    parameters:
      loaf: loaf
      at: {type: station, planning_only: true}
    preconditions: [robot_at(at), "goods_at(loaf, at)"]
    effects: [in_bag(loaf), not arm_folded]
    tags: [packing]
    invoke: {ros_action: bakery/pack_loaf}
    phrases: ["pack the {loaf} in a paper bag", "put the {loaf} in a bag"]

  - name: ice_cake
    description: Pipes a message in icing onto a plain cake at the icing bench.
    parameters:
      cake: cake
      message: {type: text, description: the message to pipe}
      at: {type: station, planning_only: true}
    preconditions: [robot_at(at), "goods_at(cake, at)", plain(cake)]
    effects: ["iced(cake, message)", not plain(cake), not arm_folded]
    tags: [decorating]
    invoke: {ros_action: bakery/ice_cake}
    phrases: ["ice the {cake} with {message}", "pipe {message} on the {cake}"]

  - name: label_box
    description: Prints a label and sticks it on a box.
    parameters:
      box: box
      text: {type: text, description: the text to print on the label}
      at: {type: station, planning_only: true}
    preconditions: [robot_at(at), "goods_at(box, at)"]
    effects: ["label_text(box, text)", not arm_folded]
    tags: [packing]
    invoke: {ros_action: bakery/label_box}
    phrases: ["label the {box} {text}", "stick a label saying {text} on the {box}"]

  - name: tell
    description: Says a message to a baker or a customer, face to face.
    parameters:
      person: person
      message: {type: text, description: the message to say}
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "person_at(person, at)"]
    effects: ["told(person, message)"]
    tags: [speech]
    invoke: {ros_service: bakery/tell}
    phrases: ["tell {person} {message}", "let {person} know {message}"]

world:
  objects:
    mixing_room: {type: station, aliases: [mixer room]}
    proofing_cabinet: {type: chamber, aliases: [proofer, prover]}
    oven_1: {type: oven, attributes: {kind: deck oven}}
    oven_2: {type: oven, attributes: {kind: deck oven}}
    oven_3: {type: oven, attributes: {kind: convection oven}}
    cooling_racks: {type: station, aliases: [cooling rack]}
    icing_bench: {type: station, aliases: [decorating bench]}
    shop_counter: {type: station, aliases: [counter, shop]}
    rye_tray: {type: tray, aliases: [rye tray], attributes: {product: rye bread, size: large}}
    croissant_tray: {type: tray, aliases: [croissant tray], attributes: {product: croissants, size: small}}
    baguette_tray: {type: tray, aliases: [baguette tray], attributes: {product: baguettes, size: large}}
    muffin_tray: {type: tray, aliases: [muffin tray], attributes: {product: muffins, size: small}}
    roll_tray_1: {type: tray, aliases: [roll tray], attributes: {product: rolls, size: large}}
    roll_tray_2: {type: tray, aliases: [roll tray], attributes: {product: rolls, size: large}}
    sourdough_loaf: {type: loaf, aliases: [sourdough], attributes: {kind: sourdough}}
    rye_loaf: {type: loaf, aliases: [rye loaf], attributes: {kind: rye}}
    seeded_loaf: {type: loaf, aliases: [seeded loaf], attributes: {kind: seeded}}
    chocolate_cake: {type: cake, attributes: {flavour: chocolate, size: large, owner: mrs_patel}}
    lemon_cake: {type: cake, attributes: {flavour: lemon, size: small, owner: tom}}
    carrot_cake: {type: cake, attributes: {flavour: carrot, size: medium}}
    pink_box: {type: box, attributes: {colour: pink, size: large}}
    white_box: {type: box, attributes: {colour: white, size: small}}
    rye_dough: {type: dough, aliases: [rye dough]}
    baguette_dough: {type: dough, aliases: [baguette dough]}
    wheat_flour: {type: ingredient, aliases: [flour, white flour, bread flour]}
    rye_flour: {type: ingredient, aliases: [flour, rye flour]}
    sugar: {type: ingredient, aliases: [caster sugar]}
    marco: {type: baker, aliases: [Marco]}
    ana: {type: baker, aliases: [Ana]}
    mrs_patel: {type: customer, aliases: [Mrs Patel, Mrs. Patel]}
    tom: {type: customer, aliases: [Tom]}
  facts:
    - robot_at(mixing_room)
    - "inside(rye_tray, proofing_cabinet)"
    - "inside(croissant_tray, proofing_cabinet)"
    - "inside(roll_tray_1, oven_1)"
    - "inside(roll_tray_2, oven_3)"
    - "tray_at(baguette_tray, mixing_room)"
    - "tray_at(muffin_tray, cooling_racks)"
    - "goods_at(sourdough_loaf, cooling_racks)"
    - "goods_at(rye_loaf, cooling_racks)"
    - "goods_at(seeded_loaf, cooling_racks)"
    - "goods_at(chocolate_cake, icing_bench)"
    - "goods_at(lemon_cake, icing_bench)"
    - "goods_at(carrot_cake, icing_bench)"
    - plain(chocolate_cake)
    - plain(lemon_cake)
    - plain(carrot_cake)
    - "goods_at(pink_box, shop_counter)"
    - "goods_at(white_box, shop_counter)"
    - "dough_at(rye_dough, mixing_room)"
    - "dough_at(baguette_dough, mixing_room)"
    - "stored_at(wheat_flour, mixing_room)"
    - "stored_at(rye_flour, mixing_room)"
    - "stored_at(sugar, mixing_room)"
    - "person_at(marco, mixing_room)"
    - "person_at(ana, icing_bench)"
    - "person_at(mrs_patel, shop_counter)"
    - "person_at(tom, shop_counter)"
