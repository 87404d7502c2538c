# A parcel-depot robot: a wheeled base with a gripper and a lift deck, an amber warning beacon
# and a speaker. It carries one parcel at a time between the intake belt, the sorting table,
# the weighing scale, the label printer, the parcel lockers, the returns cage and the delivery
# vans docked at the loading bays behind the roller shutter.
name: depot
description: A parcel-depot robot that carries parcels to the scale, the label printer, the parcel lockers, the returns cage and the delivery vans, and works the roller shutter to the loading bays.

types:
  place: {description: a spot on the depot floor the robot can drive to}
  bay: {parent: place, description: a loading bay where a delivery van docks}
  locker_bank: {parent: place, description: a bank of parcel lockers with numbered doors}
  scale: {parent: place, description: a weighing scale}
  printer: {parent: place, description: a label printer}
  parcel: {description: a parcel the robot handles}
  locker_door: {description: a numbered door of a parcel locker}
  van: {description: a delivery van}
  customer: {description: a person parcels are addressed to}

predicates:
  located_at: {args: [place], description: the robot is at the place}
  parcel_at: {args: [parcel, place], description: the parcel lies at the place}
  gripping: {args: [parcel], description: the robot holds the parcel in its gripper}
  gripper_free: {description: the robot's gripper is empty}
  weighed: {args: [parcel], description: the parcel has been weighed on the scale}
  labelled: {args: [parcel], description: the parcel carries a printed shipping label}
  fragile: {args: [parcel], description: the parcel is marked fragile}
  damaged: {args: [parcel], description: the parcel is damaged}
  in_locker: {args: [parcel, locker_door], description: the parcel is stored behind the locker door}
  door_free: {args: [locker_door], description: the compartment behind the locker door is empty}
  door_of: {args: [locker_door, locker_bank], description: the door belongs to the locker bank}
  van_at: {args: [van, bay], description: the van is docked at the loading bay}
  in_van: {args: [parcel, van], description: the parcel is loaded in the van}
  shutter_open: {description: the roller shutter to the loading bays is open (rolled up)}
  lift_raised: {description: the robot's lift deck is raised (up)}
  beacon_on: {description: the robot's amber warning beacon light is on (flashing)}
  announced: {args: [text], description: the robot has announced the message over its speaker}

capabilities:
  - name: drive_to
    description: Drives the robot to a place in the depot. The lift must be down while driving.
    parameters:
      destination: place
      speed: {type: float, min: 0.2, max: 1.5, default: 0.8, description: metres per second}
      from: {type: place, planning_only: true, description: where the robot starts}
    preconditions: [located_at(from), not lift_raised, from != destination]
    effects: [located_at(destination), not located_at(from)]
    cost: 2
    tags: [driving]
    invoke: {ros_action: depot/drive_to}
    phrases: ["drive to the {destination}", "go to the {destination}", "head to the {destination}"]

  - name: pick_up
    description: Picks up a parcel lying where the robot stands, with an empty gripper.
    parameters:
      parcel: parcel
      at: {type: place, planning_only: true}
    preconditions: [located_at(at), "parcel_at(parcel, at)", gripper_free]
    effects: [gripping(parcel), not gripper_free, "not parcel_at(parcel, at)"]
    tags: [handling]
    invoke: {ros_action: depot/pick_up}
    phrases: ["pick up {parcel}", "grab {parcel}", "take {parcel}"]

  - name: put_down
    description: Sets the held parcel down at the place where the robot stands.
    parameters:
      parcel: parcel
      spot: place
    preconditions: [gripping(parcel), located_at(spot)]
    effects: ["parcel_at(parcel, spot)", gripper_free, not gripping(parcel)]
    tags: [handling]
    invoke: {ros_action: depot/put_down}
    phrases: ["put {parcel} down at the {spot}", "drop {parcel} at the {spot}", "set {parcel} down on the {spot}"]

  - name: weigh_parcel
    description: Weighs the held parcel on the scale where the robot stands.
    parameters:
      parcel: parcel
      at: {type: scale, planning_only: true}
    preconditions: [gripping(parcel), located_at(at)]
    effects: [weighed(parcel)]
    tags: [processing]
    invoke: {ros_service: depot/weigh}
    phrases: ["weigh {parcel}", "check the weight of {parcel}"]

  - name: print_label
    description: Prints a shipping label for a weighed parcel at the label printer and sticks it on the held parcel.
    parameters:
      parcel: parcel
      copies: {type: int, min: 1, max: 5, default: 1, description: number of label copies}
      at: {type: printer, planning_only: true}
    preconditions: [gripping(parcel), weighed(parcel), located_at(at)]
    effects: [labelled(parcel)]
    tags: [processing]
    invoke: {ros_service: depot/print_label}
    phrases: ["print a label for {parcel}", "print the shipping label for {parcel}"]

  - name: store_in_locker
    description: Puts the held parcel behind an empty locker door of the bank where the robot stands and shuts the door.
    parameters:
      parcel: parcel
      door: locker_door
      bank: {type: locker_bank, planning_only: true}
    preconditions: [gripping(parcel), located_at(bank), "door_of(door, bank)", door_free(door)]
    effects: ["in_locker(parcel, door)", not door_free(door), gripper_free, not gripping(parcel)]
    tags: [handling, lockers]
    invoke: {ros_action: depot/store_in_locker}
    phrases: ["store {parcel} in {door}", "put {parcel} in {door}"]

  - name: load_van
    description: Loads the held, labelled parcel into the van docked at the robot's bay; needs the shutter open and the lift raised.
    parameters:
      parcel: parcel
      van: van
      bay: {type: bay, planning_only: true}
    preconditions: [gripping(parcel), labelled(parcel), located_at(bay), "van_at(van, bay)", shutter_open, lift_raised]
    effects: ["in_van(parcel, van)", gripper_free, not gripping(parcel)]
    tags: [handling, loading]
    invoke: {ros_action: depot/load_van}
    phrases: ["load {parcel} into {van}", "load {parcel} onto {van}"]

  - name: open_shutter
    description: Rolls the roller shutter to the loading bays up; the beacon must be on while it moves.
    preconditions: [beacon_on, not shutter_open]
    effects: [shutter_open]
    tags: [building]
    invoke: {ros_service: depot/shutter_up}
    phrases: ["open the roller shutter", "open the shutter", "roll up the shutter"]

  - name: close_shutter
    description: Rolls the roller shutter down; the beacon must be on while it moves.
    preconditions: [beacon_on, shutter_open]
    effects: [not shutter_open]
    tags: [building]
    invoke: {ros_service: depot/shutter_down}
    phrases: ["close the roller shutter", "close the shutter", "roll down the shutter"]

  - name: raise_lift
    description: Raises the robot's lift deck to van floor height.
    parameters:
      height: {type: int, min: 20, max: 110, default: 90, description: centimetres above the floor}
    preconditions: [not lift_raised]
    effects: [lift_raised]
    tags: [body]
    invoke: {ros_action: depot/lift_up}
    phrases: ["raise the lift", "raise your lift"]

  - name: lower_lift
    description: Lowers the robot's lift deck to the floor.
    preconditions: [lift_raised]
    effects: [not lift_raised]
    tags: [body]
    invoke: {ros_action: depot/lift_down}
    phrases: ["lower the lift", "lower your lift"]

  - name: switch_beacon_on
    description: Switches the amber warning beacon on.
    preconditions: [not beacon_on]
    effects: [beacon_on]
    tags: [body, safety]
    invoke: {ros_service: depot/beacon_on}
    phrases: ["switch on the beacon", "turn on the beacon", "turn on the warning light"]

  - name: switch_beacon_off
    description: Switches the amber warning beacon off.
    preconditions: [beacon_on]
    effects: [not beacon_on]
    tags: [body, safety]
    invoke: {ros_service: depot/beacon_off}
    phrases: ["switch off the beacon", "turn off the beacon", "turn off the warning light"]

  - name: announce
    description: Announces a message over the robot's speaker.
    parameters:
      message: {type: text, description: the words to announce}
      volume: {type: int, min: 20, max: 100, default: 70, description: percent}
    effects: [announced(message)]
    tags: [speech]
    invoke: {ros_service: depot/announce}
    phrases: ["announce {message}", "say {message}", "call out {message}"]

world:
  objects:
    charging_dock: {type: place, aliases: [dock, charger]}
    intake_belt: {type: place, aliases: [intake, belt, conveyor]}
    sorting_table: {type: place, aliases: [sorting bench]}
    returns_cage: {type: place, aliases: [returns, cage]}
    scale_station: {type: scale, aliases: [scale, weighing scale, scales]}
    label_printer: {type: printer, aliases: [printer]}
    locker_bank_a: {type: locker_bank, aliases: [bank a, locker bank]}
    locker_bank_b: {type: locker_bank, aliases: [bank b, locker bank]}
    bay_1: {type: bay, aliases: [loading bay 1]}
    bay_2: {type: bay, aliases: [loading bay 2]}
    bay_3: {type: bay, aliases: [loading bay 3]}
    door_1: {type: locker_door, aliases: [locker 1, locker door 1, compartment 1], attributes: {size: small}}
    door_2: {type: locker_door, aliases: [locker 2, locker door 2, compartment 2], attributes: {size: small}}
    door_3: {type: locker_door, aliases: [locker 3, locker door 3, compartment 3], attributes: {size: large}}
    door_4: {type: locker_door, aliases: [locker 4, locker door 4, compartment 4], attributes: {size: small}}
    door_5: {type: locker_door, aliases: [locker 5, locker door 5, compartment 5], attributes: {size: large}}
    door_6: {type: locker_door, aliases: [locker 6, locker door 6, compartment 6], attributes: {size: large}}
    van_a: {type: van, aliases: [north van], attributes: {colour: white, route: north}}
    van_b: {type: van, aliases: [south van], attributes: {colour: white, route: south}}
    van_c: {type: van, aliases: [express van], attributes: {colour: yellow, route: express}}
    lena: {type: customer, aliases: [Lena Fischer]}
    omar: {type: customer, aliases: [Omar Haddad]}
    priya: {type: customer, aliases: [Priya Nair]}
    tom: {type: customer, aliases: [Tom Baker]}
    parcel_41: {type: parcel, aliases: [package], attributes: {kind: box, size: small, colour: brown, recipient: lena}}
    parcel_42: {type: parcel, aliases: [package], attributes: {kind: box, size: large, colour: brown, recipient: omar}}
    parcel_43: {type: parcel, aliases: [package, mailer], attributes: {kind: bag, size: small, colour: grey, recipient: priya}}
    parcel_44: {type: parcel, aliases: [package], attributes: {kind: box, size: medium, colour: white, recipient: tom}}
    parcel_45: {type: parcel, aliases: [package], attributes: {kind: box, size: large, colour: brown, recipient: lena}}
    parcel_46: {type: parcel, aliases: [package], attributes: {kind: box, size: small, colour: red, recipient: omar}}
    parcel_47: {type: parcel, aliases: [package, mailer], attributes: {kind: bag, size: medium, colour: grey, recipient: tom}}
    parcel_48: {type: parcel, aliases: [package], attributes: {kind: tube, size: small, colour: black, recipient: priya}}
    parcel_49: {type: parcel, aliases: [package], attributes: {kind: box, size: medium, colour: brown, recipient: priya}}
  facts:
    - located_at(charging_dock)
    - gripper_free
    - "parcel_at(parcel_41, sorting_table)"
    - "parcel_at(parcel_42, sorting_table)"
    - "parcel_at(parcel_45, sorting_table)"
    - "parcel_at(parcel_48, sorting_table)"
    - "parcel_at(parcel_43, intake_belt)"
    - "parcel_at(parcel_44, intake_belt)"
    - "parcel_at(parcel_46, intake_belt)"
    - "parcel_at(parcel_47, returns_cage)"
    - "in_locker(parcel_49, door_2)"
    - weighed(parcel_44)
    - weighed(parcel_48)
    - labelled(parcel_44)
    - labelled(parcel_48)
    - fragile(parcel_42)
    - damaged(parcel_45)
    - "door_of(door_1, locker_bank_a)"
    - "door_of(door_2, locker_bank_a)"
    - "door_of(door_3, locker_bank_a)"
    - "door_of(door_4, locker_bank_b)"
    - "door_of(door_5, locker_bank_b)"
    - "door_of(door_6, locker_bank_b)"
    - door_free(door_1)
    - door_free(door_3)
    - door_free(door_4)
    - door_free(door_5)
    - door_free(door_6)
    - "van_at(van_a, bay_1)"
    - "van_at(van_b, bay_2)"
    - "van_at(van_c, bay_3)"
