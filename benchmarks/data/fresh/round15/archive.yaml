# A records-archive robot: a narrow-aisle stacker with a lift and a single gripper that moves
# file boxes between numbered shelves, the scanner, the shredder, the reading room and the
# climate-controlled vault.
name: archive
description: A records-archive robot that drives between shelves and stations, lifts file boxes off shelves, scans, labels and shreds them, and works the vault door and its climate control.

types:
  spot: {description: somewhere the robot can stand}
  place: {parent: spot, description: a spot on the open archive floor}
  shelf: {parent: place, description: a numbered shelf of file boxes}
  station: {parent: place, description: a work station}
  scan_station: {parent: station, description: the document scanner with its scanning bed}
  shred_station: {parent: station, description: the industrial shredder}
  room: {parent: place, description: a room the robot may drive into}
  vault: {parent: spot, description: the climate-controlled vault behind its door}
  aisle: {description: a numbered aisle between shelves}
  box: {description: an archive box of files}

predicates:
  robot_at: {args: [spot], description: the robot stands at the spot}
  box_at: {args: [box, spot], description: the box lies at the spot}
  carrying: {args: [box], description: the robot holds the box in its gripper}
  gripper_empty: {description: the robot's gripper holds nothing}
  lift_raised: {description: the robot's lift is raised}
  beacon_on: {description: the amber warning light on the robot's mast is on}
  vault_door_open: {description: the vault door is open}
  scanned: {args: [box], description: the files of the box have been scanned}
  labelled: {args: [box, text], description: the box carries a label with the caption}
  shredded: {args: [box], description: the box and its files have been shredded}
  expired: {args: [box], description: the box is past its retention date and may be destroyed}
  in_aisle: {args: [shelf, aisle], description: the shelf stands in the aisle}
  vault_humidity: {args: [int], description: the vault's climate control is set to this relative humidity in percent}

capabilities:
  - name: drive_to
    description: Drives to a place on the archive floor; the lift must be lowered.
    parameters:
      destination: place
      speed: {type: float, min: 0.1, max: 1.0, default: 0.6, description: metres per second}
      from: {type: spot, planning_only: true}
    preconditions: [robot_at(from), not lift_raised, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [locomotion]
    invoke: {ros_action: archive/navigate}
    phrases: ["drive to the {destination}", "go to the {destination}", "move to the {destination}"]

  - name: enter_vault
    description: Drives through the open vault door into the vault; the lift must be lowered.
    parameters:
      vault: vault
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), vault_door_open, not lift_raised]
    effects: [robot_at(vault), not robot_at(from)]
    cost: 2
    tags: [locomotion]
    invoke: {ros_action: archive/enter_vault}
    phrases: ["enter the {vault}", "drive into the {vault}", "go into the {vault}"]

  - name: raise_lift
    description: Raises the lift to a height in centimetres so the gripper reaches the shelf.
    parameters:
      height: {type: int, min: 40, max: 220, default: 120, description: centimetres}
    effects: [lift_raised]
    tags: [lift]
    invoke: {ros_action: archive/lift}
    phrases: ["raise the lift", "raise your lift", "lift up"]

  - name: lower_lift
    description: Lowers the lift all the way down for driving.
    preconditions: [lift_raised]
    effects: [not lift_raised]
    tags: [lift]
    invoke: {ros_action: archive/lift_down}
    phrases: ["lower the lift", "lower your lift"]

  - name: take_box
    description: Pulls a box off the shelf or spot where the robot stands into the gripper; the lift must be raised.
    parameters:
      box: box
      at: {type: spot, planning_only: true}
    preconditions: [robot_at(at), "box_at(box, at)", gripper_empty, lift_raised]
    effects: [carrying(box), not gripper_empty, "not box_at(box, at)"]
    tags: [manipulation]
    invoke: {ros_action: archive/pull_box}
    phrases: ["take {box}", "pick up {box}", "pull {box} out"]

  - name: put_box
    description: Sets the carried box down on the shelf or spot where the robot stands; the lift must be raised.
    parameters:
      box: box
      place: spot
    preconditions: [carrying(box), robot_at(place), lift_raised]
    effects: ["box_at(box, place)", gripper_empty, not carrying(box)]
    tags: [manipulation]
    invoke: {ros_action: archive/push_box}
    phrases: ["put {box} on the {place}", "place {box} on the {place}", "return {box} to the {place}"]

  - name: scan_box
    description: Scans the files of a box lying on the scanner bed at a resolution in dots per inch (dpi).
    parameters:
      box: box
      resolution: {type: int, min: 150, max: 1200, default: 300, description: dots per inch (dpi)}
      station: {type: scan_station, planning_only: true}
    preconditions: [robot_at(station), "box_at(box, station)"]
    effects: [scanned(box)]
    cost: 3
    tags: [records]
    invoke: {ros_action: archive/scan}
    phrases: ["scan {box}", "digitise {box}", "digitize {box}"]

  - name: label_box
    description: Prints a label with the caption and sticks it on the carried box.
    parameters:
      box: box
      caption: {type: text, description: the text printed on the label}
    preconditions: [carrying(box)]
    effects: ["labelled(box, caption)"]
    tags: [records]
    invoke: {ros_action: archive/label}
    phrases: ["label {box} with {caption}", "print a label {caption} for {box}"]

  - name: shred_box
    description: Feeds the carried box into the shredder; only an expired box, and only with the warning beacon on.
    parameters:
      box: box
      station: {type: shred_station, planning_only: true}
    preconditions: [carrying(box), robot_at(station), expired(box), beacon_on]
    effects: [shredded(box), gripper_empty, not carrying(box)]
    cost: 3
    tags: [records]
    requires_confirmation: true
    invoke: {ros_action: archive/shred}
    phrases: ["shred {box}", "destroy {box}"]

  - name: open_vault_door
    description: Opens the climate-controlled vault door.
    preconditions: [not vault_door_open]
    effects: [vault_door_open]
    tags: [vault]
    invoke: {ros_service: archive/vault_door_open}
    phrases: ["open the vault door", "open the vault"]

  - name: close_vault_door
    description: Closes the vault door so the vault keeps its climate.
    preconditions: [vault_door_open]
    effects: [not vault_door_open]
    tags: [vault]
    invoke: {ros_service: archive/vault_door_close}
    phrases: ["close the vault door", "shut the vault door"]

  - name: switch_beacon_on
    description: Switches on the amber warning light on the robot's mast.
    effects: [beacon_on]
    tags: [signal]
    invoke: {ros_service: archive/beacon_on}
    phrases: ["turn on the beacon", "switch on the warning light", "turn on your light"]

  - name: switch_beacon_off
    description: Switches off the amber warning light on the robot's mast.
    preconditions: [beacon_on]
    effects: [not beacon_on]
    tags: [signal]
    invoke: {ros_service: archive/beacon_off}
    phrases: ["turn off the beacon", "switch off the warning light", "turn off your light"]

  - name: set_vault_humidity
    description: Sets the vault's climate control to a relative humidity in percent; the vault door must be closed.
    parameters:
      humidity: {type: int, min: 30, max: 60, description: percent}
    preconditions: [not vault_door_open]
    effects: [vault_humidity(humidity)]
    tags: [vault]
    invoke: {ros_service: archive/vault_climate}
    phrases: ["set the vault humidity to {humidity} percent", "set the humidity to {humidity}"]

world:
  objects:
    shelf_1: shelf
    shelf_2: shelf
    shelf_3: shelf
    shelf_4: shelf
    shelf_5: shelf
    shelf_6: shelf
    aisle_1: aisle
    aisle_2: aisle
    aisle_3: aisle
    scanner: {type: scan_station, aliases: [scanning station, scanner bed]}
    shredder: {type: shred_station, aliases: [shredding station]}
    reading_room: {type: room, description: where visitors read the files}
    intake_desk: {type: station, aliases: [intake, front desk]}
    dock: {type: place, aliases: [charging dock, home base], description: where the robot charges}
    vault: {type: vault, aliases: [strongroom]}
    box_1: {type: box, aliases: [carton], attributes: {colour: grey, size: small, department: finance, year: "1998"}}
    box_2: {type: box, aliases: [carton], attributes: {colour: blue, size: large, department: legal, year: "2004"}}
    box_3: {type: box, aliases: [carton], attributes: {colour: red, size: small, department: personnel, year: "1987"}}
    box_4: {type: box, aliases: [carton], attributes: {colour: grey, size: large, department: finance, year: "2011"}}
    box_5: {type: box, aliases: [carton], attributes: {colour: green, size: small, department: legal, year: "1979"}}
    box_6: {type: box, aliases: [carton], attributes: {colour: blue, size: small, department: finance, year: "1992"}}
    box_7: {type: box, aliases: [carton], attributes: {colour: red, size: large, department: legal, year: "2015"}}
    box_8: {type: box, aliases: [carton], attributes: {colour: grey, size: small, department: personnel, year: "2001"}}
    box_9: {type: box, aliases: [carton], attributes: {colour: green, size: large, department: finance, year: "1969"}}
    box_10: {type: box, aliases: [carton], attributes: {colour: grey, size: small, department: legal, year: "1923"}}
    box_11: {type: box, aliases: [carton], attributes: {colour: red, size: large, department: personnel, year: "1935"}}
    box_12: {type: box, aliases: [carton], attributes: {colour: blue, size: small, department: finance, year: "2009"}}
    box_13: {type: box, aliases: [carton], attributes: {colour: white, size: large, department: legal, year: "2016"}}
  facts:
    - robot_at(dock)
    - gripper_empty
    - "in_aisle(shelf_1, aisle_1)"
    - "in_aisle(shelf_2, aisle_1)"
    - "in_aisle(shelf_3, aisle_2)"
    - "in_aisle(shelf_4, aisle_2)"
    - "in_aisle(shelf_5, aisle_3)"
    - "in_aisle(shelf_6, aisle_3)"
    - "box_at(box_1, shelf_1)"
    - "box_at(box_2, shelf_1)"
    - "box_at(box_3, shelf_2)"
    - "box_at(box_4, shelf_3)"
    - "box_at(box_5, shelf_3)"
    - "box_at(box_6, shelf_4)"
    - "box_at(box_7, shelf_5)"
    - "box_at(box_8, shelf_5)"
    - "box_at(box_9, shelf_6)"
    - "box_at(box_10, vault)"
    - "box_at(box_11, vault)"
    - "box_at(box_12, reading_room)"
    - "box_at(box_13, intake_desk)"
    - expired(box_7)
    - expired(box_8)
    - expired(box_13)
