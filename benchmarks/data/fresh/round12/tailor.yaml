# A tailor's shop robot: a mobile manipulator with one gripper that fetches garments, fabric
# and sewing supplies, works the shop's sewing machine (thread, presser foot, hems, buttons),
# presses garments at the ironing board, steams them on a mannequin, pins labelled tags on
# them, takes customers' measurements and hands finished work to the customers.
name: tailor
description: A tailor's shop robot that carries garments and supplies, sews hems and buttons on the sewing machine, presses, steams, labels, measures customers and hands them their garments.

types:
  place: {description: a spot in the shop the robot can drive to}
  fitting_room: {parent: place, description: a curtained fitting room where a customer tries on clothes}
  mannequin: {parent: place, description: a dress form garments are hung on for steaming}
  item: {description: a thing the robot can carry in its gripper}
  garment: {parent: item, description: a piece of clothing brought in for alterations}
  spool: {parent: item, description: a spool of sewing thread}
  button: {parent: item, description: a button that can be sewn onto a garment}
  fabric_roll: {parent: item, description: a roll of fabric}
  customer: {description: a person who brought clothes to the shop}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  item_at: {args: [item, place], description: the item lies or hangs at the place}
  holding: {args: [item], description: the robot holds the item in its gripper}
  gripper_empty: {description: the robot's gripper is empty}
  customer_at: {args: [customer, place], description: the customer is waiting at the place}
  with_customer: {args: [garment, customer], description: the garment has been handed to the customer}
  measured: {args: [customer], description: the customer's measurements have been taken}
  threaded: {args: [spool], description: the sewing machine is threaded with the spool}
  presser_foot_down: {description: the presser foot of the sewing machine is lowered}
  hemmed: {args: [garment, int], description: the garment has been hemmed shorter by that many centimetres}
  sewn_on: {args: [button, garment], description: the button has been sewn onto the garment}
  pressed: {args: [garment, int], description: the garment has been pressed with the iron at that many degrees}
  steamed: {args: [garment, int], description: the garment has been steamed for that many minutes}
  labelled: {args: [garment, text], description: a tag with the text is pinned to the garment}
  told: {args: [customer, text], description: the robot has told the customer the message}

constants:
  sewing_machine: place
  ironing_board: place

capabilities:
  - name: go_to
    description: Drives the robot to a place in the shop.
    parameters:
      destination: place
      from: {type: place, planning_only: true, description: where the robot is before it drives}
    preconditions: [robot_at(from), from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    tags: [locomotion]
    invoke: {ros_action: tailor/navigate}
    phrases: ["go to the {destination}", "drive to the {destination}", "head over to the {destination}"]

  - name: pick_up
    description: Picks up an item at the robot's place with the empty gripper.
    parameters:
      item: item
      at: {type: place, planning_only: true, description: where the item and the robot are}
    preconditions: [robot_at(at), "item_at(item, at)", gripper_empty]
    effects: [holding(item), not gripper_empty, "not item_at(item, at)"]
    tags: [manipulation]
    invoke: {ros_action: tailor/pick}
    phrases: ["pick up the {item}", "grab the {item}", "take the {item}"]

  - name: put_down
    description: Puts the held item down at the robot's place, or hangs it there.
    parameters:
      item: item
      place: place
    preconditions: [holding(item), robot_at(place)]
    effects: ["item_at(item, place)", gripper_empty, not holding(item)]
    tags: [manipulation]
    invoke: {ros_action: tailor/place}
    phrases: ["put the {item} on the {place}", "hang the {item} on the {place}", "put down the {item}"]

  - name: hand_over
    description: Hands the held garment to a customer at the robot's place.
    parameters:
      garment: garment
      customer: customer
      at: {type: place, planning_only: true, description: where the robot and the customer are}
    preconditions: [holding(garment), robot_at(at), "customer_at(customer, at)"]
    effects: ["with_customer(garment, customer)", gripper_empty, not holding(garment)]
    tags: [manipulation, service]
    invoke: {ros_action: tailor/hand_over}
    phrases: ["give the {garment} to {customer}", "hand the {garment} to {customer}"]

  - name: measure
    description: Takes a customer's measurements with the robot's tape; needs the empty gripper.
    parameters:
      customer: customer
      at: {type: place, planning_only: true, description: where the robot and the customer are}
    preconditions: [robot_at(at), "customer_at(customer, at)", gripper_empty]
    effects: [measured(customer)]
    tags: [service]
    invoke: {ros_action: tailor/measure}
    phrases: ["measure {customer}", "take the measurements of {customer}"]

  - name: thread_machine
    description: Threads the sewing machine with the held spool, with the presser foot raised; the old spool comes out into the gripper.
    parameters:
      spool: spool
      old: {type: spool, planning_only: true, description: the spool the machine is threaded with}
    preconditions: [holding(spool), threaded(old), spool != old, robot_at(sewing_machine), not presser_foot_down]
    effects: [threaded(spool), not threaded(old), holding(old), not holding(spool)]
    tags: [sewing]
    invoke: {ros_action: tailor/thread_machine}
    phrases: ["thread the machine with the {spool}", "load the {spool} into the machine", "change the thread to the {spool}"]

  - name: lower_presser_foot
    description: Lowers the presser foot of the sewing machine.
    preconditions: [robot_at(sewing_machine), not presser_foot_down]
    effects: [presser_foot_down]
    tags: [sewing]
    invoke: {ros_service: tailor/presser_foot_down}
    phrases: ["lower the presser foot", "put the presser foot down"]

  - name: raise_presser_foot
    description: Raises the presser foot of the sewing machine.
    preconditions: [robot_at(sewing_machine), presser_foot_down]
    effects: [not presser_foot_down]
    tags: [sewing]
    invoke: {ros_service: tailor/presser_foot_up}
    phrases: ["raise the presser foot", "lift the presser foot"]

  - name: hem
    description: Hems a garment lying at the sewing machine, shortening it by a length in centimetres.
    parameters:
      garment: garment
      length: {type: int, min: 1, max: 20, description: centimetres}
      thread: {type: spool, planning_only: true, description: the spool the machine is threaded with}
    preconditions: [robot_at(sewing_machine), "item_at(garment, sewing_machine)", presser_foot_down, threaded(thread)]
    effects: ["hemmed(garment, length)"]
    tags: [sewing]
    invoke: {ros_action: tailor/hem}
    phrases: ["hem the {garment} by {length} cm", "shorten the {garment} by {length} centimetres", "take up the {garment} by {length} cm"]

  - name: sew_on_button
    description: Sews the held button onto a garment lying at the sewing machine.
    parameters:
      button: button
      garment: garment
      thread: {type: spool, planning_only: true, description: the spool the machine is threaded with}
    preconditions: [holding(button), robot_at(sewing_machine), "item_at(garment, sewing_machine)", presser_foot_down, threaded(thread)]
    effects: ["sewn_on(button, garment)", gripper_empty, not holding(button)]
    tags: [sewing]
    invoke: {ros_action: tailor/sew_button}
    phrases: ["sew the {button} onto the {garment}", "attach the {button} to the {garment}"]

  - name: press
    description: Presses a garment lying on the ironing board with the iron at a temperature in degrees.
    parameters:
      garment: garment
      temperature: {type: int, min: 80, max: 230, description: degrees}
    preconditions: [robot_at(ironing_board), "item_at(garment, ironing_board)", gripper_empty]
    effects: ["pressed(garment, temperature)"]
    tags: [finishing]
    invoke: {ros_action: tailor/press}
    phrases: ["press the {garment} at {temperature} degrees", "iron the {garment} at {temperature} degrees"]

  - name: steam
    description: Steams a garment hanging on a mannequin with the hand steamer for a number of minutes.
    parameters:
      garment: garment
      minutes: {type: int, min: 1, max: 30, description: minutes}
      at: {type: mannequin, planning_only: true, description: the mannequin the garment hangs on}
    preconditions: [robot_at(at), "item_at(garment, at)", gripper_empty]
    effects: ["steamed(garment, minutes)"]
    tags: [finishing]
    invoke: {ros_action: tailor/steam}
    phrases: ["steam the {garment} for {minutes} minutes"]

  - name: label
    description: Writes a text on a tag and pins the tag to a garment at the robot's place.
    parameters:
      garment: garment
      text: {type: text, description: the words written on the tag}
      at: {type: place, planning_only: true, description: where the garment and the robot are}
    preconditions: [robot_at(at), "item_at(garment, at)", gripper_empty]
    effects: ["labelled(garment, text)"]
    tags: [finishing]
    invoke: {ros_action: tailor/label}
    phrases: ["label the {garment} {text}", "tag the {garment} with {text}", "pin a tag saying {text} on the {garment}"]

  - name: tell
    description: Says a message aloud to a customer at the robot's place.
    parameters:
      customer: customer
      message: {type: text, description: the message to say}
      at: {type: place, planning_only: true, description: where the robot and the customer are}
    preconditions: [robot_at(at), "customer_at(customer, at)"]
    effects: ["told(customer, message)"]
    tags: [service, speech]
    invoke: {ros_service: tailor/say}
    phrases: ["tell {customer} {message}", "let {customer} know {message}"]

world:
  objects:
    counter: {type: place, aliases: [front counter]}
    garment_rack: {type: place, aliases: [clothes rail]}
    thread_rack: {type: place, aliases: [thread shelf]}
    button_drawer: {type: place}
    fabric_shelf: {type: place}
    cutting_table: {type: place}
    sewing_machine: {type: place, aliases: [machine, sewing table]}
    ironing_board: {type: place, aliases: [ironing station]}
    fitting_room_1: fitting_room
    fitting_room_2: fitting_room
    mannequin_1: {type: mannequin, aliases: [dress form], attributes: {size: large}}
    mannequin_2: {type: mannequin, aliases: [dress form], attributes: {size: small}}
    okafor: {type: customer, aliases: [mrs okafor], description: a customer trying on her dress in fitting room 1}
    lee: {type: customer, aliases: [mr lee], description: a customer waiting at the counter}
    priya: {type: customer, aliases: [priya shah], description: a customer in fitting room 2}
    green_dress: {type: garment, attributes: {kind: dress, colour: green, customer: okafor}}
    ivory_gown: {type: garment, attributes: {kind: gown, colour: ivory, customer: okafor}}
    navy_trousers: {type: garment, attributes: {kind: trousers, colour: navy, customer: lee}}
    grey_jacket: {type: garment, attributes: {kind: jacket, colour: grey, customer: lee}}
    white_shirt: {type: garment, attributes: {kind: shirt, colour: white, customer: lee}}
    blue_shirt: {type: garment, attributes: {kind: shirt, colour: blue, customer: priya}}
    black_coat: {type: garment, attributes: {kind: coat, colour: black, customer: priya}}
    white_spool: {type: spool, attributes: {colour: white}}
    black_spool: {type: spool, attributes: {colour: black}}
    red_spool: {type: spool, attributes: {colour: red}}
    grey_spool: {type: spool, attributes: {colour: grey}}
    small_black_button: {type: button, attributes: {colour: black, size: small}}
    large_black_button: {type: button, attributes: {colour: black, size: large}}
    red_button: {type: button, attributes: {colour: red, size: small}}
    brass_button: {type: button, attributes: {colour: gold, size: medium, material: brass}}
    wool_roll: {type: fabric_roll, attributes: {colour: grey, material: wool}}
    linen_roll: {type: fabric_roll, attributes: {colour: white, material: linen}}
    silk_roll: {type: fabric_roll, attributes: {colour: teal, material: silk}}
  facts:
    - robot_at(counter)
    - gripper_empty
    - threaded(white_spool)
    - "customer_at(okafor, fitting_room_1)"
    - "customer_at(lee, counter)"
    - "customer_at(priya, fitting_room_2)"
    - "item_at(green_dress, garment_rack)"
    - "item_at(ivory_gown, mannequin_1)"
    - "item_at(navy_trousers, garment_rack)"
    - "item_at(grey_jacket, garment_rack)"
    - "item_at(white_shirt, ironing_board)"
    - "item_at(blue_shirt, garment_rack)"
    - "item_at(black_coat, sewing_machine)"
    - "item_at(black_spool, thread_rack)"
    - "item_at(red_spool, thread_rack)"
    - "item_at(grey_spool, thread_rack)"
    - "item_at(small_black_button, button_drawer)"
    - "item_at(large_black_button, button_drawer)"
    - "item_at(red_button, button_drawer)"
    - "item_at(brass_button, button_drawer)"
    - "item_at(wool_roll, cutting_table)"
    - "item_at(linen_roll, fabric_shelf)"
    - "item_at(silk_roll, fabric_shelf)"
