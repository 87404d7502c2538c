# A field robot in a small vineyard with an orchard block: it drives along the rows, opens and
# closes the gates of the fenced blocks and the irrigation valves, carries crates, picks fruit
# into them and loads them on the tractor trailer, prunes, fills its spray tank at the shed and
# sprays rows, reads the weather station and messages the vineyard manager.
name: vineyard
description: A vineyard and orchard robot that drives between rows, gates, the shed and the tractor trailer, opens and closes gates and irrigation valves, picks grapes and fruit into crates, loads crates on the trailer, prunes vines and trees, sprays rows, reads the weather station and messages the manager.

types:
  place: {description: somewhere the robot can drive to}
  row: {parent: place, description: a numbered row of vines or trees}
  gate: {parent: place, description: a gate into a fenced block}
  trailer: {parent: place, description: the trailer behind the tractor}
  plant: {description: something that grows in a row}
  vine: {parent: plant, description: a grape vine}
  tree: {parent: plant, description: a fruit tree}
  valve: {description: an irrigation valve at the head of a row}
  crate: {description: a picking crate}
  station: {description: a weather station}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  fenced: {args: [place], description: the place lies inside a fenced block}
  behind: {args: [place, gate], description: the place is reached through the gate}
  closed: {args: [gate], description: the gate is closed}
  grows_in: {args: [plant, row], description: the plant grows in the row}
  valve_in: {args: [valve, row], description: the valve waters the row}
  valve_open: {args: [valve], description: the valve is open and the row is being watered}
  crate_at: {args: [crate, place], description: the crate stands at the place}
  carrying: {args: [crate], description: the robot carries the crate}
  hands_free: {description: the robot carries no crate}
  picked: {args: [plant], description: the ripe fruit of the plant has been picked}
  fruit_in: {args: [plant, crate], description: the fruit of the plant was picked into the crate}
  pruned: {args: [plant, int], description: the plant has been pruned to that many buds per spur}
  tank_holds: {args: [text], description: the spray tank is filled with the product}
  sprayed: {args: [row, text, float], description: the row has been sprayed with that many litres of the product}
  reading_taken: {args: [station, text], description: the robot has read the measurement from the station}
  notified: {args: [text], description: the manager has been sent the message}

constants:
  shed: place

