# A dental-clinic assistant robot: a mobile cart with a small arm, an instrument tray, a suction
# unit, a UV steriliser drawer, a card printer and a screen. It drives between the three
# surgeries, the sterilisation room, the store room, reception and the waiting room.
name: dental
description: A dental-clinic assistant cart that fetches and returns instrument kits and materials, sterilises kits in its UV drawer, sets chair heights, switches operating lights and suction, prints appointment cards and passes on messages.

types:
  location: {description: a place in the clinic the robot can drive to}
  surgery: {parent: location, description: a treatment room with a dental chair and an operating light}
  room: {parent: location, description: "a room that is not a surgery: sterilisation, store, reception, waiting room"}
  item: {description: something the robot can carry on its instrument tray}
  kit: {parent: item, description: a cassette of dental instruments}
  material: {parent: item, description: a dental material or consumable}
  chair: {description: a dental chair}
  light: {description: an operating light above a dental chair}
  person: {description: someone in the clinic}
  dentist: {parent: person, description: a dentist}
  nurse: {parent: person, description: a dental nurse}
  receptionist: {parent: person, description: the receptionist}
  patient: {parent: person, description: a patient}

predicates:
  robot_at: {args: [location], description: the robot is at the location}
  item_at: {args: [item, location], description: the item is at the location}
  on_tray: {args: [item], description: "the item is on the robot's instrument tray"}
  arm_folded: {description: "the robot's arm is folded away, as it must be for driving"}
  drawer_open: {description: "the robot's UV steriliser drawer is open"}
  in_steriliser: {args: [kit], description: "the kit is inside the robot's steriliser drawer"}
  used: {args: [kit], description: the kit has been used and is dirty}
  sterile: {args: [kit], description: the kit is sterile}
  cycle_minutes: {args: [kit, int], description: "the kit's steriliser cycle ran for that many minutes"}
  cycle_temperature: {args: [kit, float], description: "the kit's steriliser cycle ran at that temperature in degrees Celsius"}
  chair_in: {args: [chair, surgery], description: the chair stands in the surgery}
  chair_height: {args: [chair, int], description: the chair is set to that height in centimetres}
  light_in: {args: [light, surgery], description: the operating light hangs in the surgery}
  light_on: {args: [light], description: the operating light is on}
  suction_running: {description: "the robot's suction unit is running"}
  person_at: {args: [person, location], description: the person is at the location}
  told: {args: [person, text], description: the person has been told the message}
  card_printed: {args: [text], description: an appointment card with the text has been printed}
  shown: {args: [text], description: "the text is shown on the robot's screen"}

