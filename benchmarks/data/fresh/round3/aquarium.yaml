# A maintenance robot for a public aquarium: a wheeled base on the service walkway above the
# tanks, with a long telescopic arm that ends in a hand net and a dosing nozzle, a water-test
# probe on the arm, a food hopper, a camera and a speaker. It drives between the tank tops, the
# food prep room and the quarantine room, feeds the fish, tests the water, doses treatments,
# moves fish between tanks, switches tank lights, cleans the glass, posts notices for visitors
# on the tanks' display screens and talks to the keepers.
name: aquarium
description: A public aquarium maintenance robot that drives along the service walkway, feeds fish, tests and doses the water, nets and moves fish between tanks, switches tank lights, cleans glass, posts visitor notices and talks to keepers.

types:
  place: {parent: object, description: somewhere on the service walkway the robot can drive to}
  room: {parent: place, description: a back-of-house room}
  tank: {parent: place, description: the top of a tank on the service walkway}
  exhibit_tank: {parent: tank, description: a display tank that visitors see}
  quarantine_tank: {parent: tank, description: a holding tank in the quarantine room}
  fish: {parent: object, description: a fish living in one of the tanks}
  supply: {parent: object, description: something the robot loads in a back room}
  food: {parent: supply, description: fish food kept in the food prep room}
  treatment: {parent: supply, description: a water treatment the robot doses through its nozzle}
  keeper: {parent: object, description: an aquarist on the staff}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  arm_folded: {description: the telescopic arm is folded down onto the base (required for driving)}
  net_empty: {description: there is no fish in the robot's net}
  hopper_empty: {description: the robot's food hopper is empty}
  nozzle_empty: {description: the dosing nozzle's reservoir is empty}
  stored_at: {args: [supply, room], description: the supply is kept in the room}
  food_loaded: {args: [food], description: the food is loaded in the robot's hopper}
  nozzle_filled: {args: [treatment], description: the dosing nozzle is filled with the treatment}
  fish_in: {args: [fish, tank], description: the fish lives in the tank}
  in_net: {args: [fish], description: the fish is in the robot's net}
  sick: {args: [fish], description: the fish shows signs of illness}
  fed: {args: [tank, food], description: the tank has been fed with the food}
  tested: {args: [tank, text], description: "a water reading of that measure (ph, salinity or temperature) has been taken and logged for the tank"}
  dosed: {args: [tank, treatment], description: the treatment has been dosed into the tank}
  light_on: {args: [tank], description: the tank's light is on}
  glass_clean: {args: [tank], description: the tank's front glass is clean}
  photographed: {args: [tank], description: a photo of the tank has been taken}
  notice_posted: {args: [tank, text], description: the notice is shown to visitors on the tank's display screen}
  keeper_at: {args: [keeper, place], description: the keeper is working at the place}
  told: {args: [keeper, text], description: the robot has told the keeper the message}
  announced: {args: [text], description: the message has been announced to visitors over the speaker}
  in_room: {args: [tank, room], description: the tank stands in the room}

capabilities:
  - name: drive_to
    description: Drives the base along the service walkway to a place. The arm must be folded.
    parameters:
      destination: place
      speed: {type: float, min: 0.5, max: 6, default: 3, description: kilometres per hour}
      from: {type: place, planning_only: true, description: where the robot is before it drives}
    preconditions: [robot_at(from), arm_folded, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [locomotion]
    invoke: {ros_action: aquarium/drive_to}
    phrases: ["drive to the {destination}", "go to the {destination}", "move to the {destination}"]

  - name: extend_arm
    description: Unfolds and extends the telescopic arm over the water.
    preconditions: [arm_folded]
    effects: [not arm_folded]
    tags: [arm]
    invoke: {ros_action: aquarium/extend_arm}
    phrases: ["extend the arm", "unfold the arm", "lower the arm"]

  - name: fold_arm
    description: Retracts the telescopic arm and folds it down onto the base for driving.
    preconditions: [not arm_folded]
    effects: [arm_folded]
    tags: [arm]
    invoke: {ros_action: aquarium/fold_arm}
    phrases: ["fold the arm", "retract the arm", "stow the arm"]

  - name: load_food
    description: Loads a food into the hopper in the room where it is kept.
    parameters:
      food: food
      at: {type: room, planning_only: true}
    preconditions: [robot_at(at), "stored_at(food, at)", hopper_empty]
    effects: [food_loaded(food), not hopper_empty]
    tags: [feeding]
    invoke: {ros_action: aquarium/load_food}
    phrases: ["load the {food}", "fill the hopper with {food}"]

  - name: feed_tank
    description: Feeds the fish in a tank with the food in the hopper, dropped through the arm's chute.
    parameters:
      tank: tank
      food: food
      amount: {type: float, min: 1, max: 1000, default: 20, description: grams}
    preconditions: [robot_at(tank), food_loaded(food), not arm_folded]
    effects: ["fed(tank, food)", hopper_empty, not food_loaded(food)]
    tags: [feeding]
    invoke: {ros_action: aquarium/feed}
    phrases: ["feed the {tank}", "feed the {tank} with {food}", "give the {tank} some {food}"]

  - name: test_water
    description: Dips the probe on the arm into a tank and logs a pH, salinity or temperature reading.
    parameters:
      tank: tank
      measure: {type: text, choices: [ph, salinity, temperature], description: what the probe measures}
    preconditions: [robot_at(tank), not arm_folded]
    effects: ["tested(tank, measure)"]
    tags: [water]
    invoke: {ros_action: aquarium/test_water}
    phrases: ["test the {measure} of the {tank}", "check the {measure} in the {tank}", "measure the {measure} of the {tank}"]

  - name: fill_nozzle
    description: Fills the dosing nozzle with a treatment in the room where the treatment is kept.
    parameters:
      treatment: treatment
      at: {type: room, planning_only: true}
    preconditions: [robot_at(at), "stored_at(treatment, at)", nozzle_empty]
    effects: [nozzle_filled(treatment), not nozzle_empty]
    tags: [water]
    invoke: {ros_action: aquarium/fill_nozzle}
    phrases: ["fill the nozzle with {treatment}", "load the {treatment} into the nozzle"]

  - name: dose_tank
    description: Doses the treatment in the nozzle into a tank.
    parameters:
      tank: tank
      treatment: treatment
      amount: {type: float, min: 0.5, max: 500, default: 10, description: millilitres}
    preconditions: [robot_at(tank), nozzle_filled(treatment), not arm_folded]
    effects: ["dosed(tank, treatment)", nozzle_empty, not nozzle_filled(treatment)]
    tags: [water]
    invoke: {ros_action: aquarium/dose}
    phrases: ["dose the {tank} with {treatment}", "add {treatment} to the {tank}"]

  - name: catch_fish
    description: Catches a fish in the net at the end of the arm, in the tank the robot is at.
    parameters:
      fish: fish
      tank: {type: tank, planning_only: true}
    preconditions: [robot_at(tank), "fish_in(fish, tank)", net_empty, not arm_folded]
    effects: [in_net(fish), not net_empty, "not fish_in(fish, tank)"]
    tags: [fish]
    invoke: {ros_action: aquarium/catch_fish}
    phrases: ["catch the {fish}", "scoop up the {fish}"]

  - name: release_fish
    description: Releases the fish in the net into the tank the robot is at.
    parameters:
      fish: fish
      tank: tank
    preconditions: [in_net(fish), robot_at(tank), not arm_folded]
    effects: ["fish_in(fish, tank)", net_empty, not in_net(fish)]
    tags: [fish]
    invoke: {ros_action: aquarium/release_fish}
    phrases: ["release the {fish} into the {tank}", "put the {fish} in the {tank}", "move the {fish} to the {tank}"]

  - name: switch_on_light
    description: Switches on a tank's light from the panel on the tank top.
    parameters:
      tank: tank
    preconditions: [robot_at(tank)]
    effects: [light_on(tank)]
    tags: [lights]
    invoke: {ros_service: aquarium/light_on}
    phrases: ["switch on the light in the {tank}", "turn on the {tank} light"]

  - name: switch_off_light
    description: Switches off a tank's light from the panel on the tank top.
    parameters:
      tank: tank
    preconditions: [robot_at(tank), light_on(tank)]
    effects: [not light_on(tank)]
    tags: [lights]
    invoke: {ros_service: aquarium/light_off}
    phrases: ["switch off the light in the {tank}", "turn off the {tank} light"]

  - name: clean_glass
    description: Scrubs the algae off a tank's front glass with the scraper pad on the arm.
    parameters:
      tank: tank
    preconditions: [robot_at(tank), not arm_folded]
    effects: [glass_clean(tank)]
    tags: [cleaning]
    invoke: {ros_action: aquarium/clean_glass}
    phrases: ["clean the glass of the {tank}", "scrub the {tank} glass"]

  - name: take_photo
    description: Takes a photo of a tank with the camera on the base.
    parameters:
      tank: tank
    preconditions: [robot_at(tank)]
    effects: [photographed(tank)]
    tags: [camera]
    invoke: {ros_service: aquarium/take_photo}
    phrases: ["take a photo of the {tank}", "take a picture of the {tank}"]

  - name: post_notice
    description: Shows a notice for visitors on a tank's display screen.
    parameters:
      tank: tank
      message: {type: text, description: the text of the notice}
    preconditions: [robot_at(tank)]
    effects: ["notice_posted(tank, message)"]
    tags: [visitors]
    invoke: {ros_service: aquarium/post_notice}
    phrases: ["post a notice on the {tank} saying {message}", "put up a notice {message} on the {tank}"]

  - name: tell_keeper
    description: Tells a keeper a message through the speaker, in person where the keeper works.
    parameters:
      keeper: keeper
      message: {type: text, description: what to tell the keeper}
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "keeper_at(keeper, at)"]
    effects: ["told(keeper, message)"]
    tags: [speech]
    invoke: {ros_service: aquarium/tell_keeper}
    phrases: ["tell {keeper} {message}", "let {keeper} know {message}"]

  - name: announce
    description: Announces a message to visitors over the speaker.
    parameters:
      message: {type: text, description: the announcement}
      volume: {type: text, choices: [quiet, normal, loud], default: normal, description: speaker volume}
    effects: [announced(message)]
    tags: [speech, visitors]
    invoke: {ros_service: aquarium/announce}
    phrases: ["announce {message}", "say {message} to the visitors"]

world:
  objects:
    service_bay: {type: room, aliases: [bay, charging bay, home], description: where the robot parks and charges}
    food_prep_room: {type: room, aliases: [prep room, kitchen]}
    quarantine_room: {type: room, aliases: [quarantine]}
    reef_tank: {type: exhibit_tank, aliases: [reef, coral reef tank], attributes: {size: large, water: salt}}
    shark_tank: {type: exhibit_tank, aliases: [shark lagoon], attributes: {size: large, water: salt}}
    seahorse_tank: {type: exhibit_tank, attributes: {size: small, water: salt}}
    jellyfish_tank: {type: exhibit_tank, aliases: [jelly tank], attributes: {size: medium, water: salt}}
    amazon_tank: {type: exhibit_tank, aliases: [river tank, piranha tank], attributes: {size: large, water: fresh}}
    quarantine_tank_1: {type: quarantine_tank, aliases: [q1], attributes: {size: small, water: salt}}
    quarantine_tank_2: {type: quarantine_tank, aliases: [q2], attributes: {size: small, water: salt}}
    clownfish_a: {type: fish, aliases: [clownfish], attributes: {colour: orange, size: small}}
    clownfish_b: {type: fish, aliases: [clownfish], attributes: {colour: orange, size: small}}
    blue_tang: {type: fish, aliases: [tang], attributes: {colour: blue, size: medium}}
    yellow_tang: {type: fish, aliases: [tang], attributes: {colour: yellow, size: medium}}
    zebra_shark: {type: fish, aliases: [shark], attributes: {size: large}}
    bamboo_shark: {type: fish, aliases: [shark], attributes: {size: small}}
    lined_seahorse: {type: fish, aliases: [seahorse], attributes: {size: small}}
    piranha: {type: fish, aliases: [red-bellied piranha], attributes: {colour: red, size: medium}}
    brine_shrimp: {type: food, aliases: [shrimp], attributes: {kind: frozen food}}
    pellets: {type: food, aliases: [fish pellets], attributes: {kind: dry food}}
    squid: {type: food, attributes: {kind: frozen food}}
    nori: {type: food, aliases: [seaweed], attributes: {kind: dry food}}
    copper_treatment: {type: treatment, aliases: [copper]}
    antibiotic: {type: treatment}
    dechlorinator: {type: treatment, aliases: [water conditioner]}
    maya: {type: keeper, description: the quarantine keeper}
    tom: {type: keeper, description: the food prep keeper}
  facts:
    - robot_at(service_bay)
    - arm_folded
    - net_empty
    - hopper_empty
    - nozzle_empty
    - "stored_at(brine_shrimp, food_prep_room)"
    - "stored_at(pellets, food_prep_room)"
    - "stored_at(squid, food_prep_room)"
    - "stored_at(nori, food_prep_room)"
    - "stored_at(copper_treatment, quarantine_room)"
    - "stored_at(antibiotic, quarantine_room)"
    - "stored_at(dechlorinator, quarantine_room)"
    - "fish_in(clownfish_a, reef_tank)"
    - "fish_in(blue_tang, reef_tank)"
    - "fish_in(zebra_shark, shark_tank)"
    - "fish_in(lined_seahorse, seahorse_tank)"
    - "fish_in(piranha, amazon_tank)"
    - "fish_in(clownfish_b, quarantine_tank_1)"
    - "fish_in(yellow_tang, quarantine_tank_2)"
    - "fish_in(bamboo_shark, quarantine_tank_2)"
    - sick(blue_tang)
    - light_on(reef_tank)
    - light_on(shark_tank)
    - light_on(seahorse_tank)
    - light_on(jellyfish_tank)
    - light_on(amazon_tank)
    - light_on(quarantine_tank_1)
    - glass_clean(shark_tank)
    - glass_clean(jellyfish_tank)
    - glass_clean(amazon_tank)
    - "keeper_at(maya, quarantine_room)"
    - "keeper_at(tom, food_prep_room)"
    - "in_room(quarantine_tank_1, quarantine_room)"
    - "in_room(quarantine_tank_2, quarantine_room)"
