# An autonomous telehandler on a building site: it drives between the site office, the
# laydown yard, the fuel depot, the water point, the two entrances and three work zones, lifts
# and sets down pallets and the diesel can with its forks, opens and closes the site gate and
# barrier, fills its water tank and sprays zones to keep the dust down, refuels, starts and
# stops the generators, inspects pallets, structures and gates, and radios the site office.
name: site
description: A construction-site telehandler robot that drives between the site office, the laydown yard, the fuel depot, the water point, the entrances and the work zones, lifts and sets down pallets and fuel cans, opens and closes gates and barriers, sprays water for dust control, refuels, starts and stops generators, inspects assets and radios messages.

types:
  location: {description: somewhere on site the robot can drive to}
  zone: {parent: location, description: a work zone of the building}
  yard_area: {parent: location, description: "a service area: office, laydown yard, fuel depot, entrances"}
  water_point: {parent: location, description: a standpipe where the water tank is filled}
  asset: {description: something on site that stands at a location}
  load: {parent: asset, description: something the forks can lift}
  pallet: {parent: load, description: a pallet of building material}
  fuel_can: {parent: load, description: a diesel can in a lifting frame}
  machine: {parent: asset, description: a piece of site equipment}
  generator: {parent: machine, description: a diesel generator}
  structure: {parent: asset, description: a fixed structure to inspect}
  gate: {parent: asset, description: a site gate that opens and closes}
  barrier: {parent: gate, description: a boom barrier at an entrance}

