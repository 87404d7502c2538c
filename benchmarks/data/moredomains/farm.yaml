# A livestock farm robot: it drives between the farmyard, the barn pens, the paddocks, the
# milking parlour, the feed store and two hen houses; it opens and closes the gates between
# pens and fields and leads animals through them, loads feed into its hopper and feeds the
# animals, fills water troughs, cleans teats and milks the cows in the parlour, collects eggs,
# checks the animals' temperature, mucks out pens, sets the ventilation fans of the buildings
# and sends alerts to the farmer's phone.
name: farm
description: A livestock farm robot that drives between pens, paddocks, the milking parlour, the feed store and the hen houses, opens and closes gates, leads cows and sheep, loads and empties its feed hopper, feeds animals, fills troughs, milks cows, collects eggs, checks temperatures, mucks out pens, sets ventilation fans and sends alerts.

types:
  place: {description: somewhere on the farm the robot can drive to}
  area: {parent: place, description: an open yard}
  building: {parent: place, description: a farm building}
  parlour: {parent: building, description: a milking parlour}
  coop: {parent: building, description: a hen house}
  enclosure: {parent: place, description: somewhere animals are kept}
  pen: {parent: enclosure, description: a pen in the barn}
  paddock: {parent: enclosure, description: a fenced field}
  gate: {description: a gate between two places}
  animal: {description: a farm animal}
  cow: {parent: animal, description: a dairy cow}
  sheep: {parent: animal, description: a sheep}
  feed: {description: a kind of animal feed kept in the feed store}
  trough: {description: a water trough}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  inside: {args: [pen, building], description: the pen is inside the building}
  gate_at: {args: [gate, place], description: the robot can reach the gate from the place}
  connects: {args: [gate, place, place], description: the gate leads from the first place to the second}
  gate_open: {args: [gate], description: the gate is open}
  animal_in: {args: [animal, place], description: the animal is in the place}
  stored_in: {args: [feed, building], description: the feed is kept in the building}
  hopper_empty: {description: the robot's feed hopper is empty}
  hopper_holds: {args: [feed], description: the robot's feed hopper holds the feed}
  fed: {args: [animal, feed], description: the animal has been given the feed}
  trough_in: {args: [trough, place], description: the trough stands in the place}
  trough_filled: {args: [trough, int], description: the trough has been filled with that many litres}
  lactating: {args: [cow], description: the cow is giving milk}
  teats_clean: {args: [cow], description: the cow's teats have been cleaned for milking}
  milked: {args: [cow], description: the cow has been milked}
  eggs_collected: {args: [coop], description: the eggs of the hen house have been collected}
  temperature_checked: {args: [animal], description: the animal's temperature has been taken}
  fans_set: {args: [building, text], description: "the ventilation fans of the building are set to that speed (off, low or high)"}
  alert_sent: {args: [text], description: the message has been sent to the farmer's phone}
  soiled: {args: [pen], description: the pen needs mucking out}

capabilities:
  - name: drive_to
    description: Drives to a place on the farm.
    parameters:
      destination: place
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    tags: [navigation]
    invoke: {ros_action: farm/drive_to}
    phrases: ["drive to {destination}", "go to {destination}"]

  - name: open_gate
    description: Opens a gate the robot is next to.
    parameters:
      gate: gate
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "gate_at(gate, at)", not gate_open(gate)]
    effects: [gate_open(gate)]
    tags: [gates]
    invoke: {ros_service: farm/open_gate}
    phrases: ["open {gate}"]

  - name: close_gate
    description: Closes a gate the robot is next to.
    parameters:
      gate: gate
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "gate_at(gate, at)", gate_open(gate)]
    effects: [not gate_open(gate)]
    tags: [gates]
    invoke: {ros_service: farm/close_gate}
    phrases: ["close {gate}", "shut {gate}"]

  - name: lead
    description: Leads an animal from the robot's place through an open gate to the place behind it; the robot goes along.
    parameters:
      animal: animal
      destination: place
      from: {type: place, planning_only: true}
      gate: {type: gate, planning_only: true}
    preconditions: [robot_at(from), "animal_in(animal, from)", "connects(gate, from, destination)", gate_open(gate)]
    effects: ["animal_in(animal, destination)", "not animal_in(animal, from)", robot_at(destination), not robot_at(from)]
    tags: [herding]
    invoke: {ros_action: farm/lead}
    phrases: ["lead {animal} to {destination}", "bring {animal} into {destination}", "herd {animal} to {destination}"]

  - name: load_feed
    description: Fills the empty feed hopper with a feed at the building where it is stored.
    parameters:
      feed: feed
      at: {type: building, planning_only: true}
    preconditions: [robot_at(at), "stored_in(feed, at)", hopper_empty]
    effects: [hopper_holds(feed), not hopper_empty]
    tags: [feeding]
    invoke: {ros_action: farm/load_feed}
    phrases: ["load {feed}", "fill the hopper with {feed}"]

  - name: empty_hopper
    description: Tips out what is left in the feed hopper.
    parameters:
      feed: feed
    preconditions: [hopper_holds(feed)]
    effects: [not hopper_holds(feed), hopper_empty]
    tags: [feeding]
    invoke: {ros_service: farm/empty_hopper}

  - name: feed
    description: Gives an animal at the robot's place a ration of the feed in the hopper.
    parameters:
      animal: animal
      feed: feed
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "animal_in(animal, at)", hopper_holds(feed)]
    effects: ["fed(animal, feed)"]
    tags: [feeding]
    invoke: {ros_action: farm/feed}
    phrases: ["feed {animal} some {feed}", "give {animal} some {feed}", "feed {feed} to {animal}"]

  - name: fill_trough
    description: Fills a water trough at the robot's place with a number of litres.
    parameters:
      trough: trough
      litres: {type: int, min: 10, max: 200, default: 100, description: litres of water}
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "trough_in(trough, at)"]
    effects: ["trough_filled(trough, litres)"]
    tags: [watering]
    invoke: {ros_action: farm/fill_trough}
    phrases: ["fill {trough} with {litres} litres", "top up {trough}"]

  - name: clean_teats
    description: Cleans and disinfects the teats of a cow in the milking parlour; needed before milking.
    parameters:
      cow: cow
      at: {type: parlour, planning_only: true}
    preconditions: [robot_at(at), "animal_in(cow, at)"]
    effects: [teats_clean(cow)]
    tags: [milking]
    invoke: {ros_action: farm/clean_teats}

  - name: milk
    description: Attaches the milking cups to a cow with clean teats in the milking parlour and milks her.
    parameters:
      cow: cow
      at: {type: parlour, planning_only: true}
    preconditions: [robot_at(at), "animal_in(cow, at)", lactating(cow), teats_clean(cow)]
    effects: [milked(cow), not teats_clean(cow)]
    tags: [milking]
    invoke: {ros_action: farm/milk}
    phrases: ["milk {cow}"]

  - name: collect_eggs
    description: Collects the eggs from the nest boxes of the hen house the robot is in.
    parameters:
      coop: coop
    preconditions: [robot_at(coop)]
    effects: [eggs_collected(coop)]
    tags: [poultry]
    invoke: {ros_action: farm/collect_eggs}
    phrases: ["collect the eggs from {coop}", "gather the eggs in {coop}"]

  - name: check_temperature
    description: Takes the temperature of an animal at the robot's place with the infrared thermometer.
    parameters:
      animal: animal
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "animal_in(animal, at)"]
    effects: [temperature_checked(animal)]
    tags: [health]
    invoke: {ros_action: farm/check_temperature}
    phrases: ["check the temperature of {animal}", "take {animal}'s temperature"]

  - name: muck_out
    description: Scrapes the dung and dirty bedding out of a pen the robot is in.
    parameters:
      pen: pen
    preconditions: [robot_at(pen), soiled(pen)]
    effects: [not soiled(pen)]
    tags: [cleaning]
    invoke: {ros_action: farm/muck_out}

  - name: set_fans
    description: Sets the ventilation fans of a building to a speed.
    parameters:
      building: building
      speed: {type: text, choices: ["off", low, high], description: fan speed}
    effects: ["fans_set(building, speed)"]
    tags: [climate]
    invoke: {ros_service: farm/set_fans}
    phrases: ["set the fans in {building} to {speed}", "turn the fans in {building} {speed}"]

  - name: send_alert
    description: Sends a text message to the farmer's phone.
    parameters:
      message: {type: text, description: the message to send}
    effects: [alert_sent(message)]
    tags: [communication]
    invoke: {ros_service: farm/send_alert}
    phrases: ["send an alert saying {message}", "text the farmer {message}"]

