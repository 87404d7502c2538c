# A ski-rental shop robot: a mobile base with one arm and gripper, a boot dryer mounted on the
# base, a wax iron and a speaker. It drives between the rental counter, the ski racks, the boot
# wall, the workshop bench, the helmet shelf and the locker room, fetches and hands out kit,
# tunes skis at the bench (bindings, wax, edges), dries boots, labels lockers and talks to people.
name: skirental
description: A ski-rental shop robot that fetches and hands out skis, boots, poles and helmets, tunes skis at the workshop bench, dries boots, labels lockers and tells staff and customers things.

types:
  place: {description: a spot in the shop the robot can drive to}
  bench: {parent: place, description: a workbench where skis are tuned}
  gear: {description: a piece of rental kit the robot can carry}
  skis: {parent: gear, description: a pair of skis}
  boots: {parent: gear, description: a pair of ski boots}
  poles: {parent: gear, description: a pair of ski poles}
  helmet: {parent: gear, description: a ski helmet}
  person: {description: someone in the shop}
  customer: {parent: person, description: a customer renting kit}
  staff: {parent: person, description: a member of the shop staff}
  locker: {description: a locker in the locker room}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  item_at: {args: [gear, place], description: the gear lies at the place}
  person_at: {args: [person, place], description: the person is at the place}
  locker_in: {args: [locker, place], description: the locker is in the place}
  holding: {args: [gear], description: the robot holds the gear in its gripper}
  hand_empty: {description: the gripper is empty}
  arm_folded: {description: the arm is folded down over the base}
  iron_hot: {description: the wax iron is switched on and hot}
  on_dryer: {args: [boots], description: the boots sit on the robot's boot dryer}
  wet: {args: [boots], description: the boots are wet inside}
  dried_for: {args: [boots, int], description: the boots have had a drying cycle of this many minutes}
  waxed: {args: [skis], description: the skis have a fresh coat of wax}
  sharpened: {args: [skis], description: the edges of the skis have been sharpened}
  din_set: {args: [skis, float], description: the bindings of the skis are set to this DIN release value}
  handed_to: {args: [gear, customer], description: the gear has been handed to the customer}
  name_tag: {args: [locker, text], description: the locker carries a name tag with the name}
  told: {args: [person, text], description: the robot has told the person the message}
  announced: {args: [text], description: the robot has made the announcement over its speaker}

capabilities:
  - name: drive_to
    description: Drives the base to a place in the shop; the arm must be folded while driving.
    parameters:
      destination: place
      speed: {type: float, min: 1, max: 6, default: 4, description: kilometres per hour}
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), arm_folded, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [locomotion]
    invoke: {ros_action: skirental/drive_to}
    phrases: ["go to the {destination}", "drive to the {destination}"]

  - name: fold_arm
    description: Folds the arm down over the base for driving.
    preconditions: [not arm_folded]
    effects: [arm_folded]
    tags: [arm]
    invoke: {ros_action: skirental/fold_arm}
    phrases: ["fold the arm", "stow the arm"]

  - name: unfold_arm
    description: Unfolds the arm so that it can grasp and work.
    preconditions: [arm_folded]
    effects: [not arm_folded]
    tags: [arm]
    invoke: {ros_action: skirental/unfold_arm}
    phrases: ["unfold the arm", "extend the arm"]

  - name: pick_up
    description: Picks up a piece of gear at the robot's place with the gripper.
    parameters:
      gear: gear
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_at(gear, at)", hand_empty, not arm_folded]
    effects: [holding(gear), not hand_empty, "not item_at(gear, at)"]
    tags: [manipulation]
    invoke: {ros_action: skirental/pick_up}
    phrases: ["pick up the {gear}", "take the {gear}"]

  - name: put_down
    description: Puts the held gear down at the robot's place.
    parameters:
      gear: gear
      place: place
    preconditions: [holding(gear), robot_at(place), not arm_folded]
    effects: ["item_at(gear, place)", hand_empty, not holding(gear)]
    tags: [manipulation]
    invoke: {ros_action: skirental/put_down}
    phrases: ["put the {gear} down", "put the {gear} on the {place}", "leave the {gear} at the {place}"]

  - name: hand_over
    description: Hands the held gear to a customer standing at the robot's place.
    parameters:
      gear: gear
      customer: customer
      at: {type: place, planning_only: true}
    preconditions: [holding(gear), robot_at(at), "person_at(customer, at)", not arm_folded]
    effects: ["handed_to(gear, customer)", hand_empty, not holding(gear)]
    tags: [manipulation, service]
    invoke: {ros_action: skirental/hand_over}
    phrases: ["give the {gear} to {customer}", "hand {customer} the {gear}"]

  - name: load_dryer
    description: Sets the held boots on the robot's boot dryer.
    parameters:
      boots: boots
    preconditions: [holding(boots), not arm_folded]
    effects: [on_dryer(boots), hand_empty, not holding(boots)]
    tags: [drying]
    invoke: {ros_action: skirental/load_dryer}
    phrases: ["load the {boots} onto the boot dryer", "hang the {boots} on the dryer"]

  - name: unload_dryer
    description: Takes boots off the robot's boot dryer into the gripper.
    parameters:
      boots: boots
    preconditions: [on_dryer(boots), hand_empty, not arm_folded]
    effects: [holding(boots), not hand_empty, not on_dryer(boots)]
    tags: [drying]
    invoke: {ros_action: skirental/unload_dryer}
    phrases: ["take the {boots} off the dryer", "unload the {boots} from the dryer"]

  - name: dry_boots
    description: Runs the boot dryer on the boots that sit on it for a number of minutes.
    parameters:
      boots: boots
      minutes: {type: int, min: 5, max: 120, default: 30, description: minutes}
    preconditions: [on_dryer(boots)]
    effects: ["dried_for(boots, minutes)", not wet(boots)]
    tags: [drying]
    invoke: {ros_action: skirental/dry_boots}
    phrases: ["dry the {boots} for {minutes} minutes", "dry the {boots}"]

  - name: heat_iron
    description: Switches the wax iron on and heats it to a temperature.
    parameters:
      temperature: {type: int, min: 100, max: 160, default: 130, description: degrees Celsius}
    preconditions: [not iron_hot]
    effects: [iron_hot]
    tags: [workshop]
    invoke: {ros_service: skirental/heat_iron}
    phrases: ["heat the wax iron to {temperature} degrees", "heat up the iron", "turn on the wax iron"]

  - name: switch_off_iron
    description: Switches the wax iron off.
    preconditions: [iron_hot]
    effects: [not iron_hot]
    tags: [workshop]
    invoke: {ros_service: skirental/switch_off_iron}
    phrases: ["switch off the wax iron", "turn the iron off"]

  - name: wax_skis
    description: Hot-waxes skis lying on the workshop bench with the heated wax iron.
    parameters:
      skis: skis
      wax: {type: text, choices: [cold, universal, warm], default: universal, description: the wax for the snow temperature}
      at: {type: bench, planning_only: true}
    preconditions: [robot_at(at), "item_at(skis, at)", iron_hot, not arm_folded]
    effects: [waxed(skis)]
    tags: [workshop]
    invoke: {ros_action: skirental/wax_skis}
    phrases: ["wax the {skis}", "wax the {skis} with {wax} wax"]

  - name: sharpen_skis
    description: Sharpens the edges of skis lying on the workshop bench to a side edge angle.
    parameters:
      skis: skis
      angle: {type: int, min: 85, max: 90, default: 88, description: side edge angle in degrees}
      at: {type: bench, planning_only: true}
    preconditions: [robot_at(at), "item_at(skis, at)", not arm_folded]
    effects: [sharpened(skis)]
    tags: [workshop]
    invoke: {ros_action: skirental/sharpen_skis}
    phrases: ["sharpen the {skis}", "sharpen the edges of the {skis} to {angle} degrees"]

  - name: adjust_bindings
    description: Adjusts the bindings of skis lying on the workshop bench to a DIN release value.
    parameters:
      skis: skis
      din: {type: float, min: 0.75, max: 12, description: DIN release value}
      at: {type: bench, planning_only: true}
    preconditions: [robot_at(at), "item_at(skis, at)", not arm_folded]
    effects: ["din_set(skis, din)"]
    tags: [workshop]
    invoke: {ros_action: skirental/adjust_bindings}
    phrases: ["adjust the bindings on the {skis} to DIN {din}", "set the DIN on the {skis} to {din}"]

  - name: label_locker
    description: Sticks a name label on a locker; the robot must be in the locker's room.
    parameters:
      locker: locker
      name: {type: text, description: the name to print on the label}
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "locker_in(locker, at)", not arm_folded]
    effects: ["name_tag(locker, name)"]
    tags: [service]
    invoke: {ros_action: skirental/label_locker}
    phrases: ["label {locker} with {name}", "put the name {name} on {locker}"]

  - name: tell
    description: Tells a person at the robot's place a message.
    parameters:
      person: person
      message: {type: text, description: what to tell them}
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "person_at(person, at)"]
    effects: ["told(person, message)"]
    tags: [speech]
    invoke: {ros_service: skirental/tell}
    phrases: ["tell {person} {message}", "let {person} know {message}"]

  - name: announce
    description: Makes an announcement over the robot's speaker to the whole shop.
    parameters:
      message: {type: text, description: the announcement}
    effects: [announced(message)]
    tags: [speech]
    invoke: {ros_service: skirental/announce}
    phrases: ["announce {message}", "say {message} over the speaker"]