predicates:
  robot_at: {args: [location], description: the robot is at the location}
  located: {args: [asset, location], description: the asset stands at the location}
  carrying: {args: [load], description: the forks carry the load}
  forks_empty: {description: the forks carry nothing}
  gate_open: {args: [gate], description: the gate or barrier is open}
  tank_full: {description: the robot's water tank is full}
  sprayed: {args: [zone, int], description: the zone was sprayed with water for that many minutes}
  fuel_low: {args: [generator], description: the generator is low on fuel}
  refuelled: {args: [generator, int], description: the generator was refuelled with that many litres}
  running: {args: [generator], description: the generator is running}
  inspected: {args: [asset, text], description: the asset was inspected with the method}
  radioed: {args: [text], description: the robot has radioed the message to the site office}

capabilities:
  - name: drive_to
    description: Drives to a location on site.
    parameters:
      destination: location
      from: {type: location, planning_only: true}
    preconditions: [robot_at(from), from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    tags: [driving]
    invoke: {ros_action: site/drive_to}
    phrases: ["drive to {destination}", "go to {destination}"]

  - name: lift
    description: Lifts a pallet or fuel can at the robot's location with the forks.
    parameters:
      load: load
      at: {type: location, planning_only: true}
    preconditions: [robot_at(at), "located(load, at)", forks_empty]
    effects: [carrying(load), not forks_empty, "not located(load, at)"]
    tags: [handling]
    invoke: {ros_action: site/lift}
    phrases: ["lift the {load}", "pick up the {load}"]

  - name: set_down
    description: Sets the carried load down at the robot's location.
    parameters:
      load: load
      at: {type: location, planning_only: true}
    preconditions: [carrying(load), robot_at(at)]
    effects: ["located(load, at)", forks_empty, not carrying(load)]
    tags: [handling]
    invoke: {ros_action: site/set_down}
    phrases: ["set down the {load}", "put down the {load}", "drop the {load}"]

  - name: open_gate
    description: Opens a gate or barrier at the robot's location.
    parameters:
      gate: gate
      at: {type: location, planning_only: true}
    preconditions: [robot_at(at), "located(gate, at)", not gate_open(gate)]
    effects: [gate_open(gate)]
    tags: [access]
    invoke: {ros_service: site/open_gate}
    phrases: ["open the {gate}"]

  - name: close_gate
    description: Closes a gate or barrier at the robot's location.
    parameters:
      gate: gate
      at: {type: location, planning_only: true}
    preconditions: [robot_at(at), "located(gate, at)", gate_open(gate)]
    effects: [not gate_open(gate)]
    tags: [access]
    invoke: {ros_service: site/close_gate}
    phrases: ["close the {gate}", "shut the {gate}"]

  - name: fill_water_tank
    description: Fills the robot's water tank at a water point.
    parameters:
      at: {type: water_point, planning_only: true}
    preconditions: [robot_at(at), not tank_full]
    effects: [tank_full]
    tags: [dust_control]
    invoke: {ros_service: site/fill_water_tank}

  - name: spray_water
    description: Sprays water over the zone the robot is in for a number of minutes, emptying the tank.
    parameters:
      zone: zone
      minutes: {type: int, min: 1, max: 60, description: spraying time in minutes}
    preconditions: [robot_at(zone), tank_full]
    effects: ["sprayed(zone, minutes)", not tank_full]
    tags: [dust_control]
    invoke: {ros_action: site/spray_water}
    phrases: ["spray {zone} for {minutes} minutes", "water down {zone} for {minutes} minutes"]

  - name: refuel_generator
    description: Refuels a generator at the robot's location from the carried fuel can.
    parameters:
      generator: generator
      litres: {type: int, min: 5, max: 100, default: 20, description: litres of diesel}
      at: {type: location, planning_only: true}
      can: {type: fuel_can, planning_only: true}
    preconditions: [robot_at(at), "located(generator, at)", carrying(can)]
    effects: ["refuelled(generator, litres)", not fuel_low(generator)]
    tags: [power]
    invoke: {ros_action: site/refuel_generator}

  - name: start_generator
    description: Starts a generator at the robot's location; it needs fuel.
    parameters:
      generator: generator
      at: {type: location, planning_only: true}
    preconditions: [robot_at(at), "located(generator, at)", not fuel_low(generator), not running(generator)]
    effects: [running(generator)]
    tags: [power]
    invoke: {ros_service: site/start_generator}
    phrases: ["start {generator}", "switch on {generator}"]

  - name: stop_generator
    description: Stops a running generator at the robot's location.
    parameters:
      generator: generator
      at: {type: location, planning_only: true}
    preconditions: [robot_at(at), "located(generator, at)", running(generator)]
    effects: [not running(generator)]
    tags: [power]
    invoke: {ros_service: site/stop_generator}
    phrases: ["stop {generator}", "switch off {generator}"]

  - name: inspect
    description: Inspects a pallet, structure, gate or machine at the robot's location.
    parameters:
      asset: asset
      method: {type: text, choices: [visual, thermal, load test], default: visual, description: the inspection method}
      at: {type: location, planning_only: true}
    preconditions: [robot_at(at), "located(asset, at)"]
    effects: ["inspected(asset, method)"]
    tags: [inspection]
    invoke: {ros_action: site/inspect}
    phrases: ["inspect the {asset}", "do a {method} inspection of the {asset}"]

  - name: radio
    description: Sends a voice message to the site office over the radio.
    parameters:
      message: {type: text, description: what to say}
    effects: [radioed(message)]
    tags: [communication]
    invoke: {ros_service: site/radio}
    phrases: ["radio {message}", "tell the office {message}"]

world:
  objects:
    site_office: {type: yard_area, aliases: [office, site office, cabin]}
    laydown_area: {type: yard_area, aliases: [laydown yard, laydown area, storage yard]}
    fuel_depot: {type: yard_area, aliases: [fuel depot, diesel store, fuel store]}
    water_point: {type: water_point, aliases: [standpipe, water tap]}
    north_entrance: {type: yard_area, aliases: [north entrance, main entrance]}
    south_entrance: {type: yard_area, aliases: [south entrance, deliveries entrance]}
    zone_a: {type: zone, attributes: {work: foundations}}
    zone_b: {type: zone, attributes: {work: framing}}
    zone_c: {type: zone, attributes: {work: roofing}}
    pallet_1: {type: pallet, aliases: [pallet, brick pallet, bricks], attributes: {material: bricks, colour: red, weight: 1200 kg}}
    pallet_2: {type: pallet, aliases: [pallet, brick pallet, bricks], attributes: {material: bricks, colour: yellow, weight: 1100 kg}}
    pallet_3: {type: pallet, aliases: [pallet, cement, cement bags], attributes: {material: cement, weight: 1000 kg}}
    pallet_4: {type: pallet, aliases: [pallet, timber, lumber], attributes: {material: timber, weight: 800 kg}}
    fuel_can_1: {type: fuel_can, aliases: [jerrycan, fuel can, diesel can]}
    generator_1: {type: generator, aliases: [generator, genset], attributes: {size: small, output: 20 kW}}
    generator_2: {type: generator, aliases: [generator, genset], attributes: {size: large, output: 100 kW}}
    scaffold_1: {type: structure, aliases: [scaffold, scaffolding]}
    tower_crane: {type: structure, aliases: [crane, crane base]}
    north_gate: {type: gate, aliases: [gate, main gate, north gate]}
    south_barrier: {type: barrier, aliases: [gate, barrier, boom barrier, south barrier]}
  facts:
    - robot_at(site_office)
    - forks_empty
    - "located(pallet_1, laydown_area)"
    - "located(pallet_2, laydown_area)"
    - "located(pallet_3, zone_a)"
    - "located(pallet_4, zone_b)"
    - "located(fuel_can_1, fuel_depot)"
    - "located(generator_1, zone_a)"
    - "located(generator_2, zone_c)"
    - "located(scaffold_1, zone_b)"
    - "located(tower_crane, zone_c)"
    - "located(north_gate, north_entrance)"
    - "located(south_barrier, south_entrance)"
    - gate_open(north_gate)
    - running(generator_1)
    - fuel_low(generator_2)