world:
  objects:
    yard: {type: area, aliases: [farmyard]}
    barn: {type: building, aliases: [cow shed]}
    feed_store: {type: building, aliases: [feed shed, feed room]}
    milking_parlour: {type: parlour, aliases: [parlour, dairy]}
    coop_1: {type: coop, aliases: [coop, hen house, chicken coop], attributes: {colour: red}}
    coop_2: {type: coop, aliases: [coop, hen house, chicken coop], attributes: {colour: green}}
    pen_1: {type: pen, aliases: [pen, cow pen]}
    pen_2: {type: pen, aliases: [pen, cow pen]}
    pen_3: {type: pen, aliases: [pen, sheep pen]}
    north_paddock: {type: paddock, aliases: [north field]}
    south_paddock: {type: paddock, aliases: [south field]}
    gate_1: {type: gate, aliases: [gate, parlour gate]}
    gate_2: {type: gate, aliases: [gate, parlour gate]}
    gate_3: {type: gate, aliases: [gate, field gate], attributes: {colour: red}}
    gate_4: {type: gate, aliases: [gate, sheep gate]}
    daisy: {type: cow, aliases: [cow], attributes: {breed: Holstein, colour: black and white}}
    bella: {type: cow, aliases: [cow], attributes: {breed: Jersey, colour: brown}}
    rosie: {type: cow, aliases: [cow], attributes: {breed: Holstein, colour: black and white}}
    clover: {type: cow, aliases: [cow], attributes: {breed: Jersey, colour: brown}}
    dolly: {type: sheep, aliases: [ewe], attributes: {colour: white}}
    shaun: {type: sheep, aliases: [ram], attributes: {colour: black}}
    hay: {type: feed, aliases: [bale of hay]}
    silage: {type: feed}
    sheep_nuts: {type: feed, aliases: [pellets, sheep pellets]}
    trough_1: {type: trough, aliases: [trough, water trough]}
    trough_2: {type: trough, aliases: [trough, water trough]}
    trough_3: {type: trough, aliases: [trough, water trough]}
  facts:
    - robot_at(yard)
    - hopper_empty
    - "inside(pen_1, barn)"
    - "inside(pen_2, barn)"
    - "inside(pen_3, barn)"
    - "gate_at(gate_1, pen_1)"
    - "gate_at(gate_1, milking_parlour)"
    - "gate_at(gate_2, pen_2)"
    - "gate_at(gate_2, milking_parlour)"
    - "gate_at(gate_3, pen_1)"
    - "gate_at(gate_3, north_paddock)"
    - "gate_at(gate_4, pen_3)"
    - "gate_at(gate_4, south_paddock)"
    - "connects(gate_1, pen_1, milking_parlour)"
    - "connects(gate_1, milking_parlour, pen_1)"
    - "connects(gate_2, pen_2, milking_parlour)"
    - "connects(gate_2, milking_parlour, pen_2)"
    - "connects(gate_3, pen_1, north_paddock)"
    - "connects(gate_3, north_paddock, pen_1)"
    - "connects(gate_4, pen_3, south_paddock)"
    - "connects(gate_4, south_paddock, pen_3)"
    - gate_open(gate_3)
    - "animal_in(daisy, pen_1)"
    - "animal_in(bella, pen_1)"
    - "animal_in(rosie, pen_2)"
    - "animal_in(clover, pen_2)"
    - "animal_in(dolly, pen_3)"
    - "animal_in(shaun, south_paddock)"
    - lactating(daisy)
    - lactating(bella)
    - lactating(rosie)
    - "stored_in(hay, feed_store)"
    - "stored_in(silage, feed_store)"
    - "stored_in(sheep_nuts, feed_store)"
    - "trough_in(trough_1, pen_1)"
    - "trough_in(trough_2, pen_2)"
    - "trough_in(trough_3, south_paddock)"
    - soiled(pen_2)
    - soiled(pen_3)
