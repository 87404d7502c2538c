# A car-ferry deck robot: a wheeled deck base with a folding chock-placing arm, a lashing tool,
# a floodlight, a deck horn, a radio to the bridge and a hatch sensor. It drives between the car
# deck lanes, the ramp, the stores and the bridge wing, places and removes wheel chocks, lashes
# and unlashes vehicles, opens and closes the bow door when told, checks hatches, measures the
# wind, reports to the officer on watch and makes announcements to passengers.
name: ferry
description: A car-deck robot on a ferry that chocks and lashes vehicles, works the bow door, checks hatches, measures the wind and talks to the bridge and the passengers.

types:
  area: {parent: object, description: a place on the car deck or next to it}
  lane: {parent: area, description: a vehicle lane on the car deck}
  open_area: {parent: area, description: an area open to the weather}
  vehicle: {parent: object, description: a vehicle parked on the car deck}
  chock: {parent: object, description: a pair of wheel chocks}
  hatch: {parent: object, description: a deck hatch}
  door: {parent: object, description: a vehicle door of the ship}

predicates:
  robot_at: {args: [area], description: the robot is at the area}
  arm_folded: {description: the chock arm is folded flat against the chassis}
  gripper_empty: {description: the arm's gripper holds nothing}
  holding: {args: [chock], description: the arm holds the chocks}
  chock_at: {args: [chock, area], description: the chocks lie at the area}
  vehicle_in: {args: [vehicle, lane], description: the vehicle is parked in the lane}
  chocked: {args: [vehicle], description: wheel chocks are under the vehicle's wheels}
  chock_under: {args: [chock, vehicle], description: the chocks are under the vehicle's wheels}
  lashed: {args: [vehicle], description: the vehicle is lashed to the deck}
  door_open: {args: [door], description: the door is open}
  door_panel_at: {args: [door, area], description: the door's control panel is at the area}
  horn_sounded: {description: a warning blast has been sounded since the last door movement}
  floodlight_on: {description: the robot's floodlight is on}
  hatch_at: {args: [hatch, area], description: the hatch is at the area}
  hatch_checked: {args: [hatch], description: the hatch sensor has confirmed the hatch is closed and sealed}
  wind_measured: {description: a wind reading in knots has been taken}
  reported: {args: [text], description: the officer on watch has received the report}
  announced: {args: [text], description: the announcement has been made to the passengers}

capabilities:
  - name: drive_to
    description: Drives the deck base to an area. The arm must be folded.
    parameters:
      destination: area
      speed: {type: float, min: 1, max: 8, default: 4, description: driving speed in kilometres per hour (km/h)}
      from: {type: area, planning_only: true, description: where the robot is before it drives}
    preconditions: [robot_at(from), arm_folded, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [locomotion]
    invoke: {ros_action: ferrybot/drive_to}
    phrases: ["drive to the {destination}", "go to the {destination}", "move to the {destination}"]

  - name: fold_arm
    description: Folds the chock arm flat against the chassis for driving.
    preconditions: [not arm_folded]
    effects: [arm_folded]
    tags: [arm]
    invoke: {ros_action: ferrybot/fold_arm}
    phrases: ["fold the arm", "stow the arm"]

  - name: unfold_arm
    description: Unfolds the chock arm so that it reaches the deck.
    preconditions: [arm_folded]
    effects: [not arm_folded]
    tags: [arm]
    invoke: {ros_action: ferrybot/unfold_arm}
    phrases: ["unfold the arm", "deploy the arm"]

  - name: pick_up_chock
    description: Picks up a pair of chocks lying where the robot is, with the unfolded arm and an empty gripper.
    parameters:
      chock: chock
      at: {type: area, planning_only: true}
    preconditions: [robot_at(at), "chock_at(chock, at)", gripper_empty, not arm_folded]
    effects: [holding(chock), not gripper_empty, "not chock_at(chock, at)"]
    tags: [arm]
    invoke: {ros_action: ferrybot/pick_chock}
    phrases: ["pick up the {chock}", "grab the {chock}"]

  - name: put_down_chock
    description: Puts the held chocks down on the deck where the robot is.
    parameters:
      chock: chock
      area: area
    preconditions: [holding(chock), robot_at(area), not arm_folded]
    effects: ["chock_at(chock, area)", gripper_empty, not holding(chock)]
    tags: [arm]
    invoke: {ros_action: ferrybot/put_chock}
    phrases: ["put the {chock} down in the {area}", "drop the {chock}"]

  - name: place_chocks
    description: Places the held chocks under the wheels of a vehicle in the robot's lane.
    parameters:
      vehicle: vehicle
      chock: {type: chock, planning_only: true, description: the chocks the arm holds}
      lane: {type: lane, planning_only: true}
    preconditions: [robot_at(lane), "vehicle_in(vehicle, lane)", holding(chock), not arm_folded, not chocked(vehicle)]
    effects: [chocked(vehicle), "chock_under(chock, vehicle)", gripper_empty, not holding(chock)]
    tags: [arm, securing]
    invoke: {ros_action: ferrybot/place_chocks}
    phrases: ["place chocks under the {vehicle}", "put the chocks on the {vehicle}"]

  - name: remove_chocks
    description: Pulls the chocks from under the wheels of an unlashed vehicle and holds them.
    parameters:
      vehicle: vehicle
      chock: {type: chock, planning_only: true}
      lane: {type: lane, planning_only: true}
    preconditions: [robot_at(lane), "vehicle_in(vehicle, lane)", "chock_under(chock, vehicle)", gripper_empty, not arm_folded, not lashed(vehicle)]
    effects: [not chocked(vehicle), "not chock_under(chock, vehicle)", holding(chock), not gripper_empty]
    tags: [arm, securing]
    invoke: {ros_action: ferrybot/remove_chocks}
    phrases: ["remove the chocks from the {vehicle}", "take the chocks off the {vehicle}"]

  - name: lash_vehicle
    description: Lashes a chocked vehicle to the deck with the lashing tool.
    parameters:
      vehicle: vehicle
      tension: {type: float, min: 5, max: 40, default: 20, description: lashing tension in kilonewtons (kN)}
      lane: {type: lane, planning_only: true}
    preconditions: [robot_at(lane), "vehicle_in(vehicle, lane)", chocked(vehicle), not lashed(vehicle)]
    effects: [lashed(vehicle)]
    tags: [securing]
    invoke: {ros_action: ferrybot/lash}
    phrases: ["lash the {vehicle}", "tie down the {vehicle}"]

  - name: unlash_vehicle
    description: Releases the lashings of a vehicle with the lashing tool.
    parameters:
      vehicle: vehicle
      lane: {type: lane, planning_only: true}
    preconditions: [robot_at(lane), "vehicle_in(vehicle, lane)", lashed(vehicle)]
    effects: [not lashed(vehicle)]
    tags: [securing]
    invoke: {ros_action: ferrybot/unlash}
    phrases: ["unlash the {vehicle}", "release the lashings on the {vehicle}"]

  - name: open_door
    description: Opens a vehicle door from its control panel. A warning blast on the horn must be sounded first.
    parameters:
      door: door
      at: {type: area, planning_only: true}
    preconditions: [robot_at(at), "door_panel_at(door, at)", horn_sounded, not door_open(door)]
    effects: [door_open(door), not horn_sounded]
    requires_confirmation: true
    tags: [door]
    invoke: {ros_service: ferrybot/open_door}
    phrases: ["open the {door}"]

  - name: close_door
    description: Closes a vehicle door from its control panel. A warning blast on the horn must be sounded first.
    parameters:
      door: door
      at: {type: area, planning_only: true}
    preconditions: [robot_at(at), "door_panel_at(door, at)", horn_sounded, door_open(door)]
    effects: [not door_open(door), not horn_sounded]
    requires_confirmation: true
    tags: [door]
    invoke: {ros_service: ferrybot/close_door}
    phrases: ["close the {door}"]

  - name: sound_horn
    description: Sounds the deck horn as a warning.
    parameters:
      blast: {type: text, choices: [short, long], default: long, description: the kind of blast}
    effects: [horn_sounded]
    tags: [signals]
    invoke: {ros_service: ferrybot/horn}
    phrases: ["sound the horn", "give a blast on the horn"]

  - name: switch_floodlight_on
    description: Switches the robot's floodlight on.
    effects: [floodlight_on]
    tags: [signals]
    invoke: {ros_service: ferrybot/floodlight_on}
    phrases: ["switch on the floodlight", "turn the floodlight on"]

  - name: switch_floodlight_off
    description: Switches the robot's floodlight off.
    preconditions: [floodlight_on]
    effects: [not floodlight_on]
    tags: [signals]
    invoke: {ros_service: ferrybot/floodlight_off}
    phrases: ["switch off the floodlight", "turn the floodlight off"]

  - name: check_hatch
    description: Checks with the hatch sensor that a hatch where the robot is is closed and sealed. Needs the floodlight on.
    parameters:
      hatch: hatch
      at: {type: area, planning_only: true}
    preconditions: [robot_at(at), "hatch_at(hatch, at)", floodlight_on]
    effects: [hatch_checked(hatch)]
    tags: [sensing]
    invoke: {ros_action: ferrybot/check_hatch}
    phrases: ["check the {hatch}", "inspect the {hatch}"]

  - name: measure_wind
    description: Measures the wind speed in knots with the mast anemometer. Only works in the open.
    parameters:
      seconds: {type: int, min: 10, max: 600, default: 60, description: seconds to average the reading over}
      at: {type: open_area, planning_only: true}
    preconditions: [robot_at(at)]
    effects: [wind_measured]
    tags: [sensing]
    invoke: {ros_action: ferrybot/measure_wind}
    phrases: ["measure the wind", "check the wind speed"]

  - name: report_to_bridge
    description: Radios a report to the officer on watch on the bridge.
    parameters:
      message: {type: text, description: the report}
      priority: {type: text, choices: [routine, urgent], default: routine}
    effects: [reported(message)]
    tags: [radio]
    invoke: {ros_service: ferrybot/radio_report}
    phrases: ["report {message} to the bridge", "tell the officer on watch {message}"]

  - name: announce
    description: Plays an announcement to the passengers over the car deck loudspeakers.
    parameters:
      message: {type: text, description: the announcement}
    effects: [announced(message)]
    tags: [speech]
    invoke: {ros_service: ferrybot/announce}
    phrases: ["announce {message}", "tell the passengers {message}"]

world:
  objects:
    lane_1: {type: lane, attributes: {side: port}}
    lane_2: {type: lane, attributes: {side: centre}}
    lane_3: {type: lane, attributes: {side: starboard}}
    ramp: {type: area, aliases: [bow ramp, car ramp]}
    stores: {type: area, aliases: [store room, deck store]}
    bridge_wing: {type: open_area, aliases: [wing]}
    red_car: {type: vehicle, aliases: [car, estate], attributes: {colour: red, kind: car, size: large}}
    silver_car: {type: vehicle, aliases: [car, hatchback], attributes: {colour: silver, kind: car, size: small}}
    blue_van: {type: vehicle, aliases: [van], attributes: {colour: blue, kind: van}}
    white_camper: {type: vehicle, aliases: [camper, camper van, motorhome], attributes: {colour: white, kind: camper, owner: patel}}
    grey_lorry: {type: vehicle, aliases: [lorry, truck], attributes: {colour: grey, kind: lorry, size: large}}
    black_motorbike: {type: vehicle, aliases: [motorbike, bike], attributes: {colour: black, kind: motorbike, size: small}}
    chock_a: {type: chock, attributes: {colour: yellow}}
    chock_b: {type: chock, attributes: {colour: orange}}
    chock_c: {type: chock, attributes: {colour: black}}
    chock_d: {type: chock, attributes: {colour: blue, size: large}}
    bilge_hatch: {type: hatch, description: the bilge access hatch in lane 1}
    tank_hatch: {type: hatch, description: the fuel tank hatch in lane 3}
    ramp_hatch: {type: hatch, description: the hatch beside the ramp}
    bow_door: {type: door, aliases: [bow visor]}
  facts:
    - robot_at(stores)
    - gripper_empty
    - "chock_at(chock_a, stores)"
    - "chock_at(chock_b, stores)"
    - "vehicle_in(red_car, lane_1)"
    - "vehicle_in(silver_car, lane_1)"
    - "vehicle_in(blue_van, lane_2)"
    - "vehicle_in(white_camper, lane_2)"
    - "vehicle_in(grey_lorry, lane_3)"
    - "vehicle_in(black_motorbike, lane_3)"
    - "chock_under(chock_c, red_car)"
    - chocked(red_car)
    - "chock_under(chock_d, grey_lorry)"
    - chocked(grey_lorry)
    - lashed(grey_lorry)
    - "hatch_at(bilge_hatch, lane_1)"
    - "hatch_at(tank_hatch, lane_3)"
    - "hatch_at(ramp_hatch, ramp)"
    - "door_panel_at(bow_door, ramp)"