capabilities:
  - name: drive_to
    description: Drives to a place outside the fenced blocks, or out of a block.
    parameters:
      destination: place
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), from != destination, not fenced(destination)]
    effects: [robot_at(destination), not robot_at(from)]
    tags: [locomotion]
    invoke: {ros_action: vineyard/drive_to}
    phrases: ["drive to {destination}", "go to {destination}", "head to {destination}"]

  - name: pass_gate
    description: Drives from an open gate into a place of the fenced block behind it.
    parameters:
      gate: gate
      destination: place
    preconditions: [robot_at(gate), not closed(gate), "behind(destination, gate)"]
    effects: [robot_at(destination), not robot_at(gate)]
    tags: [locomotion]
    invoke: {ros_action: vineyard/pass_gate}

  - name: open_gate
    description: Opens the gate the robot is at.
    parameters:
      gate: gate
    preconditions: [robot_at(gate), closed(gate)]
    effects: [not closed(gate)]
    tags: [access]
    invoke: {ros_action: vineyard/open_gate}
    phrases: ["open the {gate}", "open {gate}"]

  - name: close_gate
    description: Closes the gate the robot is at.
    parameters:
      gate: gate
    preconditions: [robot_at(gate), not closed(gate)]
    effects: [closed(gate)]
    tags: [access]
    invoke: {ros_action: vineyard/close_gate}
    phrases: ["close the {gate}", "close {gate}"]

  - name: open_valve
    description: Opens an irrigation valve of the row the robot is in.
    parameters:
      valve: valve
      at: {type: row, planning_only: true}
    preconditions: [robot_at(at), "valve_in(valve, at)", not valve_open(valve)]
    effects: [valve_open(valve)]
    tags: [irrigation]
    invoke: {ros_action: vineyard/open_valve}
    phrases: ["open the {valve}", "turn on the {valve}"]

  - name: close_valve
    description: Closes an irrigation valve of the row the robot is in.
    parameters:
      valve: valve
      at: {type: row, planning_only: true}
    preconditions: [robot_at(at), "valve_in(valve, at)", valve_open(valve)]
    effects: [not valve_open(valve)]
    tags: [irrigation]
    invoke: {ros_action: vineyard/close_valve}
    phrases: ["close the {valve}", "turn off the {valve}"]

  - name: take_crate
    description: Lifts a crate at the robot's place onto its carrier.
    parameters:
      crate: crate
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "crate_at(crate, at)", hands_free]
    effects: [carrying(crate), not hands_free, "not crate_at(crate, at)"]
    tags: [logistics]
    invoke: {ros_action: vineyard/take_crate}
    phrases: ["take {crate}", "pick up {crate}", "grab {crate}"]

  - name: load_crate
    description: Puts the carried crate on the tractor trailer.
    parameters:
      crate: crate
      trailer: trailer
    preconditions: [carrying(crate), robot_at(trailer)]
    effects: ["crate_at(crate, trailer)", hands_free, not carrying(crate)]
    tags: [logistics]
    invoke: {ros_action: vineyard/load_crate}
    phrases: ["load {crate} onto {trailer}", "put {crate} on {trailer}"]

  - name: pick_fruit
    description: Picks the ripe grapes or fruit of a plant in the robot's row into the carried crate.
    parameters:
      plant: plant
      crate: crate
      at: {type: row, planning_only: true}
    preconditions: [robot_at(at), "grows_in(plant, at)", carrying(crate)]
    effects: [picked(plant), "fruit_in(plant, crate)"]
    tags: [harvest]
    invoke: {ros_action: vineyard/pick_fruit}
    phrases: ["pick the {plant}", "harvest the {plant}", "pick the {plant} into {crate}"]

  - name: prune
    description: Prunes a vine or tree in the robot's row back to a number of buds per spur.
    parameters:
      plant: plant
      buds: {type: int, min: 1, max: 12, default: 2, description: buds left per spur}
      at: {type: row, planning_only: true}
    preconditions: [robot_at(at), "grows_in(plant, at)"]
    effects: ["pruned(plant, buds)"]
    tags: [canopy]
    invoke: {ros_action: vineyard/prune}
    phrases: ["prune the {plant}", "prune the {plant} to {buds} buds"]

  - name: fill_tank
    description: Fills the spray tank with a product at the shed.
    parameters:
      product: {type: text, choices: [sulfur, copper, neem oil], description: the spray product}
    preconditions: [robot_at(shed)]
    effects: [tank_holds(product)]
    tags: [spraying]
    invoke: {ros_action: vineyard/fill_tank}
    phrases: ["fill the tank with {product}", "load the sprayer with {product}"]

  - name: spray
    description: Sprays the row the robot is in with a dose of the product in its tank.
    parameters:
      row: row
      product: {type: text, choices: [sulfur, copper, neem oil], description: the spray product}
      litres: {type: float, min: 0.5, max: 40.0, description: dose in litres}
    preconditions: [robot_at(row), tank_holds(product)]
    effects: ["sprayed(row, product, litres)"]
    tags: [spraying]
    invoke: {ros_action: vineyard/spray}
    phrases: ["spray {row} with {litres} litres of {product}", "spray {litres} litres of {product} on {row}"]

  - name: read_weather
    description: Reads one measurement from a weather station over the radio.
    parameters:
      station: station
      measurement: {type: text, choices: [temperature, wind speed, rainfall, humidity], description: what to read}
    effects: ["reading_taken(station, measurement)"]
    tags: [sensing]
    invoke: {ros_service: vineyard/read_weather}

  - name: notify_manager
    description: Sends a text message to the vineyard manager's phone.
    parameters:
      message: {type: text, description: the message}
    effects: [notified(message)]
    tags: [communication]
    invoke: {ros_service: vineyard/notify_manager}
    phrases: ["tell the manager {message}", "text the manager {message}", "notify the manager that {message}"]

