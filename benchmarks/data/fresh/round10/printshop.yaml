# A mobile helper robot in a copy and print shop: it sends jobs to the printers, feeds them
# paper from the stockroom, carries prints to the finishing machines (laminator, binding
# machine, electric guillotine), prints till receipts and hands finished work to customers
# waiting at the front counter. It drives only with its arm lowered into travel position;
# every pick, put, load or hand-over lifts the arm again.
name: printshop
description: A print shop robot that drives between printers, finishing machines, the stockroom and the counter, prints and finishes documents, loads paper and serves customers.

types:
  place: {parent: object, description: a spot in the shop the robot can drive to}
  machine: {parent: place, description: a powered machine the robot operates standing at it}
  printer: {parent: machine, description: a printer that takes print jobs over the network}
  item: {parent: object, description: something the robot can carry in its gripper}
  document: {parent: item, description: "a print job and, once printed, its printed copies"}
  ream: {parent: item, description: a pack or roll of paper stock}
  person: {parent: object, description: a customer of the shop}
  order: {parent: object, description: a customer's order at the till}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  item_at: {args: [item, place], description: the item lies at the place}
  holding: {args: [item], description: the robot holds the item in its gripper}
  gripper_empty: {description: the robot's gripper is empty}
  arm_lowered: {description: the robot's arm is lowered into its travel position}
  powered: {args: [machine], description: the machine is switched on}
  loaded: {args: [ream, printer], description: the paper stock is loaded in the printer's tray}
  can_print: {args: [printer, document], description: the printer handles the document's paper size and colour}
  printed: {args: [document], description: the document has been printed}
  copies_printed: {args: [document, int], description: that many copies of the document were printed}
  laminated: {args: [item], description: the item has been laminated}
  bound: {args: [document], description: the document has been bound}
  binding_style: {args: [document, text], description: the document was bound in this style}
  trimmed: {args: [document], description: the document has been trimmed on the guillotine}
  cut_to: {args: [document, int], description: the document was trimmed to this width in millimetres}
  receipt_printed: {args: [order], description: the till receipt for the order has been printed}
  handed: {args: [item, person], description: the robot has handed the item to the person}
  person_at: {args: [person, place], description: the person is waiting at the place}
  said: {args: [text], description: the robot has said the message aloud}

constants:
  counter: place
  laminator: machine
  binder: machine
  guillotine: machine

capabilities:
  - name: drive_to
    description: Drives the robot to a place in the shop. The arm must be lowered first.
    parameters:
      destination: place
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), arm_lowered, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [mobility]
    invoke: {ros_action: printshop/drive}
    phrases: ["drive to the {destination}", "go to the {destination}", "head over to the {destination}"]

  - name: lower_arm
    description: Lowers the arm into its travel position so the robot may drive.
    effects: [arm_lowered]
    tags: [arm]
    invoke: {ros_action: printshop/arm_travel_pose}
    phrases: ["lower your arm", "put your arm down", "stow your arm"]

  - name: pick_up
    description: Picks up an item at the robot's place with the empty gripper.
    parameters:
      item: item
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_at(item, at)", gripper_empty]
    effects: [holding(item), not gripper_empty, "not item_at(item, at)", not arm_lowered]
    tags: [manipulation]
    invoke: {ros_action: printshop/pick}
    phrases: ["pick up the {item}", "grab the {item}", "collect the {item}"]

  - name: put_down
    description: Puts the held item down at the robot's place.
    parameters:
      item: item
      place: place
    preconditions: [holding(item), robot_at(place)]
    effects: ["item_at(item, place)", gripper_empty, not holding(item), not arm_lowered]
    tags: [manipulation]
    invoke: {ros_action: printshop/place}
    phrases: ["put the {item} on the {place}", "leave the {item} at the {place}", "drop off the {item} at the {place}"]

  - name: load_paper
    description: Loads the held paper stock into the tray of the printer the robot stands at.
    parameters:
      ream: ream
      printer: printer
    preconditions: [holding(ream), robot_at(printer)]
    effects: ["loaded(ream, printer)", not holding(ream), gripper_empty, not arm_lowered]
    tags: [manipulation, printing]
    invoke: {ros_action: printshop/load_tray}
    phrases: ["load the {ream} into the {printer}", "refill the {printer} with the {ream}"]

  - name: print_job
    description: Sends a document to a printer that is on and has paper; the prints come out in its tray.
    parameters:
      document: document
      printer: printer
      copies: {type: int, min: 1, max: 500, default: 1, description: number of copies}
      mode: {type: text, choices: [colour, greyscale], default: colour, description: colour mode}
      paper: {type: ream, planning_only: true, description: the stock in the printer's tray}
    preconditions: [powered(printer), "loaded(paper, printer)", "can_print(printer, document)", not printed(document)]
    effects: [printed(document), "copies_printed(document, copies)", "item_at(document, printer)"]
    tags: [printing]
    invoke: {ros_service: printshop/submit_job}
    phrases: ["print the {document} on the {printer}", "print {copies} copies of the {document}", "run off the {document}"]

  - name: switch_on
    description: Switches on the machine the robot stands at.
    parameters:
      machine: machine
    preconditions: [robot_at(machine)]
    effects: [powered(machine)]
    tags: [machines]
    invoke: {ros_action: printshop/press_power}
    phrases: ["switch on the {machine}", "turn on the {machine}", "power up the {machine}"]

  - name: switch_off
    description: Switches off the machine the robot stands at.
    parameters:
      machine: machine
    preconditions: [robot_at(machine)]
    effects: [not powered(machine)]
    tags: [machines]
    invoke: {ros_action: printshop/press_power}
    phrases: ["switch off the {machine}", "turn off the {machine}", "shut down the {machine}"]

  - name: laminate
    description: Feeds the held item through the laminator, which must be on.
    parameters:
      item: item
    preconditions: [robot_at(laminator), holding(item), powered(laminator)]
    effects: [laminated(item)]
    tags: [finishing]
    invoke: {ros_action: printshop/laminate}
    phrases: ["laminate the {item}", "seal the {item} in plastic"]

  - name: bind
    description: Binds the held document on the binding machine, which must be on.
    parameters:
      document: document
      style: {type: text, choices: [spiral, comb, thermal], default: spiral, description: binding style}
    preconditions: [robot_at(binder), holding(document), powered(binder)]
    effects: [bound(document), "binding_style(document, style)"]
    tags: [finishing]
    invoke: {ros_action: printshop/bind}
    phrases: ["bind the {document}", "bind the {document} with {style} binding"]

  - name: trim
    description: Trims the held document to a width on the electric guillotine, which must be on.
    parameters:
      document: document
      width: {type: int, min: 20, max: 450, default: 210, description: width in millimetres}
    preconditions: [robot_at(guillotine), holding(document), powered(guillotine)]
    effects: [trimmed(document), "cut_to(document, width)"]
    tags: [finishing]
    invoke: {ros_action: printshop/guillotine}
    phrases: ["trim the {document} to {width} mm", "cut the {document} down to {width} millimetres", "trim the {document}"]

  - name: print_receipt
    description: Prints the till receipt for an order at the counter.
    parameters:
      order: order
    preconditions: [robot_at(counter)]
    effects: [receipt_printed(order)]
    tags: [till]
    invoke: {ros_service: printshop/till_receipt}
    phrases: ["print the receipt for the {order}", "print a receipt for {order}"]

  - name: hand_over
    description: Hands the held item to a customer waiting where the robot is.
    parameters:
      item: item
      customer: person
      at: {type: place, planning_only: true}
    preconditions: [holding(item), robot_at(at), "person_at(customer, at)"]
    effects: ["handed(item, customer)", not holding(item), gripper_empty, not arm_lowered]
    tags: [service]
    invoke: {ros_action: printshop/hand_over}
    phrases: ["hand the {item} to {customer}", "give the {item} to {customer}", "hand over the {item}"]

  - name: announce
    description: Says a message aloud through the shop speaker.
    parameters:
      message: {type: text, description: the words to say}
    effects: [said(message)]
    tags: [speech]
    invoke: {ros_service: printshop/speak}
    phrases: ["say {message}", "announce {message}", "call out {message}"]

world:
  objects:
    counter: {type: place, aliases: [front counter, till]}
    stockroom: {type: place, aliases: [stock room, back room]}
    pickup_shelf: {type: place, aliases: [collection shelf, pickup shelf]}
    printer_1: {type: printer, aliases: [laser printer], attributes: {colour: grey, output: mono}}
    printer_2: {type: printer, aliases: [colour printer], attributes: {colour: white, output: colour}}
    printer_3: {type: printer, aliases: [plotter, large format printer], attributes: {colour: black, output: large format}}
    laminator: {type: machine}
    binder: {type: machine, aliases: [binding machine]}
    guillotine: {type: machine, aliases: [cutter, paper cutter]}
    flyers: {type: document, aliases: [flyer, leaflets], attributes: {customer: ana}}
    invitations: {type: document, aliases: [wedding invitations], attributes: {customer: ana}}
    thesis: {type: document, aliases: [dissertation], attributes: {customer: okafor}}
    business_cards: {type: document, aliases: [cards], attributes: {customer: okafor}}
    gig_poster: {type: document, aliases: [poster, concert poster], attributes: {colour: red, customer: priya}}
    yoga_poster: {type: document, aliases: [poster], attributes: {colour: green, customer: priya}}
    sale_poster: {type: document, aliases: [poster], attributes: {colour: yellow, customer: luca}}
    banner: {type: document, attributes: {customer: priya}}
    lunch_menu: {type: document, aliases: [menu], attributes: {size: small, customer: luca}}
    dinner_menu: {type: document, aliases: [menu], attributes: {size: large, customer: luca}}
    price_list: {type: document, aliases: [price sign], description: the shop's own price list for the wall}
    ream_1: {type: ream, aliases: [paper], attributes: {size: A4, colour: white, weight: 80 gsm}}
    ream_2: {type: ream, aliases: [paper], attributes: {size: A4, colour: white, weight: 80 gsm}}
    ream_3: {type: ream, aliases: [paper], attributes: {size: A4, colour: white, weight: 120 gsm}}
    ream_4: {type: ream, aliases: [paper], attributes: {size: A4, colour: yellow, weight: 80 gsm}}
    ream_5: {type: ream, aliases: [paper, card stock], attributes: {size: A3, colour: grey, kind: card}}
    roll_1: {type: ream, aliases: [paper roll], attributes: {size: A1, colour: white, kind: roll}}
    ana: {type: person, aliases: [Ana Silva, Ms Silva]}
    okafor: {type: person, aliases: [Mr Okafor, Daniel Okafor]}
    luca: {type: person, aliases: [Luca Romano], description: owns the cafe across the road}
    priya: {type: person, aliases: [Priya Nair]}
    order_101: {type: order, attributes: {customer: ana}}
    order_102: {type: order, attributes: {customer: okafor}}
    order_103: {type: order, attributes: {customer: priya}}
  facts:
    - robot_at(counter)
    - gripper_empty
    - powered(printer_1)
    - powered(printer_2)
    - powered(binder)
    - "loaded(ream_1, printer_1)"
    - "loaded(roll_1, printer_3)"
    - "item_at(ream_2, stockroom)"
    - "item_at(ream_3, stockroom)"
    - "item_at(ream_4, stockroom)"
    - "item_at(ream_5, stockroom)"
    - "item_at(thesis, printer_1)"
    - "item_at(dinner_menu, printer_2)"
    - "item_at(business_cards, printer_2)"
    - "item_at(gig_poster, printer_3)"
    - "item_at(yoga_poster, printer_3)"
    - "item_at(sale_poster, printer_3)"
    - "item_at(lunch_menu, pickup_shelf)"
    - "item_at(price_list, counter)"
    - printed(thesis)
    - printed(dinner_menu)
    - printed(business_cards)
    - printed(gig_poster)
    - printed(yoga_poster)
    - printed(sale_poster)
    - printed(lunch_menu)
    - printed(price_list)
    - "can_print(printer_2, flyers)"
    - "can_print(printer_1, invitations)"
    - "can_print(printer_2, invitations)"
    - "can_print(printer_3, banner)"
    - "can_print(printer_1, thesis)"
    - "can_print(printer_2, business_cards)"
    - "can_print(printer_2, lunch_menu)"
    - "can_print(printer_2, dinner_menu)"
    - "can_print(printer_3, gig_poster)"
    - "can_print(printer_3, yoga_poster)"
    - "can_print(printer_3, sale_poster)"
    - "can_print(printer_1, price_list)"
    - "person_at(ana, counter)"
    - "person_at(okafor, counter)"
    - "person_at(luca, counter)"
