# A hotel laundry robot: a mobile base with an arm and gripper, a basket bay it carries things
# in, a folding table module and a label printer. It drives between the guest floors' linen
# rooms, the washers, the dryers, the ironing station, the dispatch desk and the guest rooms,
# loads and unloads the machines, runs washes and drying cycles, folds, irons and bags linen,
# prints labels for the bags, delivers bags to rooms, reports stains and talks to the staff.
name: laundry
description: A hotel laundry robot that collects linen from the guest floors, washes, dries, folds, irons and bags it, labels the bags and delivers them to guest rooms.

types:
  location: {description: a place the robot can drive to}
  linen_room: {parent: location, description: a guest floor's linen room where housekeeping leaves soiled linen}
  machine: {parent: location, description: a laundry machine with a door}
  washer: {parent: machine, description: a washing machine}
  dryer: {parent: machine, description: a tumble dryer}
  station: {parent: location, description: the ironing station with its steam press}
  desk: {parent: location, description: the dispatch desk where finished bags leave the laundry}
  guest_room: {parent: location, description: a hotel guest room}
  thing: {description: something the robot can carry in its basket bay}
  linen: {parent: thing, description: an item of laundry}
  bag: {parent: thing, description: a laundry bag for a guest's or a floor's clean items}
  staff: {description: a member of the hotel staff}
  housekeeper: {parent: staff, description: a housekeeper working on a guest floor}

predicates:
  robot_at: {args: [location], description: the robot is at the location}
  item_at: {args: [thing, location], description: the thing lies at the location}
  in_basket: {args: [thing], description: the thing is in the robot's basket bay}
  in_machine: {args: [linen, machine], description: the item is inside the machine}
  door_open: {args: [machine], description: the machine's door is open}
  soiled: {args: [linen], description: the item is dirty and needs washing}
  wet: {args: [linen], description: the item has been washed and is still wet}
  clean: {args: [linen], description: the item is washed and dry}
  washed_at: {args: [linen, int], description: the item was washed at this temperature in degrees Celsius}
  washed_on: {args: [linen, text], description: the item was washed on this wash cycle}
  dried_for: {args: [linen, int], description: the item was tumble dried for this many minutes}
  folded: {args: [linen], description: the item is folded}
  ironed: {args: [linen], description: the item has been ironed}
  stained: {args: [linen], description: the item has a stain on it}
  stain_reported: {args: [linen], description: a stain report about the item has been sent to the housekeeping office}
  in_bag: {args: [linen, bag], description: the item is packed in the bag}
  labelled: {args: [bag, text], description: a printed label with the text is stuck on the bag}
  delivered: {args: [bag, guest_room], description: the bag has been delivered to the guest room}
  person_at: {args: [staff, location], description: the staff member works at the location}
  told: {args: [staff, text], description: the robot has told the staff member the message}
  arm_folded: {description: "the robot's arm is folded against its mast, as it must be for driving"}
  table_deployed: {description: the folding table module is unfolded on top of the robot; it must be stowed before the robot drives}

capabilities:
  - name: drive_to
    description: Drives the robot to a location. The arm must be folded and the folding table stowed.
    parameters:
      destination: location
      speed: {type: float, min: 0.1, max: 1.2, default: 0.6, description: metres per second}
      from: {type: location, planning_only: true, description: where the robot is before it drives}
    preconditions: [robot_at(from), arm_folded, not table_deployed, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [base]
    invoke: {ros_action: laundry/drive_to}
    phrases: ["drive to the {destination}", "go to the {destination}"]

  - name: fold_arm
    description: Folds the arm against the mast so the robot can drive safely.
    effects: [arm_folded]
    tags: [arm]
    invoke: {ros_service: laundry/fold_arm}
    phrases: ["fold the arm", "stow the arm"]

  - name: stow_table
    description: Stows the folding table module back into the robot's body.
    effects: [not table_deployed]
    tags: [folding]
    invoke: {ros_service: laundry/stow_table}
    phrases: ["stow the folding table", "close the table module"]

  - name: pick_up
    description: Picks up a thing at the robot's location with the gripper and puts it in the basket bay.
    parameters:
      item: thing
      at: {type: location, planning_only: true, description: where the thing and the robot are}
    preconditions: [robot_at(at), "item_at(item, at)"]
    effects: [in_basket(item), "not item_at(item, at)", not arm_folded]
    tags: [arm]
    invoke: {ros_action: laundry/pick_up}
    phrases: ["pick up the {item}", "collect the {item}"]

  - name: put_down
    description: Takes a thing out of the basket bay and sets it down at the robot's location.
    parameters:
      item: thing
      at: {type: location, planning_only: true}
    preconditions: [in_basket(item), robot_at(at)]
    effects: ["item_at(item, at)", not in_basket(item), not arm_folded]
    tags: [arm]
    invoke: {ros_action: laundry/put_down}
    phrases: ["put down the {item}", "drop the {item}"]

  - name: open_door
    description: Opens the door of the washer or dryer the robot is at.
    parameters:
      machine: machine
    preconditions: [robot_at(machine)]
    effects: [door_open(machine), not arm_folded]
    tags: [arm, machines]
    invoke: {ros_action: laundry/open_door}
    phrases: ["open the {machine}", "open the door of the {machine}"]

  - name: close_door
    description: Closes the door of the washer or dryer the robot is at.
    parameters:
      machine: machine
    preconditions: [robot_at(machine), door_open(machine)]
    effects: [not door_open(machine), not arm_folded]
    tags: [arm, machines]
    invoke: {ros_action: laundry/close_door}
    phrases: ["close the {machine}", "close the door of the {machine}"]

  - name: load_machine
    description: Loads an item from the basket bay into the open washer or dryer the robot is at.
    parameters:
      item: linen
      machine: machine
    preconditions: [robot_at(machine), door_open(machine), in_basket(item)]
    effects: ["in_machine(item, machine)", not in_basket(item), not arm_folded]
    tags: [arm, machines]
    invoke: {ros_action: laundry/load}
    phrases: ["load the {item} into the {machine}", "put the {item} in the {machine}"]

  - name: unload_machine
    description: Unloads an item from the open washer or dryer the robot is at into the basket bay.
    parameters:
      item: linen
      machine: machine
    preconditions: [robot_at(machine), door_open(machine), "in_machine(item, machine)"]
    effects: [in_basket(item), "not in_machine(item, machine)", not arm_folded]
    tags: [arm, machines]
    invoke: {ros_action: laundry/unload}
    phrases: ["unload the {item} from the {machine}", "take the {item} out of the {machine}"]

  - name: start_wash
    description: Starts a wash of the item in the washer at a temperature and on a cycle. The door must be closed.
    parameters:
      washer: washer
      item: linen
      temperature: {type: int, choices: [30, 40, 60, 90], default: 40, description: degrees Celsius}
      cycle: {type: text, choices: [cotton, delicates, heavy, quick], default: cotton, description: the wash cycle}
    preconditions: [robot_at(washer), "in_machine(item, washer)", not door_open(washer)]
    effects: [wet(item), not soiled(item), not clean(item), "washed_at(item, temperature)", "washed_on(item, cycle)"]
    tags: [machines]
    invoke: {ros_service: laundry/start_wash}
    phrases: ["wash the {item} in the {washer}", "wash the {item} at {temperature} degrees"]

  - name: start_dryer
    description: Starts the dryer on the washed item inside it for a number of minutes. The door must be closed.
    parameters:
      dryer: dryer
      item: linen
      minutes: {type: int, min: 10, max: 120, default: 45, description: minutes}
    preconditions: [robot_at(dryer), "in_machine(item, dryer)", wet(item), not door_open(dryer)]
    effects: [clean(item), not wet(item), "dried_for(item, minutes)"]
    tags: [machines]
    invoke: {ros_service: laundry/start_dryer}
    phrases: ["dry the {item}", "dry the {item} for {minutes} minutes"]

  - name: fold_item
    description: Folds a clean item from the basket bay on the folding table module, which it deploys.
    parameters:
      item: linen
    preconditions: [in_basket(item), clean(item)]
    effects: [folded(item), table_deployed, not arm_folded]
    tags: [folding]
    invoke: {ros_action: laundry/fold}
    phrases: ["fold the {item}"]

  - name: iron_item
    description: Irons a clean item from the basket bay at the ironing station.
    parameters:
      item: linen
      at: {type: station, planning_only: true}
    preconditions: [robot_at(at), in_basket(item), clean(item)]
    effects: [ironed(item), not arm_folded]
    tags: [folding]
    invoke: {ros_action: laundry/iron}
    phrases: ["iron the {item}", "press the {item}"]

  - name: bag_item
    description: Packs a folded item from the basket bay into a laundry bag that is also in the basket bay.
    parameters:
      item: linen
      bag: bag
    preconditions: [in_basket(item), in_basket(bag), folded(item)]
    effects: ["in_bag(item, bag)", not in_basket(item), not arm_folded]
    tags: [folding]
    invoke: {ros_action: laundry/bag}
    phrases: ["put the {item} in the {bag}", "pack the {item} into the {bag}"]

  - name: print_label
    description: Prints a label with a text on the label printer and sticks it on a bag in the basket bay.
    parameters:
      bag: bag
      text: {type: text, description: the text printed on the label}
    preconditions: [in_basket(bag)]
    effects: ["labelled(bag, text)"]
    tags: [printer]
    invoke: {ros_service: laundry/print_label}
    phrases: ["print a label saying {text} for the {bag}", "label the {bag} with {text}"]

  - name: deliver_bag
    description: Delivers a bag from the basket bay into the guest room the robot is at.
    parameters:
      bag: bag
      room: guest_room
    preconditions: [in_basket(bag), robot_at(room)]
    effects: ["delivered(bag, room)", "item_at(bag, room)", not in_basket(bag), not arm_folded]
    tags: [arm, delivery]
    invoke: {ros_action: laundry/deliver}
    phrases: ["deliver the {bag} to {room}"]

  - name: report_stain
    description: Photographs a stained item in the basket bay and sends a stain report to the housekeeping office.
    parameters:
      item: linen
    preconditions: [in_basket(item), stained(item)]
    effects: [stain_reported(item)]
    tags: [reporting]
    invoke: {ros_service: laundry/report_stain}
    phrases: ["report the stain on the {item}", "report a stain on the {item}"]

  - name: tell
    description: Tells a member of staff a message, in person, where they work.
    parameters:
      person: staff
      message: {type: text, description: the message to say}
      at: {type: location, planning_only: true}
    preconditions: [robot_at(at), "person_at(person, at)"]
    effects: ["told(person, message)"]
    tags: [speech]
    invoke: {ros_service: laundry/say}
    phrases: ["tell {person} {message}", "let {person} know {message}"]

world:
  objects:
    linen_room_1: {type: linen_room, aliases: [first floor linen room]}
    linen_room_2: {type: linen_room, aliases: [second floor linen room]}
    linen_room_3: {type: linen_room, aliases: [third floor linen room]}
    washer_1: {type: washer, attributes: {size: large}}
    washer_2: {type: washer, attributes: {size: small}}
    dryer_1: {type: dryer, attributes: {size: large}}
    dryer_2: {type: dryer, attributes: {size: small}}
    ironing_station: {type: station, aliases: [ironing board, steam press]}
    dispatch_desk: {type: desk, aliases: [dispatch]}
    room_104: guest_room
    room_204: guest_room
    room_305: guest_room
    ana: {type: housekeeper, description: the first floor's housekeeper}
    tomasz: {type: housekeeper, description: the second floor's housekeeper}
    keiko: {type: staff, aliases: [dispatch clerk, clerk], description: the clerk at the dispatch desk}
    towel_1: {type: linen, aliases: [bath towel, towel], attributes: {kind: towel, colour: white, size: large}}
    towel_2: {type: linen, aliases: [hand towel, towel], attributes: {kind: towel, colour: blue, size: small}}
    towel_3: {type: linen, aliases: [pool towel, towel], attributes: {kind: towel, colour: yellow, size: large}}
    sheet_1: {type: linen, aliases: [sheet, double sheet], attributes: {kind: sheet, colour: white, size: double}}
    sheet_2: {type: linen, aliases: [sheet, king sheet], attributes: {kind: sheet, colour: white, size: king}}
    duvet_cover: {type: linen, attributes: {kind: duvet cover, colour: grey}}
    tablecloth: {type: linen, attributes: {kind: tablecloth, colour: red}}
    bath_mat: {type: linen, aliases: [mat], attributes: {kind: bath mat, colour: white}}
    pillowcase_1: {type: linen, aliases: [pillowcase], attributes: {kind: pillowcase, colour: white, size: standard}}
    pillowcase_2: {type: linen, aliases: [pillowcase], attributes: {kind: pillowcase, colour: white, size: king}}
    shirt: {type: linen, attributes: {kind: shirt, colour: white}}
    bathrobe: {type: linen, aliases: [robe], attributes: {kind: bathrobe, colour: white}}
    napkin_1: {type: linen, aliases: [napkin], attributes: {kind: napkin, colour: red}}
    napkin_2: {type: linen, aliases: [napkin], attributes: {kind: napkin, colour: white}}
    napkin_3: {type: linen, aliases: [napkin], attributes: {kind: napkin, colour: cream}}
    bag_1: {type: bag, aliases: [laundry bag], attributes: {colour: blue, room: room_204}}
    bag_2: {type: bag, aliases: [laundry bag], attributes: {colour: green, room: room_305}}
  facts:
    - robot_at(dispatch_desk)
    - arm_folded
    - "item_at(towel_1, linen_room_1)"
    - "item_at(towel_2, linen_room_1)"
    - "item_at(sheet_1, linen_room_2)"
    - "item_at(sheet_2, linen_room_2)"
    - "item_at(towel_3, linen_room_3)"
    - "item_at(duvet_cover, linen_room_3)"
    - "item_at(tablecloth, linen_room_3)"
    - soiled(towel_1)
    - soiled(towel_2)
    - soiled(towel_3)
    - soiled(sheet_1)
    - soiled(sheet_2)
    - soiled(duvet_cover)
    - soiled(tablecloth)
    - stained(tablecloth)
    - "in_machine(bath_mat, washer_2)"
    - wet(bath_mat)
    - "in_machine(pillowcase_1, dryer_2)"
    - "in_machine(pillowcase_2, dryer_2)"
    - clean(pillowcase_1)
    - clean(pillowcase_2)
    - "item_at(shirt, ironing_station)"
    - clean(shirt)
    - "item_at(bathrobe, ironing_station)"
    - clean(bathrobe)
    - folded(bathrobe)
    - "item_at(napkin_1, dispatch_desk)"
    - "item_at(napkin_2, dispatch_desk)"
    - "item_at(napkin_3, dispatch_desk)"
    - clean(napkin_1)
    - clean(napkin_2)
    - clean(napkin_3)
    - folded(napkin_1)
    - folded(napkin_2)
    - folded(napkin_3)
    - stained(napkin_1)
    - "item_at(bag_1, dispatch_desk)"
    - "item_at(bag_2, dispatch_desk)"
    - "person_at(ana, linen_room_1)"
    - "person_at(tomasz, linen_room_2)"
    - "person_at(keiko, dispatch_desk)"
