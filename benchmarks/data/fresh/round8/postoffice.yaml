# A post-office robot: a wheeled base with a parcel lift (with a scale, a label printer and a
# barcode scanner on its platform), an amber warning beacon and a speaker. It drives between the
# counter, the sorting room, the regional sorting bins, the PO box wall, the loading bay and the
# van bays; it carries one item at a time on the lift platform.
name: postoffice
description: A post-office robot that carries parcels and letters on its lift, weighs, labels, scans, stamps and sorts them, loads vans, fills PO boxes, announces to customers and tells the clerks things.

types:
  place: {description: a place in the post office the robot can drive to}
  bin: {parent: place, description: a sorting bin for one delivery region}
  van_bay: {parent: place, description: a parking bay for a delivery van in the yard}
  van: {description: a delivery van}
  po_box: {description: a rented PO box in the PO box wall}
  mail: {description: a parcel or a letter}
  parcel: {parent: mail, description: a parcel to be posted or collected}
  letter: {parent: mail, description: a letter or envelope}
  person: {description: someone in the post office}
  clerk: {parent: person, description: a member of the post-office staff}
  customer: {parent: person, description: a customer of the post office}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  mail_at: {args: [mail, place], description: the parcel or letter lies at the place}
  carrying: {args: [mail], description: the item is on the robot's lift platform}
  cargo_empty: {description: the robot's lift platform is empty}
  lift_up: {description: the robot's parcel lift is raised}
  beacon_on: {description: the robot's amber warning beacon is flashing}
  weighed: {args: [parcel], description: the parcel has been weighed and its weight is known}
  labelled: {args: [parcel], description: a postage label is printed and stuck on the parcel}
  scanned: {args: [mail], description: the barcode of the item has been scanned}
  stamped: {args: [letter], description: the letter has been stamped}
  bound_for: {args: [mail, bin], description: the item is addressed to the region of the bin}
  in_bin: {args: [mail, bin], description: the item has been sorted into the bin}
  van_at: {args: [van, van_bay], description: the van is parked in the bay}
  in_van: {args: [parcel, van], description: the parcel has been loaded into the van}
  in_po_box: {args: [mail, po_box], description: the item has been put in the PO box}
  handed_to: {args: [mail, customer], description: the item has been handed to the customer}
  po_box_in: {args: [po_box, place], description: the PO box is in the wall at the place}
  public_area: {args: [place], description: customers wait at the place}
  works_at: {args: [clerk, place], description: the clerk works at the place}
  waiting_at: {args: [customer, place], description: the customer is waiting at the place}
  announced: {args: [text], description: the robot has announced the message over its speaker}
  told: {args: [clerk, text], description: the robot has told the clerk the message}
  waited: {args: [float], description: the robot has waited that many minutes}

capabilities:
  - name: drive_to
    description: Drives the robot to a place; the lift must be lowered.
    parameters:
      destination: place
      speed: {type: float, min: 1, max: 6, default: 3, description: kilometres per hour}
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), not lift_up, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    tags: [locomotion]
    invoke: {ros_action: postbot/navigate}
    phrases: ["drive to the {destination}", "go to the {destination}", "move to the {destination}"]

  - name: pick_up
    description: Picks up a parcel or letter at the robot's place onto the lift platform.
    parameters:
      item: mail
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "mail_at(item, at)", cargo_empty]
    effects: [carrying(item), not cargo_empty, "not mail_at(item, at)"]
    tags: [handling]
    invoke: {ros_action: postbot/pick}
    phrases: ["pick up the {item}", "collect the {item}", "take the {item}"]

  - name: put_down
    description: Puts the carried item down at the robot's place.
    parameters:
      item: mail
      at: {type: place, planning_only: true}
    preconditions: [carrying(item), robot_at(at)]
    effects: ["mail_at(item, at)", cargo_empty, not carrying(item)]
    tags: [handling]
    invoke: {ros_action: postbot/place}
    phrases: ["put down the {item}", "set down the {item}", "drop off the {item}"]

  - name: weigh
    description: Weighs the carried parcel on the lift's scale.
    parameters:
      item: parcel
      unit: {type: text, choices: [kg, lb], default: kg, description: the unit of the reading}
    preconditions: [carrying(item)]
    effects: [weighed(item)]
    tags: [counter]
    invoke: {ros_service: postbot/weigh}
    phrases: ["weigh the {item}", "put the {item} on the scale"]

  - name: print_label
    description: Prints a postage label for a weighed parcel and sticks it on.
    parameters:
      item: parcel
      service: {type: text, choices: [standard, express, registered], default: standard, description: the postal service}
    preconditions: [carrying(item), weighed(item)]
    effects: [labelled(item)]
    tags: [counter]
    invoke: {ros_action: postbot/print_label}
    phrases: ["print a label for the {item}", "print postage for the {item}"]

  - name: scan
    description: Scans the barcode of the carried parcel or letter.
    parameters:
      item: mail
    preconditions: [carrying(item)]
    effects: [scanned(item)]
    tags: [sorting]
    invoke: {ros_service: postbot/scan}
    phrases: ["scan the {item}", "read the barcode on the {item}"]

  - name: stamp_letter
    description: Stamps the carried letter.
    parameters:
      item: letter
    preconditions: [carrying(item)]
    effects: [stamped(item)]
    tags: [counter]
    invoke: {ros_service: postbot/stamp}
    phrases: ["stamp the {item}", "frank the {item}"]

  - name: sort_mail
    description: Sorts the carried, scanned item into the bin for its region.
    parameters:
      item: mail
      bin: bin
    preconditions: [carrying(item), scanned(item), robot_at(bin), "bound_for(item, bin)"]
    effects: ["in_bin(item, bin)", cargo_empty, not carrying(item)]
    tags: [sorting]
    invoke: {ros_action: postbot/sort}
    phrases: ["sort the {item} into the {bin}", "sort the {item}"]

  - name: load_van
    description: Loads the carried, labelled parcel into a van at its bay; needs the lift raised and the beacon on.
    parameters:
      item: parcel
      van: van
      bay: {type: van_bay, planning_only: true}
    preconditions: [carrying(item), labelled(item), robot_at(bay), "van_at(van, bay)", lift_up, beacon_on]
    effects: ["in_van(item, van)", cargo_empty, not carrying(item)]
    tags: [yard]
    invoke: {ros_action: postbot/load_van}
    phrases: ["load the {item} onto the {van}", "load the {item} into the {van}"]

  - name: fill_po_box
    description: Puts the carried item into a PO box at the PO box wall.
    parameters:
      item: mail
      box: po_box
      at: {type: place, planning_only: true}
    preconditions: [carrying(item), robot_at(at), "po_box_in(box, at)"]
    effects: ["in_po_box(item, box)", cargo_empty, not carrying(item)]
    tags: [handling]
    invoke: {ros_action: postbot/fill_po_box}
    phrases: ["put the {item} in the {box}", "fill the {box} with the {item}"]

  - name: hand_over
    description: Hands the carried item to a customer who waits at the robot's place.
    parameters:
      item: mail
      customer: customer
      at: {type: place, planning_only: true}
    preconditions: [carrying(item), robot_at(at), "waiting_at(customer, at)"]
    effects: ["handed_to(item, customer)", cargo_empty, not carrying(item)]
    tags: [counter]
    invoke: {ros_action: postbot/hand_over}
    phrases: ["hand the {item} to {customer}", "give the {item} to {customer}"]

  - name: raise_lift
    description: Raises the parcel lift to van floor height.
    parameters:
      height: {type: int, min: 100, max: 1200, default: 800, description: millimetres above the floor}
    preconditions: [not lift_up]
    effects: [lift_up]
    tags: [lift]
    invoke: {ros_action: postbot/lift}
    phrases: ["raise the lift", "lift the platform"]

  - name: lower_lift
    description: Lowers the parcel lift to driving height.
    preconditions: [lift_up]
    effects: [not lift_up]
    tags: [lift]
    invoke: {ros_action: postbot/lower}
    phrases: ["lower the lift", "bring the lift down"]

  - name: switch_beacon_on
    description: Switches the amber warning beacon on.
    preconditions: [not beacon_on]
    effects: [beacon_on]
    tags: [safety]
    invoke: {ros_service: postbot/beacon_on}
    phrases: ["switch on the beacon", "turn the warning light on"]

  - name: switch_beacon_off
    description: Switches the amber warning beacon off.
    preconditions: [beacon_on]
    effects: [not beacon_on]
    tags: [safety]
    invoke: {ros_service: postbot/beacon_off}
    phrases: ["switch off the beacon", "turn the warning light off"]

  - name: announce
    description: Announces a message to the customers over the speaker; only where customers wait.
    parameters:
      message: {type: text, description: the words to announce}
      volume: {type: text, choices: [quiet, normal, loud], default: normal}
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), public_area(at)]
    effects: [announced(message)]
    tags: [speech]
    invoke: {ros_service: postbot/announce}
    phrases: ["announce {message}", "call out {message}"]

  - name: tell_clerk
    description: Tells a clerk a message, going to where the clerk works.
    parameters:
      clerk: clerk
      message: {type: text, description: the words to say}
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "works_at(clerk, at)"]
    effects: ["told(clerk, message)"]
    tags: [speech]
    invoke: {ros_service: postbot/say}
    phrases: ["tell {clerk} {message}", "let {clerk} know {message}"]

  - name: wait
    description: Waits for a number of minutes.
    parameters:
      duration: {type: float, min: 0, exclusive_min: true, max: 120, description: minutes}
    effects: [waited(duration)]
    tags: [timing]
    invoke: {ros_action: postbot/wait}
    phrases: ["wait {duration} minutes", "wait for {duration} minutes"]