capabilities:
  - name: drive_to
    description: Drives the cart to a place in the clinic. The arm must be folded and the drawer closed.
    parameters:
      destination: location
      speed: {type: float, min: 0.2, max: 1.2, default: 0.6, description: metres per second}
      from: {type: location, planning_only: true, description: where the robot is before it drives}
    preconditions: [robot_at(from), arm_folded, not drawer_open, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [locomotion]
    invoke: {ros_action: dental/drive_to}
    phrases: ["go to the {destination}", "drive to {destination}", "move to the {destination}"]

  - name: fold_arm
    description: Folds the arm away against the cart. The suction must be off.
    preconditions: [not suction_running]
    effects: [arm_folded]
    tags: [arm]
    invoke: {ros_action: dental/fold_arm}
    phrases: ["fold the arm", "retract the arm", "put the arm away"]

  - name: unfold_arm
    description: Unfolds the arm so it can reach.
    effects: [not arm_folded]
    tags: [arm]
    invoke: {ros_action: dental/unfold_arm}
    phrases: ["unfold the arm", "extend the arm"]

  - name: pick_up
    description: Picks up an item where the robot is and puts it on the instrument tray.
    parameters:
      item: item
      at: {type: location, planning_only: true, description: where the item and the robot are}
    preconditions: [robot_at(at), "item_at(item, at)", not arm_folded]
    effects: [on_tray(item), "not item_at(item, at)"]
    tags: [arm]
    invoke: {ros_action: dental/pick_up}
    phrases: ["pick up the {item}", "take the {item}", "get the {item}"]

  - name: set_down
    description: Sets an item from the tray down where the robot is.
    parameters:
      item: item
      place: location
    preconditions: [on_tray(item), robot_at(place), not arm_folded]
    effects: ["item_at(item, place)", not on_tray(item)]
    tags: [arm]
    invoke: {ros_action: dental/set_down}
    phrases: ["put the {item} down", "set down the {item}", "leave the {item} in the {place}"]

  - name: open_drawer
    description: Opens the UV steriliser drawer.
    effects: [drawer_open]
    tags: [steriliser]
    invoke: {ros_service: dental/open_drawer}
    phrases: ["open the drawer", "open the steriliser drawer"]

  - name: close_drawer
    description: Closes the UV steriliser drawer.
    effects: [not drawer_open]
    tags: [steriliser]
    invoke: {ros_service: dental/close_drawer}
    phrases: ["close the drawer", "close the steriliser"]

  - name: load_steriliser
    description: Moves a kit from the tray into the open steriliser drawer.
    parameters:
      kit: kit
    preconditions: [on_tray(kit), drawer_open, not arm_folded]
    effects: [in_steriliser(kit), not on_tray(kit)]
    tags: [steriliser, arm]
    invoke: {ros_action: dental/load_steriliser}
    phrases: ["put the {kit} in the steriliser", "load the {kit} into the drawer"]

  - name: unload_steriliser
    description: Takes a kit out of the open steriliser drawer and puts it on the tray.
    parameters:
      kit: kit
    preconditions: [in_steriliser(kit), drawer_open, not arm_folded]
    effects: [on_tray(kit), not in_steriliser(kit)]
    tags: [steriliser, arm]
    invoke: {ros_action: dental/unload_steriliser}
    phrases: ["take the {kit} out of the steriliser", "unload the {kit}"]

  - name: sterilise
    description: Runs a UV and heat cycle on a kit in the closed steriliser drawer.
    parameters:
      kit: kit
      minutes: {type: int, min: 5, max: 60, default: 20, description: minutes}
      temperature: {type: float, min: 60, max: 135, default: 121, description: degrees Celsius}
    preconditions: [in_steriliser(kit), not drawer_open]
    effects: [sterile(kit), not used(kit), "cycle_minutes(kit, minutes)", "cycle_temperature(kit, temperature)"]
    cost: 3
    tags: [steriliser]
    invoke: {ros_action: dental/sterilise}
    phrases: ["sterilise the {kit} for {minutes} minutes at {temperature} degrees", "sterilise the {kit}", "run the steriliser on the {kit}"]

  - name: set_chair_height
    description: Raises or lowers a dental chair to a height in centimetres.
    parameters:
      chair: chair
      height: {type: int, min: 40, max: 90, description: centimetres}
      at: {type: surgery, planning_only: true, description: the surgery the chair is in}
    preconditions: [robot_at(at), "chair_in(chair, at)"]
    effects: ["chair_height(chair, height)"]
    tags: [surgery]
    invoke: {ros_service: dental/set_chair_height}
    phrases: ["set the {chair} to {height} cm", "raise the {chair} to {height} cm", "lower the {chair} to {height} cm"]

  - name: switch_light_on
    description: Switches an operating light on.
    parameters:
      light: light
      at: {type: surgery, planning_only: true}
    preconditions: [robot_at(at), "light_in(light, at)"]
    effects: [light_on(light)]
    tags: [surgery]
    invoke: {ros_service: dental/light_on}
    phrases: ["switch on the {light}", "turn on the {light}", "switch the {light} on"]

  - name: switch_light_off
    description: Switches an operating light off.
    parameters:
      light: light
      at: {type: surgery, planning_only: true}
    preconditions: [robot_at(at), "light_in(light, at)"]
    effects: [not light_on(light)]
    tags: [surgery]
    invoke: {ros_service: dental/light_off}
    phrases: ["switch off the {light}", "turn off the {light}"]

  - name: suction_on
    description: Starts the suction unit at a chair. The arm must be unfolded.
    parameters:
      at: {type: surgery, planning_only: true}
    preconditions: [robot_at(at), not arm_folded]
    effects: [suction_running]
    tags: [surgery]
    invoke: {ros_service: dental/suction_on}
    phrases: ["switch on the suction", "start the suction", "turn the suction on"]

  - name: suction_off
    description: Stops the suction unit.
    effects: [not suction_running]
    tags: [surgery]
    invoke: {ros_service: dental/suction_off}
    phrases: ["switch off the suction", "stop the suction"]

  - name: print_card
    description: Prints an appointment card with a text on the cart's card printer.
    parameters:
      text: {type: text, description: the text of the appointment card}
    effects: [card_printed(text)]
    tags: [office]
    invoke: {ros_service: dental/print_card}
    phrases: ["print an appointment card saying {text}", "print a card with {text}"]

  - name: tell
    description: Tells a person a message by voice. The robot must be where the person is.
    parameters:
      person: person
      message: {type: text, description: the message}
      at: {type: location, planning_only: true}
    preconditions: [robot_at(at), "person_at(person, at)"]
    effects: ["told(person, message)"]
    tags: [speech]
    invoke: {ros_service: dental/tell}
    phrases: ["tell the {person} {message}", "tell {person} that {message}", "let {person} know {message}"]

  - name: show_on_screen
    description: Shows a message on the cart's screen.
    parameters:
      message: {type: text, description: the message to show}
    effects: [shown(message)]
    tags: [screen]
    invoke: {ros_service: dental/show}
    phrases: ["show {message} on the screen", "display {message}"]

world:
  objects:
    surgery_1: {type: surgery}
    surgery_2: {type: surgery}
    surgery_3: {type: surgery}
    sterilisation_room: {type: room, aliases: [steri room, decontamination room, decon room]}
    store_room: {type: room, aliases: [store, stock room, stores]}
    reception: {type: room, aliases: [reception desk, front desk]}
    waiting_room: {type: room, aliases: [waiting area]}
    chair_1: {type: chair, aliases: [dental chair]}
    chair_2: {type: chair, aliases: [dental chair]}
    chair_3: {type: chair, aliases: [dental chair]}
    light_1: {type: light, aliases: [operating light, lamp]}
    light_2: {type: light, aliases: [operating light, lamp]}
    light_3: {type: light, aliases: [operating light, lamp]}
    exam_kit_blue: {type: kit, aliases: [exam kit, examination kit], attributes: {colour: blue, kind: exam kit}}
    exam_kit_green: {type: kit, aliases: [exam kit, examination kit], attributes: {colour: green, kind: exam kit}}
    extraction_kit: {type: kit, aliases: [forceps kit], attributes: {colour: red}}
    scaling_kit: {type: kit, aliases: [hygiene kit, scaler kit], attributes: {colour: yellow}}
    crown_kit: {type: kit, aliases: [crown and bridge kit], attributes: {colour: orange}}
    implant_kit: {type: kit, aliases: [implant cassette], attributes: {colour: black}}
    filling_kit: {type: kit, aliases: [restorative kit], attributes: {colour: white}}
    root_canal_kit: {type: kit, aliases: [endo kit], attributes: {colour: purple}}
    composite: {type: material, aliases: [composite resin, filling material]}
    alginate: {type: material, aliases: [impression material]}
    gauze: {type: material, aliases: [gauze pads, gauze swabs]}
    anaesthetic: {type: material, aliases: [local anaesthetic, anaesthetic cartridges, lidocaine]}
    gloves_small: {type: material, aliases: [gloves, box of gloves], attributes: {size: small}}
    gloves_large: {type: material, aliases: [gloves, box of gloves], attributes: {size: large}}
    dr_patel: {type: dentist, aliases: [Patel]}
    dr_moreau: {type: dentist, aliases: [Moreau]}
    nurse_kim: {type: nurse, aliases: [Kim]}
    nurse_ali: {type: nurse, aliases: [Ali]}
    sam: {type: receptionist}
    mr_jones: {type: patient}
    ms_garcia: {type: patient}
    mrs_okafor: {type: patient}
  facts:
    - robot_at(sterilisation_room)
    - "chair_in(chair_1, surgery_1)"
    - "chair_in(chair_2, surgery_2)"
    - "chair_in(chair_3, surgery_3)"
    - "light_in(light_1, surgery_1)"
    - "light_in(light_2, surgery_2)"
    - "light_in(light_3, surgery_3)"
    - light_on(light_1)
    - light_on(light_2)
    - "item_at(exam_kit_blue, store_room)"
    - "item_at(exam_kit_green, surgery_3)"
    - "item_at(extraction_kit, surgery_1)"
    - "item_at(scaling_kit, surgery_2)"
    - "item_at(crown_kit, surgery_3)"
    - "item_at(implant_kit, sterilisation_room)"
    - "item_at(filling_kit, store_room)"
    - "item_at(root_canal_kit, store_room)"
    - "item_at(composite, store_room)"
    - "item_at(alginate, store_room)"
    - "item_at(gauze, store_room)"
    - "item_at(anaesthetic, store_room)"
    - "item_at(gloves_small, store_room)"
    - "item_at(gloves_large, store_room)"
    - sterile(exam_kit_blue)
    - sterile(exam_kit_green)
    - sterile(filling_kit)
    - sterile(root_canal_kit)
    - used(extraction_kit)
    - used(scaling_kit)
    - used(crown_kit)
    - used(implant_kit)
    - "person_at(dr_patel, surgery_1)"
    - "person_at(dr_moreau, surgery_2)"
    - "person_at(nurse_kim, sterilisation_room)"
    - "person_at(nurse_ali, surgery_3)"
    - "person_at(sam, reception)"
    - "person_at(mr_jones, waiting_room)"
    - "person_at(ms_garcia, waiting_room)"
    - "person_at(mrs_okafor, surgery_1)"
