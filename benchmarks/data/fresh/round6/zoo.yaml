# A zoo-keeper robot: a wheeled cart with a feeding arm, a water hose, a gate controller, a
# camera on a mast and a speaker. It drives between the enclosures, the food store, the vet
# room and its service yard; carries food buckets and hay bales; weighs out food; fills
# troughs; sets the reptile house heat lamp; checks and photographs animals; cleans
# enclosures; and speaks to keepers and visitors.
name: zoo
description: A zoo-keeper cart that drives between enclosures and zoo buildings, opens and locks gates, carries and delivers food, fills troughs, sets the heat lamp, checks, photographs and cleans, and speaks.

types:
  location: {description: a place in the zoo the cart can drive to}
  enclosure: {parent: location, description: an animal enclosure behind a gate}
  facility: {parent: location, description: a zoo building or yard that is not an animal enclosure}
  gate: {description: the gate or door of an enclosure}
  food: {description: food the cart carries}
  bucket: {parent: food, description: a food bucket}
  bale: {parent: food, description: a bale of hay}
  trough: {description: a water trough}
  lamp: {description: a heat lamp}
  animal: {description: an animal of the zoo}

predicates:
  robot_at: {args: [location], description: the cart is at the location}
  food_at: {args: [food, location], description: the food stands at the location}
  carrying: {args: [food], description: the cart carries the food}
  arm_folded: {description: the feeding arm is folded against the cart}
  mast_raised: {description: the camera mast is up}
  gate_of: {args: [gate, enclosure], description: the gate leads into the enclosure}
  gate_open: {args: [gate], description: the gate is open}
  gate_locked: {args: [gate], description: the gate is locked}
  dirty: {args: [enclosure], description: the enclosure needs cleaning}
  cleaned: {args: [enclosure], description: the enclosure has been cleaned}
  has_scale: {args: [location], description: there is a food scale at the location}
  portioned: {args: [bucket, float], description: the bucket holds that many kilograms of weighed food}
  trough_in: {args: [trough, enclosure], description: the trough is in the enclosure}
  trough_filled: {args: [trough], description: the trough has been filled with water}
  water_added: {args: [trough, float], description: that many litres of water went into the trough}
  lamp_in: {args: [lamp, enclosure], description: the lamp hangs in the enclosure}
  lamp_temperature: {args: [lamp, float], description: the heat lamp is set to that temperature in degrees Celsius}
  animal_in: {args: [animal, enclosure], description: the animal lives in the enclosure}
  health_checked: {args: [animal], description: a health check report on the animal has been filed}
  photographed: {args: [animal], description: a photo of the animal has been taken and sent to the keepers}
  said: {args: [text], description: the cart has said the message through its speaker}

