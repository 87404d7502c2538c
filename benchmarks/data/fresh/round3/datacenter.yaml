# A data-centre floor robot: a mobile base with a lift mast, a gripper for disks and cables, a
# thermal camera, a barcode reader, a status light and a small screen. It drives between racks,
# aisles, the loading dock and the spares cage, swaps failed disks, reseats and labels cables,
# measures rack temperatures, opens and closes rack doors, scans asset tags, logs fault tickets
# and messages the engineers.
# The base only drives with the arm folded and the mast lowered; the disk bays are reached with
# the mast raised; cables are worked on through an open rack door.
name: datacenter
description: A data-centre robot that drives between racks, swaps failed disks, reseats and labels cables, measures rack temperatures, scans asset tags, logs tickets and messages engineers.

types:
  location: {parent: object, description: a place on the data-centre floor}
  rack: {parent: location, description: a server rack with a front door and disk bays}
  aisle: {parent: location, description: a hot or cold aisle between rows of racks}
  dock: {parent: location, description: the loading dock where deliveries arrive}
  cage: {parent: location, description: the locked cage where spare parts are kept}
  disk: {parent: object, description: a hard disk or SSD in a hot-swap caddy}
  cable: {parent: object, description: a network or power cable inside a rack}
  engineer: {parent: object, description: a person on the operations team}

