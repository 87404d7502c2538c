# An office assistant robot: it drives between the two wings, the meeting rooms, the desks of
# the staff and the service rooms, collects parcels and letters in the mail room and delivers
# them, books meeting rooms, works the projectors and blinds, prints documents, makes coffee
# and reminds people of things.
name: office
description: An office assistant robot that delivers mail to desks, books meeting rooms, switches projectors, raises and lowers blinds, prints documents, makes coffee and reminds staff.

types:
  place: {description: somewhere the robot can drive to}
  wing: {parent: place, description: a wing of the office floor with its corridor}
  room: {parent: place, description: a room with a door}
  meeting_room: {parent: room, description: a bookable meeting room with a projector and blinds}
  service_room: {parent: room, description: "the mail room, the print room or the kitchenette"}
  desk: {parent: place, description: the desk of one employee}
  employee: {description: a person who works in the office}
  item: {description: something the robot can carry in its basket}
  mail: {parent: item, description: a piece of post}
  parcel: {parent: mail}
  letter: {parent: mail}
  document: {description: a file the printer can print}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  in_wing: {args: [place, wing], description: the place is in the wing}
  desk_of: {args: [employee, desk], description: the desk belongs to the employee}
  item_at: {args: [item, place], description: the item lies at the place}
  carrying: {args: [item], description: the item is in the robot's basket}
  addressed_to: {args: [mail, employee], description: the mail is for the employee}
  sent_by: {args: [mail, employee], description: the mail was sent by the employee}
  delivered: {args: [item, employee], description: the item has been handed to the employee}
  booked: {args: [meeting_room, int, int], description: "the room is booked from the hour for that many minutes"}
  projector_on: {args: [meeting_room], description: the projector of the room is on}
  blinds_up: {args: [meeting_room], description: the blinds of the room are up}
  paper_loaded: {description: the printer has paper}
  printed: {args: [document, int], description: the document has been printed in that many copies}
  coffee_ready: {args: [text], description: the robot carries a freshly made drink of that kind}
  coffee_served: {args: [employee, text], description: the employee has been served the drink}
  reminded: {args: [employee, text], description: the employee has been reminded of the message}

constants:
  print_room: service_room
  kitchenette: service_room

capabilities:
  - name: go_to
    description: Drives to a wing, room, desk or the reception.
    parameters:
      destination: place
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    tags: [locomotion]
    invoke: {ros_action: office/go_to}
    phrases: ["go to {destination}", "drive to {destination}", "move to {destination}"]

  - name: pick_up
    description: Takes an item lying at the robot's place into the basket.
    parameters:
      item: item
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_at(item, at)"]
    effects: [carrying(item), "not item_at(item, at)"]
    tags: [manipulation]
    invoke: {ros_action: office/pick_up}
    phrases: ["pick up {item}", "collect {item}"]

  - name: deliver
    description: Hands a carried item to an employee at the employee's desk.
    parameters:
      item: item
      recipient: employee
      at: {type: desk, planning_only: true}
    preconditions: [carrying(item), robot_at(at), "desk_of(recipient, at)"]
    effects: ["delivered(item, recipient)", not carrying(item)]
    tags: [manipulation, mail]
    invoke: {ros_action: office/deliver}
    phrases: ["deliver {item} to {recipient}", "give {item} to {recipient}"]

  - name: put_down
    description: Leaves a carried item at the robot's place.
    parameters:
      item: item
      location: place
    preconditions: [carrying(item), robot_at(location)]
    effects: ["item_at(item, location)", not carrying(item)]
    tags: [manipulation]
    invoke: {ros_action: office/put_down}

  - name: book_room
    description: Books a meeting room in the calendar from a start hour for a number of minutes.
    parameters:
      room: meeting_room
      start: {type: int, min: 7, max: 19, description: "start hour of the day, 24-hour clock"}
      minutes: {type: int, min: 15, max: 240, default: 60, description: duration in minutes}
    effects: ["booked(room, start, minutes)"]
    tags: [calendar]
    invoke: {ros_service: office/book_room}
    phrases: ["book {room} at {start} for {minutes} minutes", "reserve {room}"]

  - name: turn_on_projector
    description: Switches on the projector of the meeting room the robot is in.
    parameters:
      room: meeting_room
    preconditions: [robot_at(room), not projector_on(room)]
    effects: [projector_on(room)]
    tags: [rooms]
    invoke: {ros_service: office/turn_on_projector}
    phrases: ["turn on the projector in {room}", "switch on the projector in {room}"]

  - name: turn_off_projector
    description: Switches off the projector of the meeting room the robot is in.
    parameters:
      room: meeting_room
    preconditions: [robot_at(room), projector_on(room)]
    effects: [not projector_on(room)]
    tags: [rooms]
    invoke: {ros_service: office/turn_off_projector}
    phrases: ["turn off the projector in {room}", "switch off the projector in {room}"]

  - name: raise_blinds
    description: Raises the blinds of the meeting room the robot is in.
    parameters:
      room: meeting_room
    preconditions: [robot_at(room), not blinds_up(room)]
    effects: [blinds_up(room)]
    tags: [rooms]
    invoke: {ros_service: office/raise_blinds}
    phrases: ["raise the blinds in {room}", "open the blinds in {room}"]

  - name: lower_blinds
    description: Lowers the blinds of the meeting room the robot is in.
    parameters:
      room: meeting_room
    preconditions: [robot_at(room), blinds_up(room)]
    effects: [not blinds_up(room)]
    tags: [rooms]
    invoke: {ros_service: office/lower_blinds}
    phrases: ["lower the blinds in {room}", "close the blinds in {room}"]

  - name: refill_paper
    description: Loads a ream of paper into the printer in the print room.
    preconditions: [robot_at(print_room), not paper_loaded]
    effects: [paper_loaded]
    tags: [printing]
    invoke: {ros_action: office/refill_paper}

  - name: print_document
    description: Prints copies of a document on the printer in the print room.
    parameters:
      document: document
      copies: {type: int, min: 1, max: 50, default: 1, description: number of copies}
    preconditions: [robot_at(print_room), paper_loaded]
    effects: ["printed(document, copies)"]
    tags: [printing]
    invoke: {ros_service: office/print_document}
    phrases: ["print {copies} copies of {document}", "print {document}"]

  - name: make_coffee
    description: Makes a hot drink at the coffee machine in the kitchenette and puts it on the robot's tray.
    parameters:
      drink: {type: text, choices: [espresso, americano, latte, cappuccino], default: americano}
    preconditions: [robot_at(kitchenette)]
    effects: [coffee_ready(drink)]
    tags: [kitchen]
    invoke: {ros_action: office/make_coffee}
    phrases: ["make a {drink}", "make an {drink}", "brew a {drink}"]

  - name: serve_coffee
    description: Brings a drink made earlier to an employee at the employee's desk.
    parameters:
      recipient: employee
      drink: {type: text, choices: [espresso, americano, latte, cappuccino]}
      at: {type: desk, planning_only: true}
    preconditions: [coffee_ready(drink), robot_at(at), "desk_of(recipient, at)"]
    effects: ["coffee_served(recipient, drink)", not coffee_ready(drink)]
    tags: [kitchen]
    invoke: {ros_action: office/serve_coffee}

  - name: remind
    description: Goes to an employee's desk and says a reminder to them.
    parameters:
      employee: employee
      message: {type: text, description: what to remind them of}
      at: {type: desk, planning_only: true}
    preconditions: [robot_at(at), "desk_of(employee, at)"]
    effects: ["reminded(employee, message)"]
    tags: [speech]
    invoke: {ros_service: office/remind}
    phrases: ["remind {employee} to {message}", "remind {employee} that {message}"]

world:
  objects:
    reception: {type: place, aliases: [front desk, lobby, entrance]}
    east_wing: {type: wing, aliases: [east side]}
    west_wing: {type: wing, aliases: [west side]}
    mail_room: {type: service_room, aliases: [mailroom, post room]}
    print_room: {type: service_room, aliases: [printer, copy room, printer room]}
    kitchenette: {type: service_room, aliases: [kitchen, coffee machine, coffee corner]}
    room_1: {type: meeting_room, aliases: [boardroom, meeting room], attributes: {seats: "12", size: large}}
    room_2: {type: meeting_room, aliases: [meeting room], attributes: {seats: "6", size: medium}}
    room_3: {type: meeting_room, aliases: [huddle room, meeting room], attributes: {seats: "4", size: small}}
    desk_4: {type: desk, aliases: [desk], attributes: {owner: tom}}
    desk_7: {type: desk, aliases: [desk], attributes: {owner: sara}}
    desk_9: {type: desk, aliases: [desk], attributes: {owner: patel}}
    desk_12: {type: desk, aliases: [desk], attributes: {owner: lena}}
    desk_15: {type: desk, aliases: [desk], attributes: {owner: chris_w}}
    desk_16: {type: desk, aliases: [desk], attributes: {owner: chris_m}}
    tom: {type: employee, aliases: [tom baker], attributes: {team: sales}}
    sara: {type: employee, aliases: [sara lopez], attributes: {team: design}}
    patel: {type: employee, aliases: [anil patel, doctor patel], attributes: {team: research}}
    lena: {type: employee, aliases: [lena fischer], attributes: {team: finance}}
    chris_w: {type: employee, aliases: [chris, chris wong], attributes: {team: finance}}
    chris_m: {type: employee, aliases: [chris, chris miller], attributes: {team: sales}}
    parcel_1: {type: parcel, aliases: [parcel, package, box], attributes: {size: large, sender: Acme Supplies, recipient: tom}}
    parcel_2: {type: parcel, aliases: [parcel, package], attributes: {size: small, sender: Bookworld, recipient: sara}}
    letter_1: {type: letter, aliases: [letter, envelope], attributes: {colour: white, sender: patel, recipient: lena}}
    letter_2: {type: letter, aliases: [letter, envelope], attributes: {colour: brown, sender: City Bank, recipient: chris_w}}
    agenda: {type: document, aliases: [meeting agenda]}
    budget_report: {type: document, aliases: [budget, report, budget report]}
    floor_plan: {type: document, aliases: [floor plan, plan]}
  facts:
    - robot_at(reception)
    - "in_wing(room_1, east_wing)"
    - "in_wing(room_2, west_wing)"
    - "in_wing(room_3, west_wing)"
    - "in_wing(desk_4, east_wing)"
    - "in_wing(desk_7, east_wing)"
    - "in_wing(desk_15, east_wing)"
    - "in_wing(desk_9, west_wing)"
    - "in_wing(desk_12, west_wing)"
    - "in_wing(desk_16, west_wing)"
    - "in_wing(mail_room, east_wing)"
    - "in_wing(print_room, west_wing)"
    - "in_wing(kitchenette, east_wing)"
    - "desk_of(tom, desk_4)"
    - "desk_of(sara, desk_7)"
    - "desk_of(patel, desk_9)"
    - "desk_of(lena, desk_12)"
    - "desk_of(chris_w, desk_15)"
    - "desk_of(chris_m, desk_16)"
    - "item_at(parcel_1, mail_room)"
    - "item_at(parcel_2, mail_room)"
    - "item_at(letter_1, mail_room)"
    - "item_at(letter_2, reception)"
    - "addressed_to(parcel_1, tom)"
    - "addressed_to(parcel_2, sara)"
    - "addressed_to(letter_1, lena)"
    - "addressed_to(letter_2, chris_w)"
    - "sent_by(letter_1, patel)"
    - projector_on(room_2)
    - blinds_up(room_1)
    - blinds_up(room_3)
