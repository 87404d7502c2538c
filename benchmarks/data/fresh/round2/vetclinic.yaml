# A service robot for a small veterinary clinic. It drives between the waiting room, the exam
# rooms, the kennel ward and the store room; it carries supplies on its tray, feeds and waters
# the animals in the kennels, weighs them on its platform scale, cleans kennels, disinfects
# empty ones with its UV lamp, talks to owners and staff, and writes notices on the whiteboard.
# Its arm must be folded and its UV lamp off before it drives.
name: vetclinic
description: A clinic assistant robot that fetches and puts away supplies, feeds, waters and weighs animals, cleans and disinfects kennels, and talks to owners.

types:
  location: {description: a place in the clinic the robot can drive to}
  room: {parent: location, description: a room of the clinic}
  kennel: {parent: location, description: an animal kennel in the kennel ward}
  supply: {description: a thing the robot can carry on its tray}
  food: {parent: supply, description: a bag or box of animal food}
  animal: {description: a patient of the clinic}
  person: {description: an owner or a member of staff}

predicates:
  robot_at: {args: [location], description: the robot is at the location}
  arm_folded: {description: "the robot's arm is folded against its body, as it must be for driving"}
  uv_lamp_on: {description: the robot's UV disinfection lamp is switched on}
  supply_at: {args: [supply, location], description: the supply is at the location}
  on_tray: {args: [supply], description: the supply is on the robot's tray}
  belongs_in: {args: [supply, location], description: the shelf where the supply is kept is at the location}
  has: {args: [person, supply], description: the person has been handed the supply}
  person_at: {args: [person, location], description: the person is at the location}
  animal_in: {args: [animal, location], description: the animal is in the kennel or room}
  diet: {args: [animal, food], description: the animal eats this food}
  fed: {args: [animal], description: the animal has been fed}
  watered: {args: [animal], description: the animal's water bowl has been refilled}
  weight_recorded: {args: [animal], description: the animal's weight has been measured and written in its chart}
  dirty: {args: [kennel], description: the kennel needs cleaning}
  vacant: {args: [kennel], description: no animal is in the kennel}
  disinfected: {args: [kennel], description: the kennel has been disinfected with UV light}
  told: {args: [person, text], description: the robot has told the person the message}
  board_shows: {args: [text], description: the whiteboard in the waiting room shows the notice}
  waited: {args: [float], description: the robot has waited that many minutes}
  kennel_temperature: {args: [kennel, float], description: the kennel's heater is set to that many degrees Celsius}

constants:
  waiting_room: room

capabilities:
  - name: go_to
    description: Drives the robot to a room or a kennel. The arm must be folded and the UV lamp off.
    parameters:
      destination: location
      speed: {type: float, min: 0.1, max: 1.0, default: 0.5, description: metres per second}
      from: {type: location, planning_only: true}
    preconditions: [robot_at(from), arm_folded, not uv_lamp_on, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [locomotion]
    invoke: {ros_action: vetbot/navigate, interface: nav2_msgs/action/NavigateToPose}
    phrases: ["go to the {destination}", "drive to the {destination}", "head over to the {destination}"]

  - name: fold_arm
    description: Folds the robot's arm against its body, as it must be before driving.
    preconditions: [not arm_folded]
    effects: [arm_folded]
    tags: [arm]
    invoke: {ros_action: vetbot/fold_arm}
    phrases: ["fold your arm", "tuck your arm in", "stow the arm"]

  - name: unfold_arm
    description: Unfolds the robot's arm so it can pick things up, pour, scrub or write.
    preconditions: [arm_folded]
    effects: [not arm_folded]
    tags: [arm]
    invoke: {ros_action: vetbot/unfold_arm}
    phrases: ["unfold your arm", "extend the arm"]

  - name: pick_up
    description: Picks up a supply at the robot's location with the arm and sets it on the tray.
    parameters:
      item: supply
      at: {type: location, planning_only: true}
    preconditions: [robot_at(at), "supply_at(item, at)", not arm_folded]
    effects: [on_tray(item), "not supply_at(item, at)"]
    tags: [manipulation]
    invoke: {ros_action: vetbot/pick}
    phrases: ["pick up the {item}", "fetch the {item}", "load the {item} onto your tray"]

  - name: put_down
    description: Takes a supply off the tray and sets it down where the robot is.
    parameters:
      item: supply
      place: location
    preconditions: [on_tray(item), robot_at(place), not arm_folded]
    effects: ["supply_at(item, place)", not on_tray(item)]
    tags: [manipulation]
    invoke: {ros_action: vetbot/place}
    phrases: ["put the {item} down in the {place}", "leave the {item} in the {place}", "drop off the {item} at the {place}"]

  - name: put_away
    description: Puts a supply from the tray back on the shelf where it is kept, in the store room or its exam room.
    parameters:
      item: supply
      shelf: {type: location, planning_only: true, description: where the supply is kept}
    preconditions: [on_tray(item), "belongs_in(item, shelf)", robot_at(shelf), not arm_folded]
    effects: ["supply_at(item, shelf)", not on_tray(item)]
    tags: [manipulation]
    invoke: {ros_action: vetbot/place}
    phrases: ["put the {item} away", "put away the {item}", "return the {item} to where it belongs"]

  - name: hand_over
    description: Hands a supply from the tray to a person in the same room.
    parameters:
      item: supply
      person: person
      at: {type: location, planning_only: true}
    preconditions: [on_tray(item), robot_at(at), "person_at(person, at)", not arm_folded]
    effects: ["has(person, item)", not on_tray(item)]
    tags: [manipulation, social]
    invoke: {ros_action: vetbot/hand_over}
    phrases: ["give the {item} to {person}", "hand {person} the {item}", "pass the {item} to {person}"]

  - name: feed_animal
    description: Fills an animal's food bowl with its own food, which must be on the tray.
    parameters:
      animal: animal
      food: food
      grams: {type: int, min: 10, max: 1000, default: 100, description: grams of food}
      at: {type: location, planning_only: true}
    preconditions: [robot_at(at), "animal_in(animal, at)", "diet(animal, food)", on_tray(food), not arm_folded]
    effects: [fed(animal)]
    tags: [care]
    invoke: {ros_action: vetbot/feed}
    phrases: ["feed {animal}", "give {animal} {grams} grams of {food}"]

  - name: water_animal
    description: Refills an animal's water bowl with fresh water.
    parameters:
      animal: animal
      at: {type: location, planning_only: true}
    preconditions: [robot_at(at), "animal_in(animal, at)", not arm_folded]
    effects: [watered(animal)]
    tags: [care]
    invoke: {ros_action: vetbot/water}
    phrases: ["water {animal}", "refill the water bowl for {animal}"]

  - name: weigh_animal
    description: Weighs an animal on the robot's platform scale and records its weight in the chart.
    parameters:
      animal: animal
      at: {type: location, planning_only: true}
    preconditions: [robot_at(at), "animal_in(animal, at)"]
    effects: [weight_recorded(animal)]
    tags: [care]
    invoke: {ros_action: vetbot/weigh}
    phrases: ["weigh {animal}", "put {animal} on the scale"]

  - name: clean_kennel
    description: Scrubs out a kennel and changes its bedding.
    parameters:
      kennel: kennel
    preconditions: [robot_at(kennel), not arm_folded]
    effects: [not dirty(kennel)]
    tags: [cleaning]
    invoke: {ros_action: vetbot/clean}
    phrases: ["clean {kennel}", "scrub out {kennel}", "muck out {kennel}"]

  - name: disinfect_kennel
    description: Disinfects an empty, clean kennel with the UV lamp, which must be on.
    parameters:
      kennel: kennel
      minutes: {type: int, min: 1, max: 30, default: 10, description: minutes of exposure}
    preconditions: [robot_at(kennel), uv_lamp_on, vacant(kennel), not dirty(kennel)]
    effects: [disinfected(kennel)]
    tags: [cleaning]
    invoke: {ros_action: vetbot/uv_cycle}
    phrases: ["disinfect {kennel}", "sterilise {kennel}", "run a UV cycle in {kennel}"]

  - name: switch_on_uv_lamp
    description: Switches the robot's UV lamp on. The robot cannot drive while it is on.
    preconditions: [not uv_lamp_on]
    effects: [uv_lamp_on]
    tags: [cleaning]
    invoke: {ros_service: vetbot/uv_lamp_on}
    phrases: ["turn on the UV lamp", "switch the UV lamp on"]

  - name: switch_off_uv_lamp
    description: Switches the robot's UV lamp off.
    preconditions: [uv_lamp_on]
    effects: [not uv_lamp_on]
    tags: [cleaning]
    invoke: {ros_service: vetbot/uv_lamp_off}
    phrases: ["turn off the UV lamp", "switch the UV lamp off"]

  - name: tell
    description: Speaks a message to a person in the same room.
    parameters:
      person: person
      message: {type: text, description: the words to say}
      at: {type: location, planning_only: true}
    preconditions: [robot_at(at), "person_at(person, at)"]
    effects: ["told(person, message)"]
    tags: [speech, social]
    invoke: {ros_service: vetbot/say}
    phrases: ["tell {person} {message}", "let {person} know {message}", "say {message} to {person}"]

  - name: write_on_board
    description: Writes a notice on the whiteboard in the waiting room with the arm.
    parameters:
      message: {type: text, description: the notice to write}
    preconditions: [robot_at(waiting_room), not arm_folded]
    effects: [board_shows(message)]
    tags: [social]
    invoke: {ros_action: vetbot/write_board}
    phrases: ["write {message} on the board", "put up a notice saying {message}"]

  - name: wait
    description: Waits where it is for a number of minutes.
    parameters:
      minutes: {type: float, min: 0, exclusive_min: true, max: 120, description: minutes}
    effects: [waited(minutes)]
    tags: [timing]
    invoke: {ros_action: vetbot/wait}
    phrases: ["wait {minutes} minutes", "hold on for {minutes} minutes"]

  - name: set_kennel_heater
    description: Sets the heater of a kennel to a temperature through the clinic's heating controller.
    parameters:
      kennel: kennel
      celsius: {type: float, min: 15, max: 35, description: degrees Celsius}
    effects: ["kennel_temperature(kennel, celsius)"]
    tags: [environment]
    invoke: {ros_service: vetbot/kennel_heater}
    phrases: ["set {kennel} to {celsius} degrees", "heat {kennel} to {celsius} degrees"]

world:
  objects:
    waiting_room: {type: room, aliases: [waiting area, reception]}
    exam_room_1: {type: room, aliases: [consult room 1]}
    exam_room_2: {type: room, aliases: [consult room 2]}
    store_room: {type: room, aliases: [storeroom, supply room, stock room]}
    kennel_1: {type: kennel, attributes: {size: large}}
    kennel_2: {type: kennel, attributes: {size: large}}
    kennel_3: {type: kennel, attributes: {size: small}}
    kennel_4: {type: kennel, attributes: {size: small}}
    rex: {type: animal, attributes: {kind: dog, breed: labrador, size: large, colour: brown, owner: mr_jones}}
    bella: {type: animal, attributes: {kind: dog, breed: dachshund, size: small, colour: black, owner: mrs_patel}}
    whiskers: {type: animal, attributes: {kind: cat, colour: ginger, owner: ms_okafor}}
    milo: {type: animal, attributes: {kind: cat, colour: grey, owner: mr_jones}}
    mr_jones: {type: person, attributes: {kind: owner}}
    mrs_patel: {type: person, attributes: {kind: owner}}
    ms_okafor: {type: person, attributes: {kind: owner}}
    dr_lee: {type: person, aliases: [doctor lee], attributes: {kind: vet}}
    gauze_pads: {type: supply, aliases: [gauze]}
    red_bandage: {type: supply, aliases: [bandage, vet wrap], attributes: {colour: red}}
    blue_bandage: {type: supply, aliases: [bandage, vet wrap], attributes: {colour: blue}}
    syringe_box: {type: supply, aliases: [syringes, box of syringes]}
    thermometer: {type: supply}
    small_muzzle: {type: supply, aliases: [muzzle], attributes: {size: small}}
    large_muzzle: {type: supply, aliases: [muzzle], attributes: {size: large}}
    e_collar: {type: supply, aliases: [cone, buster collar, e-collar]}
    green_blanket: {type: supply, aliases: [blanket, fleece], attributes: {colour: green}}
    grey_blanket: {type: supply, aliases: [blanket, fleece], attributes: {colour: grey}}
    dog_kibble: {type: food, aliases: [kibble, dog food, dry food]}
    cat_food: {type: food, aliases: [cat food, wet food]}
  facts:
    - robot_at(waiting_room)
    - arm_folded
    - "supply_at(gauze_pads, store_room)"
    - "supply_at(red_bandage, store_room)"
    - "supply_at(blue_bandage, exam_room_1)"
    - "supply_at(syringe_box, store_room)"
    - "supply_at(thermometer, exam_room_2)"
    - "supply_at(small_muzzle, store_room)"
    - "supply_at(large_muzzle, store_room)"
    - "supply_at(e_collar, kennel_3)"
    - "supply_at(green_blanket, store_room)"
    - "supply_at(grey_blanket, kennel_2)"
    - "supply_at(dog_kibble, store_room)"
    - "supply_at(cat_food, store_room)"
    - "belongs_in(gauze_pads, store_room)"
    - "belongs_in(red_bandage, store_room)"
    - "belongs_in(blue_bandage, store_room)"
    - "belongs_in(syringe_box, store_room)"
    - "belongs_in(thermometer, exam_room_1)"
    - "belongs_in(small_muzzle, store_room)"
    - "belongs_in(large_muzzle, store_room)"
    - "belongs_in(e_collar, store_room)"
    - "belongs_in(green_blanket, store_room)"
    - "belongs_in(grey_blanket, store_room)"
    - "belongs_in(dog_kibble, store_room)"
    - "belongs_in(cat_food, store_room)"
    - "person_at(mrs_patel, waiting_room)"
    - "person_at(ms_okafor, waiting_room)"
    - "person_at(mr_jones, exam_room_2)"
    - "person_at(dr_lee, exam_room_1)"
    - "animal_in(rex, kennel_1)"
    - "animal_in(bella, kennel_3)"
    - "animal_in(whiskers, kennel_4)"
    - "animal_in(milo, exam_room_2)"
    - "diet(rex, dog_kibble)"
    - "diet(bella, dog_kibble)"
    - "diet(whiskers, cat_food)"
    - "diet(milo, cat_food)"
    - dirty(kennel_1)
    - dirty(kennel_2)
    - dirty(kennel_4)
    - vacant(kennel_2)