world:
  objects:
    rental_counter: {type: place, aliases: [counter, front desk]}
    ski_racks: {type: place, aliases: [ski rack, racks]}
    boot_wall: {type: place}
    workshop_bench: {type: bench, aliases: [workshop, bench, tuning bench]}
    helmet_shelf: {type: place, aliases: [shelf]}
    locker_room: {type: place, aliases: [changing room]}
    red_skis: {type: skis, aliases: [Rossignols], attributes: {colour: red, brand: Rossignol, length: 150 cm, customer: anna}}
    blue_skis: {type: skis, aliases: [Atomics], attributes: {colour: blue, brand: Atomic, length: 170 cm, customer: ben}}
    yellow_skis: {type: skis, attributes: {colour: yellow, brand: Head, length: 120 cm}}
    black_boots: {type: boots, attributes: {colour: black, size: "27"}}
    white_boots: {type: boots, attributes: {colour: white, size: "24"}}
    grey_boots: {type: boots, attributes: {colour: grey, size: "26"}}
    long_poles: {type: poles, attributes: {colour: silver, length: long}}
    short_poles: {type: poles, attributes: {colour: orange, length: short}}
    white_helmet: {type: helmet, attributes: {colour: white, size: small}}
    red_helmet: {type: helmet, attributes: {colour: red, size: medium}}
    black_helmet: {type: helmet, attributes: {colour: black, size: large}}
    anna: {type: customer}
    ben: {type: customer}
    julia: {type: staff, description: works the rental counter}
    marco: {type: staff, description: the ski technician}
    locker_1: locker
    locker_2: locker
    locker_3: locker
  facts:
    - robot_at(rental_counter)
    - arm_folded
    - hand_empty
    - "item_at(red_skis, ski_racks)"
    - "item_at(blue_skis, ski_racks)"
    - "item_at(yellow_skis, workshop_bench)"
    - "item_at(black_boots, boot_wall)"
    - "item_at(white_boots, boot_wall)"
    - "item_at(grey_boots, rental_counter)"
    - wet(grey_boots)
    - "item_at(long_poles, ski_racks)"
    - "item_at(short_poles, ski_racks)"
    - "item_at(white_helmet, helmet_shelf)"
    - "item_at(red_helmet, helmet_shelf)"
    - "item_at(black_helmet, rental_counter)"
    - "person_at(anna, rental_counter)"
    - "person_at(ben, rental_counter)"
    - "person_at(julia, rental_counter)"
    - "person_at(marco, workshop_bench)"
    - "locker_in(locker_1, locker_room)"
    - "locker_in(locker_2, locker_room)"
    - "locker_in(locker_3, locker_room)"
