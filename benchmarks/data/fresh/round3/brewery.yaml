# A craft brewery cellar robot: a forklift-like base whose forks raise and lower, a
# valve-turning arm with a thermometer and a gravity probe in its hand, an amber warning beacon
# and a tablet for the brewing log. It moves kegs and sacks of grain between the cold room, the
# tanks, the bottling line, the mill room and the dock, turns tank valves, takes readings,
# cleans empty tanks, labels kegs and writes notes.
name: brewery
description: A cellar robot that drives kegs and grain sacks around a craft brewery, turns tank valves, measures temperature and gravity, cleans tanks, labels kegs and logs brewing notes.

types:
  place: {description: an area of the cellar the robot can drive to}
  tank: {parent: place, description: a fermenter or brite tank with an outlet valve}
  fermenter: {parent: tank, description: a fermentation vessel}
  load: {description: something the robot carries on its forks}
  keg: {parent: load, description: a keg of beer}
  sack: {parent: load, description: a sack of grain}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  load_at: {args: [load, place], description: the keg or sack stands at the place}
  carrying: {args: [load], description: the load sits on the robot's forks}
  forks_empty: {description: nothing is on the robot's forks}
  forks_raised: {description: the robot's forks are raised off the floor}
  arm_folded: {description: the robot's valve-turning arm is folded in against its mast}
  beacon_on: {description: the robot's amber warning beacon is flashing}
  on_truck: {args: [load], description: the load is on the delivery truck at the dock}
  valve_open: {args: [tank], description: the outlet valve of the tank is open}
  tank_empty: {args: [tank], description: the tank holds no beer}
  dirty: {args: [tank], description: the tank needs cleaning}
  sanitised: {args: [tank], description: the tank has been cleaned and sanitised}
  temperature_logged: {args: [place], description: a temperature reading of the place has been taken and logged}
  gravity_measured: {args: [tank], description: a gravity reading of the beer in the tank has been taken and logged}
  setpoint: {args: [tank, float], description: the tank's cooling is set to this temperature in degrees Celsius}
  has_label: {args: [keg, text], description: the keg carries a label with the text}
  noted: {args: [text], description: the note is written in the brewing log on the tablet}

constants:
  dock: place

capabilities:
  - name: drive_to
    description: Drives the robot to a place. For safety the beacon must be on, the arm folded and the forks lowered.
    parameters:
      destination: place
      speed: {type: float, min: 1, max: 10, default: 5, description: speed in kilometres per hour (km/h)}
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), from != destination, beacon_on, arm_folded, not forks_raised]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [locomotion]
    invoke: {ros_action: cellarbot/drive_to, interface: nav2_msgs/action/NavigateToPose}
    phrases: ["drive to the {destination}", "go to the {destination}"]

  - name: pick_up_load
    description: Slides the lowered forks under a keg or sack at the robot's place and picks it up.
    parameters:
      load: load
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "load_at(load, at)", forks_empty, not forks_raised]
    effects: [carrying(load), not forks_empty, "not load_at(load, at)"]
    tags: [forks]
    invoke: {ros_action: cellarbot/pick_up}
    phrases: ["pick up the {load}", "lift the {load}"]

  - name: set_down_load
    description: Sets the load on the forks down on the floor at the robot's place.
    parameters:
      load: load
      at: {type: place, planning_only: true}
    preconditions: [carrying(load), robot_at(at), not forks_raised]
    effects: ["load_at(load, at)", forks_empty, not carrying(load)]
    tags: [forks]
    invoke: {ros_action: cellarbot/set_down}
    phrases: ["set down the {load}", "put down the {load}"]

  - name: load_truck
    description: Lifts the load on the forks onto the bed of the delivery truck at the dock; the forks must be raised.
    parameters:
      load: load
    preconditions: [carrying(load), robot_at(dock), forks_raised]
    effects: [on_truck(load), forks_empty, not carrying(load)]
    tags: [forks]
    invoke: {ros_action: cellarbot/load_truck}
    phrases: ["load the {load} onto the truck", "put the {load} on the truck"]

  - name: raise_forks
    description: Raises the forks to a height.
    parameters:
      height: {type: int, min: 100, max: 1500, default: 600, description: height in millimetres (mm)}
    effects: [forks_raised]
    tags: [forks]
    invoke: {ros_action: cellarbot/raise_forks}
    phrases: ["raise the forks", "raise the forks to {height} mm"]

  - name: lower_forks
    description: Lowers the forks to the floor.
    effects: [not forks_raised]
    tags: [forks]
    invoke: {ros_action: cellarbot/lower_forks}
    phrases: ["lower the forks"]

  - name: fold_arm
    description: Folds the valve-turning arm in against the mast.
    effects: [arm_folded]
    tags: [arm]
    invoke: {ros_action: cellarbot/fold_arm}
    phrases: ["fold the arm", "stow the arm"]

  - name: unfold_arm
    description: Unfolds the valve-turning arm so the hand can reach a valve, a panel or a keg.
    effects: [not arm_folded]
    tags: [arm]
    invoke: {ros_action: cellarbot/unfold_arm}
    phrases: ["unfold the arm", "extend the arm"]

  - name: turn_on_beacon
    description: Switches on the amber warning beacon.
    parameters:
      mode: {type: text, choices: [flashing, steady], default: flashing}
    effects: [beacon_on]
    tags: [safety]
    invoke: {ros_service: cellarbot/beacon_on}
    phrases: ["turn on the beacon", "switch the beacon on"]

  - name: turn_off_beacon
    description: Switches off the warning beacon.
    effects: [not beacon_on]
    tags: [safety]
    invoke: {ros_service: cellarbot/beacon_off}
    phrases: ["turn off the beacon"]

  - name: open_valve
    description: Opens the outlet valve of a tank with the hand.
    parameters:
      tank: tank
    preconditions: [robot_at(tank), not arm_folded]
    effects: [valve_open(tank)]
    tags: [valves]
    invoke: {ros_action: cellarbot/turn_valve}
    phrases: ["open the valve on the {tank}", "open the {tank} valve"]

  - name: close_valve
    description: Closes the outlet valve of a tank with the hand.
    parameters:
      tank: tank
    preconditions: [robot_at(tank), not arm_folded, valve_open(tank)]
    effects: [not valve_open(tank)]
    tags: [valves]
    invoke: {ros_action: cellarbot/turn_valve}
    phrases: ["close the valve on the {tank}", "close the {tank} valve"]

  - name: measure_temperature
    description: Measures the temperature of a room or a tank with the thermometer in the hand and logs the reading.
    parameters:
      place: place
    preconditions: [robot_at(place), not arm_folded]
    effects: [temperature_logged(place)]
    tags: [sensing]
    invoke: {ros_action: cellarbot/measure_temperature}
    phrases: ["measure the temperature of the {place}", "take the temperature of the {place}"]

  - name: measure_gravity
    description: Draws a sample from a tank and measures its specific gravity with the hydrometer probe.
    parameters:
      tank: tank
    preconditions: [robot_at(tank), not arm_folded]
    effects: [gravity_measured(tank)]
    tags: [sensing]
    invoke: {ros_action: cellarbot/measure_gravity}
    phrases: ["measure the gravity of the {tank}", "check the gravity of the {tank}"]

  - name: clean_tank
    description: Runs a clean-in-place cycle on an empty tank; the outlet valve must be open so the water drains.
    parameters:
      tank: tank
      program: {type: text, choices: [rinse, caustic, acid], default: caustic}
      duration: {type: int, min: 5, max: 60, default: 20, description: length of the cycle in minutes}
    preconditions: [robot_at(tank), not arm_folded, tank_empty(tank), valve_open(tank)]
    effects: [sanitised(tank), not dirty(tank)]
    tags: [cleaning]
    invoke: {ros_action: cellarbot/clean_in_place}
    phrases: ["clean the {tank}", "wash out the {tank}"]

  - name: apply_label
    description: Sticks a printed label on a keg standing on the floor at the robot's place.
    parameters:
      keg: keg
      text: text
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "load_at(keg, at)", not arm_folded]
    effects: ["has_label(keg, text)"]
    tags: [labelling]
    invoke: {ros_action: cellarbot/apply_label}
    phrases: ["put a label {text} on the {keg}", "stick the label {text} on the {keg}"]

  - name: log_note
    description: Writes a brewing note in the log on the tablet.
    parameters:
      note: text
    effects: [noted(note)]
    tags: [notes]
    invoke: {ros_service: cellarbot/log_note}
    phrases: ["log the note {note}", "write {note} in the log"]

  - name: set_tank_temperature
    description: Sets the cooling of a tank on its control panel.
    parameters:
      tank: tank
      temperature: {type: float, min: -2, max: 25, description: temperature in degrees Celsius}
    preconditions: [robot_at(tank), not arm_folded]
    effects: ["setpoint(tank, temperature)"]
    tags: [valves]
    invoke: {ros_action: cellarbot/set_setpoint}
    phrases: ["set the {tank} to {temperature} degrees", "chill the {tank} to {temperature} degrees"]

world:
  objects:
    cold_room: {type: place, aliases: [cold store, cooler], description: the refrigerated keg store}
    bottling_line: {type: place, aliases: [bottler, packaging line]}
    dock: {type: place, aliases: [loading dock, loading bay]}
    mill_room: {type: place, aliases: [grain store], description: where the grain is milled}
    fermenter_1: {type: fermenter, aliases: [FV1], attributes: {size: large, beer: IPA}}
    fermenter_2: {type: fermenter, aliases: [FV2], attributes: {size: small, beer: stout}}
    fermenter_3: {type: fermenter, aliases: [FV3], attributes: {size: large}}
    brite_tank: {type: tank, aliases: [brite, bright tank, conditioning tank], attributes: {beer: lager}}
    keg_1: {type: keg, attributes: {colour: blue, size: large, beer: IPA}}
    keg_2: {type: keg, attributes: {colour: red, size: small, beer: IPA}}
    keg_3: {type: keg, attributes: {colour: black, size: large, beer: stout}}
    keg_4: {type: keg, attributes: {colour: silver, size: small, beer: lager}}
    sack_1: {type: sack, aliases: [pale malt], attributes: {grain: pale malt}}
    sack_2: {type: sack, aliases: [crystal malt], attributes: {grain: crystal malt}}
    sack_3: {type: sack, aliases: [wheat malt], attributes: {grain: wheat malt}}
  facts:
    - robot_at(cold_room)
    - forks_empty
    - "load_at(keg_1, cold_room)"
    - "load_at(keg_2, cold_room)"
    - "load_at(keg_3, cold_room)"
    - "load_at(keg_4, bottling_line)"
    - "load_at(sack_1, dock)"
    - "load_at(sack_2, dock)"
    - "load_at(sack_3, mill_room)"
    - valve_open(brite_tank)
    - tank_empty(fermenter_3)
    - dirty(fermenter_3)