world:
  objects:
    counter: {type: place, aliases: [front counter, front desk]}
    sorting_room: {type: place, aliases: [sorting office]}
    po_boxes: {type: place, aliases: [PO box wall], description: the wall of rented PO boxes}
    loading_bay: {type: place, description: the covered area behind the building where the robot parks}
    bay_1: {type: van_bay, aliases: [van bay 1]}
    bay_2: {type: van_bay, aliases: [van bay 2]}
    north_bin: {type: bin, attributes: {region: north}}
    south_bin: {type: bin, attributes: {region: south}}
    east_bin: {type: bin, attributes: {region: east}}
    west_bin: {type: bin, attributes: {region: west}}
    van_1: {type: van, attributes: {colour: red}}
    van_2: {type: van, attributes: {colour: white}}
    box_101: {type: po_box, attributes: {owner: ahmed}}
    box_102: {type: po_box, attributes: {owner: lee}}
    box_103: {type: po_box, attributes: {owner: novak}}
    maria: {type: clerk, description: the counter clerk}
    tom: {type: clerk, description: the sorting room supervisor}
    ahmed: {type: customer, aliases: [Mr Ahmed]}
    lee: {type: customer, aliases: [Mrs Lee]}
    novak: {type: customer, aliases: [Mr Novak]}
    parcel_1: {type: parcel, aliases: [package], attributes: {colour: brown, size: large}}
    parcel_2: {type: parcel, aliases: [package], attributes: {colour: white, size: small}}
    parcel_3: {type: parcel, aliases: [package], attributes: {colour: brown, size: small}}
    parcel_4: {type: parcel, aliases: [package], attributes: {colour: white, size: large}}
    letter_1: {type: letter, aliases: [envelope], attributes: {colour: white, recipient: ahmed}}
    letter_2: {type: letter, aliases: [envelope], attributes: {colour: white, recipient: lee}}
    letter_3: {type: letter, aliases: [envelope], attributes: {colour: brown}}
    letter_4: {type: letter, aliases: [envelope], attributes: {colour: yellow}}
    letter_5: {type: letter, aliases: [envelope], attributes: {colour: white}}
  facts:
    - robot_at(loading_bay)
    - cargo_empty
    - "mail_at(parcel_1, counter)"
    - "mail_at(parcel_2, counter)"
    - "mail_at(parcel_3, sorting_room)"
    - "mail_at(parcel_4, sorting_room)"
    - "mail_at(letter_1, sorting_room)"
    - "mail_at(letter_2, sorting_room)"
    - "mail_at(letter_3, counter)"
    - "mail_at(letter_4, counter)"
    - "mail_at(letter_5, counter)"
    - "bound_for(parcel_3, east_bin)"
    - "bound_for(parcel_2, west_bin)"
    - "bound_for(letter_3, south_bin)"
    - "bound_for(letter_4, west_bin)"
    - "bound_for(letter_5, north_bin)"
    - "van_at(van_1, bay_1)"
    - "van_at(van_2, bay_2)"
    - public_area(counter)
    - "works_at(maria, counter)"
    - "works_at(tom, sorting_room)"
    - "waiting_at(lee, counter)"
    - "waiting_at(ahmed, counter)"
    - "po_box_in(box_101, po_boxes)"
    - "po_box_in(box_102, po_boxes)"
    - "po_box_in(box_103, po_boxes)"