capabilities:
  - name: drive_to
    description: Drives the cart to a location. The arm must be folded and the camera mast down.
    parameters:
      destination: location
      speed: {type: float, min: 1, max: 8, default: 4, description: km/h}
      from: {type: location, planning_only: true}
    preconditions: [robot_at(from), arm_folded, not mast_raised, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [locomotion]
    phrases: ["drive to the {destination}", "go to the {destination}", "drive to the {destination} at {speed} km/h"]

  - name: fold_arm
    description: Folds the feeding arm against the cart for driving.
    effects: [arm_folded]
    tags: [arm]
    phrases: ["fold the arm", "fold your arm", "tuck the arm in"]

  - name: raise_mast
    description: Raises the camera mast.
    effects: [mast_raised]
    tags: [camera]
    phrases: ["raise the camera mast", "put the mast up"]

  - name: lower_mast
    description: Lowers the camera mast for driving.
    preconditions: [mast_raised]
    effects: [not mast_raised]
    tags: [camera]
    phrases: ["lower the camera mast", "put the mast down"]

  - name: pick_up
    description: Picks up a food bucket or hay bale with the arm and loads it onto the cart.
    parameters:
      food: food
      at: {type: location, planning_only: true}
    preconditions: [robot_at(at), "food_at(food, at)"]
    effects: [carrying(food), "not food_at(food, at)", not arm_folded]
    tags: [arm]
    phrases: ["pick up the {food}", "load the {food}", "grab the {food}"]

  - name: deliver_food
    description: Puts a carried bucket or bale inside an enclosure through its open gate, to feed the animals.
    parameters:
      food: food
      enclosure: enclosure
      gate: {type: gate, planning_only: true}
    preconditions: [carrying(food), robot_at(enclosure), "gate_of(gate, enclosure)", gate_open(gate)]
    effects: ["food_at(food, enclosure)", not carrying(food), not arm_folded]
    tags: [arm, feeding]
    phrases: ["deliver the {food} to the {enclosure}", "put the {food} in the {enclosure}"]

  - name: put_down
    description: Sets a carried bucket or bale down at a zoo building or yard where the cart is.
    parameters:
      food: food
      at: {type: facility, planning_only: true}
    preconditions: [carrying(food), robot_at(at)]
    effects: ["food_at(food, at)", not carrying(food), not arm_folded]
    tags: [arm]
    phrases: ["put down the {food}", "set down the {food}", "unload the {food}"]

  - name: weigh_food
    description: Weighs out a number of kilograms of food into a bucket standing on a scale.
    parameters:
      bucket: bucket
      amount: {type: float, min: 0.5, max: 50, description: kilograms}
      at: {type: location, planning_only: true}
    preconditions: [robot_at(at), has_scale(at), "food_at(bucket, at)"]
    effects: ["portioned(bucket, amount)"]
    tags: [feeding]
    phrases: ["weigh out {amount} kg into the {bucket}", "weigh {amount} kg of food into the {bucket}"]

  - name: open_gate
    description: Opens an unlocked enclosure gate with the gate controller, at the gate.
    parameters:
      gate: gate
      at: {type: enclosure, planning_only: true}
    preconditions: [robot_at(at), "gate_of(gate, at)", not gate_locked(gate)]
    effects: [gate_open(gate)]
    tags: [gates]
    phrases: ["open the {gate}"]

  - name: close_gate
    description: Closes an open enclosure gate.
    parameters:
      gate: gate
      at: {type: enclosure, planning_only: true}
    preconditions: [robot_at(at), "gate_of(gate, at)", gate_open(gate)]
    effects: [not gate_open(gate)]
    tags: [gates]
    phrases: ["close the {gate}", "shut the {gate}"]

  - name: lock_gate
    description: Locks a closed enclosure gate.
    parameters:
      gate: gate
      at: {type: enclosure, planning_only: true}
    preconditions: [robot_at(at), "gate_of(gate, at)", not gate_open(gate)]
    effects: [gate_locked(gate)]
    tags: [gates]
    phrases: ["lock the {gate}"]

  - name: unlock_gate
    description: Unlocks a locked enclosure gate.
    parameters:
      gate: gate
      at: {type: enclosure, planning_only: true}
    preconditions: [robot_at(at), "gate_of(gate, at)", gate_locked(gate)]
    effects: [not gate_locked(gate)]
    tags: [gates]
    phrases: ["unlock the {gate}"]

  - name: clean_enclosure
    description: Cleans an enclosure through its open gate with the hose and the arm's scraper.
    parameters:
      enclosure: enclosure
      gate: {type: gate, planning_only: true}
    preconditions: [robot_at(enclosure), "gate_of(gate, enclosure)", gate_open(gate)]
    effects: [cleaned(enclosure), not dirty(enclosure)]
    cost: 3
    tags: [cleaning]
    phrases: ["clean the {enclosure}", "muck out the {enclosure}"]

  - name: fill_trough
    description: Fills a water trough with the hose.
    parameters:
      trough: trough
      litres: {type: float, min: 5, max: 500, default: 100, description: litres}
      at: {type: enclosure, planning_only: true}
    preconditions: [robot_at(at), "trough_in(trough, at)"]
    effects: [trough_filled(trough), "water_added(trough, litres)"]
    tags: [water]
    phrases: ["fill the {trough}", "fill the {trough} with {litres} litres"]

  - name: set_heat_lamp
    description: Sets a heat lamp to a temperature.
    parameters:
      lamp: lamp
      temperature: {type: float, min: 15, max: 40, description: degrees Celsius}
      at: {type: enclosure, planning_only: true}
    preconditions: [robot_at(at), "lamp_in(lamp, at)"]
    effects: ["lamp_temperature(lamp, temperature)"]
    tags: [climate]
    phrases: ["set the {lamp} to {temperature} degrees"]

  - name: check_animal
    description: Checks an animal's health with the camera and files a health check report.
    parameters:
      animal: animal
      at: {type: enclosure, planning_only: true}
    preconditions: [robot_at(at), "animal_in(animal, at)"]
    effects: [health_checked(animal)]
    tags: [camera]
    phrases: ["check on {animal}", "check the {animal}"]

  - name: photograph_animal
    description: Photographs an animal with the mast camera and sends the photo to the keepers.
    parameters:
      animal: animal
      at: {type: enclosure, planning_only: true}
    preconditions: [robot_at(at), "animal_in(animal, at)", mast_raised]
    effects: [photographed(animal)]
    tags: [camera]
    phrases: ["photograph {animal}", "take a photo of {animal}"]

  - name: say
    description: Says a message through the speaker to visitors or keepers.
    parameters:
      message: {type: text, description: the words to say}
      audience: {type: text, choices: [visitors, keepers], default: visitors, description: who the message is for}
    effects: [said(message)]
    tags: [speech]
    phrases: ["say {message}", "announce {message}", "tell the {audience} {message}"]

world:
  objects:
    service_yard: {type: facility, aliases: [yard, depot], description: where the cart parks and charges}
    food_store: {type: facility, aliases: [store, feed store]}
    vet_room: {type: facility, aliases: [vet, clinic]}
    penguin_pool: {type: enclosure, aliases: [penguin enclosure]}
    giraffe_paddock: {type: enclosure, aliases: [giraffe enclosure]}
    lion_enclosure: {type: enclosure, aliases: [lion den]}
    reptile_house: {type: enclosure, aliases: [vivarium]}
    penguin_gate: gate
    giraffe_gate: gate
    lion_gate: gate
    reptile_door: {type: gate, aliases: [reptile house door]}
    fish_bucket: {type: bucket, aliases: [fish bucket], attributes: {colour: blue, kind: fish, enclosure: penguin_pool}}
    meat_bucket: {type: bucket, aliases: [meat bucket], attributes: {colour: red, kind: meat, enclosure: lion_enclosure}}
    veg_bucket: {type: bucket, aliases: [veg bucket], attributes: {colour: green, kind: vegetables, enclosure: reptile_house}}
    spare_bucket: {type: bucket, aliases: [spare bucket], attributes: {colour: yellow}}
    large_bale: {type: bale, aliases: [hay bale, hay], attributes: {size: large, enclosure: giraffe_paddock}}
    small_bale: {type: bale, aliases: [hay bale, hay], attributes: {size: small, enclosure: giraffe_paddock}}
    giraffe_trough: trough
    lion_trough: trough
    reptile_trough: trough
    heat_lamp: {type: lamp, aliases: [heat lamp]}
    leo: {type: animal, attributes: {kind: lion, sex: male}}
    nala: {type: animal, attributes: {kind: lion, sex: female}}
    zuri: {type: animal, attributes: {kind: giraffe, age: adult, sex: female}}
    jabari: {type: animal, attributes: {kind: giraffe, age: adult, sex: male}}
    kito: {type: animal, attributes: {kind: giraffe, age: calf}}
    penguin_colony: {type: animal, aliases: [penguins, colony], attributes: {kind: penguin}}
    shelly: {type: animal, attributes: {kind: tortoise}}
    iggy: {type: animal, attributes: {kind: iguana}}
  facts:
    - robot_at(service_yard)
    - arm_folded
    - has_scale(food_store)
    - "food_at(fish_bucket, food_store)"
    - "food_at(meat_bucket, food_store)"
    - "food_at(veg_bucket, food_store)"
    - "food_at(large_bale, food_store)"
    - "food_at(small_bale, food_store)"
    - "food_at(spare_bucket, vet_room)"
    - "gate_of(penguin_gate, penguin_pool)"
    - "gate_of(giraffe_gate, giraffe_paddock)"
    - "gate_of(lion_gate, lion_enclosure)"
    - "gate_of(reptile_door, reptile_house)"
    - gate_locked(lion_gate)
    - gate_locked(reptile_door)
    - dirty(penguin_pool)
    - dirty(lion_enclosure)
    - dirty(giraffe_paddock)
    - "trough_in(giraffe_trough, giraffe_paddock)"
    - "trough_in(lion_trough, lion_enclosure)"
    - "trough_in(reptile_trough, reptile_house)"
    - "lamp_in(heat_lamp, reptile_house)"
    - "animal_in(leo, lion_enclosure)"
    - "animal_in(nala, lion_enclosure)"
    - "animal_in(zuri, giraffe_paddock)"
    - "animal_in(jabari, giraffe_paddock)"
    - "animal_in(kito, giraffe_paddock)"
    - "animal_in(penguin_colony, penguin_pool)"
    - "animal_in(shelly, reptile_house)"
    - "animal_in(iggy, reptile_house)"