predicates:
  robot_at: {args: [location], description: the robot is at the location}
  rack_in: {args: [rack, aisle], description: the rack stands in the aisle}
  item_at: {args: [disk, location], description: the disk has been set down at the location}
  holding: {args: [disk], description: the gripper holds the disk}
  gripper_empty: {description: the gripper holds nothing}
  arm_folded: {description: the robot's arm is folded against the base}
  mast_raised: {description: the lift mast is raised}
  mast_height: {args: [float], description: the height in centimetres the lift mast was last raised to}
  light_on: {description: the robot's status light is on}
  screen_shows: {args: [text], description: the robot's screen shows the text}
  door_open: {args: [rack], description: the rack's front door is open}
  installed: {args: [disk, rack], description: the disk is installed in a bay of the rack}
  failed: {args: [disk], description: the disk has failed and must be replaced}
  cable_in: {args: [cable, rack], description: the cable runs inside the rack}
  loose: {args: [cable], description: the cable is not firmly seated in its port}
  reseated: {args: [cable], description: the cable has been unplugged and firmly plugged back in}
  cable_label: {args: [cable, text], description: the cable carries a printed label with the text}
  thermal_reading: {args: [rack], description: a thermal camera reading of the rack's temperature has been recorded}
  tag_scanned: {args: [rack], description: the rack's asset tag barcode has been scanned into the inventory}
  ticket_logged: {args: [text], description: a fault ticket with this summary is open in the ticket system}
  messaged: {args: [engineer, text], description: the engineer has been sent the message}
  on_call: {args: [engineer], description: the engineer is on call now}

capabilities:
  - name: drive_to
    description: Drives the base to a location. The arm must be folded and the mast lowered.
    parameters:
      destination: location
      speed: {type: float, min: 0.1, max: 1.5, default: 0.8, description: metres per second}
      from: {type: location, planning_only: true}
    preconditions: [robot_at(from), arm_folded, not mast_raised, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [locomotion]
    invoke: {ros_action: dcbot/navigate, interface: nav2_msgs/action/NavigateToPose}
    phrases: ["drive to the {destination}", "go to {destination}", "move to {destination}"]

  - name: fold_arm
    description: Folds the arm against the base so the robot can drive.
    preconditions: [not arm_folded]
    effects: [arm_folded]
    tags: [manipulation]
    invoke: {ros_action: dcbot/fold_arm}
    phrases: ["fold the arm", "tuck the arm in", "stow the arm"]

  - name: raise_mast
    description: Raises the lift mast to a height, to reach the upper disk bays.
    parameters:
      height: {type: float, min: 30, max: 200, default: 120, description: centimetres above the floor}
    preconditions: [not mast_raised]
    effects: [mast_raised, mast_height(height)]
    tags: [lift]
    invoke: {ros_action: dcbot/lift}
    phrases: ["raise the mast to {height}", "raise the mast", "lift the mast to {height}"]

  - name: lower_mast
    description: Lowers the lift mast all the way down.
    preconditions: [mast_raised]
    effects: [not mast_raised]
    tags: [lift]
    invoke: {ros_action: dcbot/lift_down}
    phrases: ["lower the mast", "bring the mast down"]

  - name: open_rack_door
    description: Opens the front door of the rack the robot is at, with the arm.
    parameters:
      rack: rack
    preconditions: [robot_at(rack), not door_open(rack)]
    effects: [door_open(rack), not arm_folded]
    tags: [manipulation]
    invoke: {ros_action: dcbot/open_door}
    phrases: ["open the door of {rack}", "open {rack}"]

  - name: close_rack_door
    description: Closes the front door of the rack the robot is at, with the arm.
    parameters:
      rack: rack
    preconditions: [robot_at(rack), door_open(rack)]
    effects: [not door_open(rack), not arm_folded]
    tags: [manipulation]
    invoke: {ros_action: dcbot/close_door}
    phrases: ["close the door of {rack}", "close {rack}"]

  - name: pick_up_disk
    description: Picks up a disk lying at the robot's location with the gripper.
    parameters:
      disk: disk
      at: {type: location, planning_only: true}
    preconditions: [robot_at(at), "item_at(disk, at)", gripper_empty]
    effects: [holding(disk), not gripper_empty, "not item_at(disk, at)", not arm_folded]
    tags: [manipulation]
    invoke: {ros_action: dcbot/pick}
    phrases: ["pick up {disk}", "grab {disk}"]

  - name: put_down_disk
    description: Sets the held disk down at the robot's location.
    parameters:
      disk: disk
      place: location
    preconditions: [holding(disk), robot_at(place)]
    effects: ["item_at(disk, place)", gripper_empty, not holding(disk), not arm_folded]
    tags: [manipulation]
    invoke: {ros_action: dcbot/place}
    phrases: ["put down {disk}", "put {disk} in the {place}", "leave {disk} at {place}"]

  - name: swap_disk
    description: Pulls a failed disk out of its bay and slides the held spare disk in its place; the robot then holds the failed disk. Needs the rack door open and the mast raised.
    parameters:
      old_disk: disk
      new_disk: disk
      rack: {type: rack, planning_only: true}
    preconditions: [robot_at(rack), door_open(rack), mast_raised, "installed(old_disk, rack)", failed(old_disk), holding(new_disk), not failed(new_disk)]
    effects: ["installed(new_disk, rack)", "not installed(old_disk, rack)", holding(old_disk), not holding(new_disk), not arm_folded]
    cost: 3
    tags: [manipulation, maintenance]
    invoke: {ros_action: dcbot/swap_disk}
    phrases: ["swap {old_disk} for {new_disk}", "replace {old_disk} with {new_disk}"]

  - name: reseat_cable
    description: Unplugs a cable and plugs it firmly back in, through the open rack door.
    parameters:
      cable: cable
      rack: {type: rack, planning_only: true}
    preconditions: [robot_at(rack), "cable_in(cable, rack)", door_open(rack)]
    effects: [reseated(cable), not loose(cable), not arm_folded]
    tags: [manipulation, maintenance]
    invoke: {ros_action: dcbot/reseat}
    phrases: ["reseat {cable}", "reseat the {cable}"]

  - name: label_cable
    description: Prints a label and wraps it around a cable, through the open rack door.
    parameters:
      cable: cable
      label: {type: text, description: the text printed on the label}
      rack: {type: rack, planning_only: true}
    preconditions: [robot_at(rack), "cable_in(cable, rack)", door_open(rack)]
    effects: ["cable_label(cable, label)", not arm_folded]
    tags: [manipulation, maintenance]
    invoke: {ros_action: dcbot/label}
    phrases: ["label {cable} {label}", "label {cable} as {label}"]

  - name: measure_temperature
    description: Measures a rack's temperature with the thermal camera and records the reading.
    parameters:
      rack: rack
      alert_above: {type: float, min: 15, max: 60, default: 27, description: degrees Celsius above which an alert is raised}
    preconditions: [robot_at(rack)]
    effects: [thermal_reading(rack)]
    tags: [sensing]
    invoke: {ros_action: dcbot/thermal}
    phrases: ["measure the temperature of {rack}", "take a thermal reading of {rack}"]

  - name: scan_asset_tag
    description: Scans the asset tag barcode of the rack the robot is at.
    parameters:
      rack: rack
    preconditions: [robot_at(rack)]
    effects: [tag_scanned(rack)]
    tags: [sensing, inventory]
    invoke: {ros_service: dcbot/scan_barcode}
    phrases: ["scan the asset tag of {rack}", "scan {rack}"]

  - name: report_fault
    description: Reports a fault to the ticket system with a one-line summary.
    parameters:
      summary: {type: text, description: one line describing the fault}
    effects: [ticket_logged(summary)]
    tags: [reporting]
    invoke: {ros_service: dcbot/ticket}
    phrases: ["report a fault {summary}", "report {summary}"]

  - name: message_engineer
    description: Sends a chat message to an engineer.
    parameters:
      engineer: engineer
      message: {type: text, description: the message to send}
    effects: ["messaged(engineer, message)"]
    tags: [reporting]
    invoke: {ros_service: dcbot/chat}
    phrases: ["message {engineer} {message}", "send {engineer} the message {message}"]

  - name: turn_on_light
    description: Switches the status light on.
    parameters:
      colour: {type: text, choices: [amber, green, red, blue], default: amber}
    preconditions: [not light_on]
    effects: [light_on]
    tags: [signalling]
    invoke: {ros_service: dcbot/light_on}
    phrases: ["turn on the status light", "switch the light on"]

  - name: turn_off_light
    description: Switches the status light off.
    preconditions: [light_on]
    effects: [not light_on]
    tags: [signalling]
    invoke: {ros_service: dcbot/light_off}
    phrases: ["turn off the status light", "switch the light off"]

  - name: show_on_screen
    description: Shows a text on the robot's screen.
    parameters:
      text: {type: text, description: the text to show}
    effects: [screen_shows(text)]
    tags: [signalling]
    invoke: {ros_service: dcbot/screen}
    phrases: ["show {text} on the screen", "display {text}"]

world:
  objects:
    rack_1: {type: rack, attributes: {kind: compute}}
    rack_2: {type: rack, attributes: {kind: network}}
    rack_3: {type: rack, attributes: {kind: storage}}
    rack_4: {type: rack, attributes: {kind: compute}}
    rack_5: {type: rack, attributes: {kind: storage}}
    rack_6: {type: rack, attributes: {kind: compute}}
    aisle_a: {type: aisle, aliases: [cold aisle], attributes: {temperature: cold}}
    aisle_b: {type: aisle, aliases: [hot aisle], attributes: {temperature: hot}}
    loading_dock: {type: dock, aliases: [dock, loading bay]}
    spares_cage: {type: cage, aliases: [cage, spares area]}
    disk_8: {type: disk, attributes: {kind: hdd, size: large}}
    disk_17: {type: disk, attributes: {kind: hdd, size: large}}
    disk_22: {type: disk, attributes: {kind: hdd, size: large}}
    disk_41: {type: disk, attributes: {kind: ssd, size: small}}
    disk_45: {type: disk, attributes: {kind: ssd, size: small}}
    spare_1: {type: disk, aliases: [spare, spare disk], attributes: {kind: hdd, size: large}}
    spare_2: {type: disk, aliases: [spare, spare disk], attributes: {kind: ssd, size: small}}
    spare_3: {type: disk, aliases: [spare, spare disk], attributes: {kind: ssd, size: small}, description: just delivered}
    cable_2a: {type: cable, attributes: {colour: blue, kind: ethernet}}
    cable_2b: {type: cable, aliases: [uplink], attributes: {colour: yellow, kind: fibre}}
    cable_4a: {type: cable, attributes: {colour: red, kind: power}}
    cable_5a: {type: cable, attributes: {colour: blue, kind: ethernet}}
    cable_5b: {type: cable, attributes: {colour: grey, kind: ethernet}}
    priya: {type: engineer, attributes: {team: platform}}
    tom: {type: engineer, attributes: {team: network}}
  facts:
    - robot_at(rack_6)
    - gripper_empty
    - mast_raised
    - mast_height(120)
    - door_open(rack_6)
    - "rack_in(rack_1, aisle_a)"
    - "rack_in(rack_2, aisle_a)"
    - "rack_in(rack_3, aisle_a)"
    - "rack_in(rack_4, aisle_b)"
    - "rack_in(rack_5, aisle_b)"
    - "rack_in(rack_6, aisle_b)"
    - "installed(disk_8, rack_1)"
    - "installed(disk_17, rack_3)"
    - "installed(disk_22, rack_3)"
    - "installed(disk_41, rack_5)"
    - "installed(disk_45, rack_5)"
    - failed(disk_8)
    - failed(disk_17)
    - failed(disk_41)
    - "item_at(spare_1, spares_cage)"
    - "item_at(spare_2, spares_cage)"
    - "item_at(spare_3, loading_dock)"
    - "cable_in(cable_2a, rack_2)"
    - "cable_in(cable_2b, rack_2)"
    - "cable_in(cable_4a, rack_4)"
    - "cable_in(cable_5a, rack_5)"
    - "cable_in(cable_5b, rack_5)"
    - loose(cable_4a)
    - loose(cable_5b)
    - on_call(priya)