world:
  objects:
    dock: {type: place, aliases: [charger, base, charging station]}
    shed: {type: place, aliases: [tool shed, equipment shed]}
    row_1: {type: row, attributes: {block: south, variety: merlot}}
    row_3: {type: row, attributes: {block: south, variety: chardonnay}}
    row_7: {type: row, attributes: {block: north, variety: pinot noir}}
    row_12: {type: row, attributes: {block: north, variety: riesling}}
    row_20: {type: row, aliases: [orchard, orchard row], attributes: {block: orchard}}
    gate_1: {type: gate, aliases: [north gate, gate], attributes: {side: north}}
    gate_2: {type: gate, aliases: [orchard gate, gate], attributes: {side: east}}
    trailer_1: {type: trailer, aliases: [trailer, tractor trailer, tractor]}
    vine_1: {type: vine, aliases: [merlot, merlot vine], attributes: {variety: merlot, age: old}}
    vine_2: {type: vine, aliases: [chardonnay, chardonnay vine], attributes: {variety: chardonnay}}
    vine_3: {type: vine, aliases: [pinot, pinot noir vine], attributes: {variety: pinot noir, position: start of the row}}
    vine_4: {type: vine, aliases: [pinot, pinot noir vine], attributes: {variety: pinot noir, position: end of the row}}
    vine_5: {type: vine, aliases: [riesling, riesling vine], attributes: {variety: riesling}}
    tree_1: {type: tree, aliases: [apple tree, gala], attributes: {fruit: apple, variety: gala}}
    tree_2: {type: tree, aliases: [apple tree, fuji], attributes: {fruit: apple, variety: fuji}}
    tree_3: {type: tree, aliases: [cherry tree], attributes: {fruit: cherry, variety: bing}}
    valve_1: {type: valve, aliases: [valve], attributes: {colour: blue}}
    valve_3: {type: valve, aliases: [valve], attributes: {colour: blue}}
    valve_7: {type: valve, aliases: [valve], attributes: {colour: red}}
    valve_12: {type: valve, aliases: [valve], attributes: {colour: red}}
    crate_1: {type: crate, aliases: [crate], attributes: {colour: green, size: large}}
    crate_2: {type: crate, aliases: [crate], attributes: {colour: green, size: small}}
    crate_3: {type: crate, aliases: [crate], attributes: {colour: yellow, size: large}}
    weather_station: {type: station, aliases: [weather station, met station]}
  facts:
    - robot_at(dock)
    - hands_free
    - fenced(row_7)
    - fenced(row_12)
    - fenced(row_20)
    - "behind(row_7, gate_1)"
    - "behind(row_12, gate_1)"
    - "behind(row_20, gate_2)"
    - closed(gate_1)
    - closed(gate_2)
    - "grows_in(vine_1, row_1)"
    - "grows_in(vine_2, row_3)"
    - "grows_in(vine_3, row_7)"
    - "grows_in(vine_4, row_7)"
    - "grows_in(vine_5, row_12)"
    - "grows_in(tree_1, row_20)"
    - "grows_in(tree_2, row_20)"
    - "grows_in(tree_3, row_20)"
    - "valve_in(valve_1, row_1)"
    - "valve_in(valve_3, row_3)"
    - "valve_in(valve_7, row_7)"
    - "valve_in(valve_12, row_12)"
    - valve_open(valve_7)
    - valve_open(valve_3)
    - "crate_at(crate_1, shed)"
    - "crate_at(crate_2, shed)"
    - "crate_at(crate_3, row_3)"
