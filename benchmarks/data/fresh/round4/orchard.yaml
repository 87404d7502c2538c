# An orchard and packing-shed robot: an all-terrain base with a picking arm and a soft gripper,
# a bin trailer for crates, a sprayer with a tank measured in litres, a camera for ripeness and
# grading, and a horn. It drives along the numbered rows to the packing shed and the tool store.
name: orchard
description: An all-terrain orchard robot that drives between numbered rows, the packing shed and the tool store, picks fruit into crates on its bin trailer, sprays rows, checks insect traps, and grades, weighs, labels and stacks crates in the packing shed.

types:
  place: {parent: object, description: a place the robot can drive to}
  row: {parent: place, description: a numbered row of fruit trees}
  shed: {parent: place, description: "the packing shed with the scale, the label printer and the pallets"}
  store: {parent: place, description: the tool store where the sprayer tank is filled}
  crate: {parent: object, description: a picking crate for fruit}
  fruit: {parent: object, description: the fruit of one variety growing in a row}
  trap: {parent: object, description: an insect trap hanging in a row}
  pallet: {parent: object, description: a pallet that full crates are stacked on}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  arm_folded: {description: the picking arm is folded in for driving}
  lid_open: {description: the lid of the sprayer tank is open}
  tank_filled: {description: the sprayer tank is filled with spray mix}
  tank_litres: {args: [float], description: the sprayer tank was filled with this many litres}
  horn_sounded: {description: the robot has sounded its horn}
  crate_at: {args: [crate, place], description: the crate stands on the ground at the place}
  on_trailer: {args: [crate], description: the crate is on the robot's bin trailer}
  crate_empty: {args: [crate], description: the crate has no fruit in it}
  in_crate: {args: [fruit, crate], description: the fruit has been picked into the crate}
  grows_in: {args: [fruit, row], description: the fruit grows on the trees of the row}
  ripeness_known: {args: [fruit], description: the camera has checked how ripe the fruit is}
  graded: {args: [crate, text], description: the fruit in the crate has been graded by size or by colour}
  weight_recorded: {args: [crate], description: the weight of the crate in kg has been recorded}
  labelled: {args: [crate, text], description: the crate carries a printed label with this text}
  pallet_in: {args: [pallet, place], description: the pallet stands at the place}
  on_pallet: {args: [crate, pallet], description: the crate is stacked on the pallet}
  trap_in: {args: [trap, row], description: the trap hangs in the row}
  trap_checked: {args: [trap], description: the trap has been checked and its catch counted}
  row_sprayed: {args: [row], description: the trees of the row have been sprayed}
  dose_applied: {args: [row, float], description: the row was sprayed at this dose in ml per tree}
  report_sent: {args: [text], description: the grower has received a report with this message}

capabilities:
  - name: drive_to
    description: Drives the base to a row, the packing shed or the tool store. The arm must be folded.
    parameters:
      destination: place
      speed: {type: float, min: 1, max: 12, default: 6, description: kilometres per hour}
      from: {type: place, planning_only: true, description: where the robot is before it drives}
    preconditions: [robot_at(from), arm_folded, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [locomotion]
    phrases: ["drive to {destination}", "go to {destination}", "head to {destination}"]

  - name: fold_arm
    description: Folds the picking arm in so the robot can drive.
    preconditions: [not arm_folded]
    effects: [arm_folded]
    tags: [arm]
    phrases: ["fold the arm", "tuck the arm in", "stow the arm"]

  - name: unfold_arm
    description: Unfolds the picking arm for work.
    preconditions: [arm_folded]
    effects: [not arm_folded]
    tags: [arm]
    phrases: ["unfold the arm", "extend the arm"]

  - name: load_crate
    description: Lifts a crate at the robot's place onto the bin trailer with the arm.
    parameters:
      crate: crate
      at: {type: place, planning_only: true, description: where the crate and the robot are}
    preconditions: [robot_at(at), "crate_at(crate, at)", not arm_folded]
    effects: [on_trailer(crate), "not crate_at(crate, at)"]
    tags: [arm, trailer]
    phrases: ["load {crate}", "load {crate} onto the trailer", "put {crate} on the trailer"]

  - name: unload_crate
    description: Sets a crate from the bin trailer down on the ground at the robot's place.
    parameters:
      crate: crate
      place: place
    preconditions: [on_trailer(crate), robot_at(place), not arm_folded]
    effects: ["crate_at(crate, place)", not on_trailer(crate)]
    tags: [arm, trailer]
    phrases: ["unload {crate}", "unload {crate} at {place}", "put {crate} down at {place}"]

  - name: check_ripeness
    description: Photographs the fruit on the trees with the camera and checks how ripe it is.
    parameters:
      fruit: fruit
      at: {type: row, planning_only: true}
    preconditions: [robot_at(at), "grows_in(fruit, at)"]
    effects: [ripeness_known(fruit)]
    tags: [camera]
    phrases: ["check the ripeness of {fruit}", "check how ripe {fruit} are"]

  - name: pick_fruit
    description: Picks the ripe fruit of a row with the soft gripper into an empty crate on the trailer.
    parameters:
      fruit: fruit
      crate: crate
      at: {type: row, planning_only: true}
    preconditions: [robot_at(at), "grows_in(fruit, at)", ripeness_known(fruit), on_trailer(crate), crate_empty(crate), not arm_folded]
    effects: ["in_crate(fruit, crate)", not crate_empty(crate), not weight_recorded(crate)]
    tags: [arm, harvest]
    phrases: ["pick {fruit} into {crate}", "harvest {fruit} into {crate}"]

  - name: grade_crate
    description: Grades the fruit in a crate in the packing shed by size or by colour with the camera.
    parameters:
      crate: crate
      by: {type: text, choices: [size, colour], default: size, description: what the fruit is graded by}
      at: {type: shed, planning_only: true}
    preconditions: [robot_at(at), "crate_at(crate, at)", not crate_empty(crate)]
    effects: ["graded(crate, by)"]
    tags: [camera, packing]
    phrases: ["grade {crate}", "grade {crate} by {by}", "sort {crate} by {by}"]

  - name: weigh_crate
    description: Weighs a crate on the scale of the packing shed and records its weight in kg.
    parameters:
      crate: crate
      at: {type: shed, planning_only: true}
    preconditions: [robot_at(at), "crate_at(crate, at)"]
    effects: [weight_recorded(crate)]
    tags: [packing]
    phrases: ["weigh {crate}", "put {crate} on the scale"]

  - name: label_crate
    description: Prints a label with a text and sticks it on a crate in the packing shed.
    parameters:
      crate: crate
      text: {type: text, description: the text printed on the label}
      at: {type: shed, planning_only: true}
    preconditions: [robot_at(at), "crate_at(crate, at)", not arm_folded]
    effects: ["labelled(crate, text)"]
    tags: [arm, packing]
    phrases: ["label {crate} {text}", "stick a label saying {text} on {crate}"]

  - name: stack_crate
    description: Stacks a weighed crate onto a pallet in the packing shed.
    parameters:
      crate: crate
      pallet: pallet
      at: {type: shed, planning_only: true}
    preconditions: [robot_at(at), "crate_at(crate, at)", "pallet_in(pallet, at)", weight_recorded(crate), not arm_folded]
    effects: ["on_pallet(crate, pallet)"]
    tags: [arm, packing]
    phrases: ["stack {crate} on {pallet}", "stack {crate}"]

  - name: open_lid
    description: Opens the lid of the sprayer tank.
    preconditions: [not lid_open]
    effects: [lid_open]
    tags: [sprayer]
    phrases: ["open the tank lid", "open the lid"]

  - name: close_lid
    description: Closes the lid of the sprayer tank.
    preconditions: [lid_open]
    effects: [not lid_open]
    tags: [sprayer]
    phrases: ["close the tank lid", "close the lid"]

  - name: fill_tank
    description: Fills the sprayer tank with spray mix at the tool store. The lid must be open.
    parameters:
      litres: {type: float, min: 20, max: 400, default: 400, description: litres of spray mix}
      at: {type: store, planning_only: true}
    preconditions: [robot_at(at), lid_open]
    effects: [tank_filled, tank_litres(litres)]
    tags: [sprayer]
    phrases: ["fill the tank", "fill the tank with {litres} litres"]

  - name: spray_row
    description: Sprays every tree of a row at a dose in ml per tree. The tank must be filled and its lid closed.
    parameters:
      row: row
      dose: {type: float, min: 5, max: 1000, default: 50, description: millilitres per tree}
    preconditions: [robot_at(row), tank_filled, not lid_open]
    effects: [row_sprayed(row), "dose_applied(row, dose)"]
    tags: [sprayer]
    phrases: ["spray {row}", "spray {row} at {dose} ml per tree"]

  - name: check_trap
    description: Checks an insect trap in a row and counts its catch.
    parameters:
      trap: trap
      at: {type: row, planning_only: true}
    preconditions: [robot_at(at), "trap_in(trap, at)"]
    effects: [trap_checked(trap)]
    tags: [camera, pests]
    phrases: ["check {trap}", "inspect {trap}"]

  - name: sound_horn
    description: Sounds the horn to warn pickers nearby.
    parameters:
      seconds: {type: float, min: 0.5, max: 10, default: 1, description: seconds}
    effects: [horn_sounded]
    tags: [signal]
    phrases: ["sound the horn", "honk"]

  - name: notify_grower
    description: Sends the grower a report message on their phone.
    parameters:
      message: {type: text, description: the report sent to the grower}
    effects: [report_sent(message)]
    tags: [report]
    phrases: ["report {message} to the grower", "tell the grower {message}", "send the grower {message}"]

world:
  objects:
    row_1: {type: row}
    row_2: {type: row}
    row_3: {type: row}
    row_4: {type: row}
    packing_shed: {type: shed, aliases: [shed, packhouse]}
    tool_store: {type: store, aliases: [store]}
    pallet_1: {type: pallet, aliases: [pallet]}
    crate_1: {type: crate, attributes: {colour: green, size: large}}
    crate_2: {type: crate, attributes: {colour: blue, size: large}}
    crate_3: {type: crate, attributes: {colour: red, size: small}}
    crate_4: {type: crate, attributes: {colour: green, size: small}}
    crate_5: {type: crate, attributes: {colour: yellow, size: large}}
    gala_apples: {type: fruit, aliases: [galas, gala apples, apples], attributes: {kind: apple, variety: gala, colour: red}}
    granny_smith_apples: {type: fruit, aliases: [granny smiths, apples], attributes: {kind: apple, variety: granny smith, colour: green}}
    conference_pears: {type: fruit, aliases: [pears], attributes: {kind: pear, variety: conference}}
    victoria_plums: {type: fruit, aliases: [plums], attributes: {kind: plum, variety: victoria, colour: purple}}
    trap_1: {type: trap, aliases: [moth trap], attributes: {colour: yellow, pest: codling moth}}
    trap_2: {type: trap, aliases: [moth trap], attributes: {colour: white, pest: codling moth}}
    trap_3: {type: trap, aliases: [fly trap], attributes: {colour: yellow, pest: fruit fly}}
  facts:
    - robot_at(packing_shed)
    - arm_folded
    - "crate_at(crate_1, packing_shed)"
    - on_trailer(crate_2)
    - "crate_at(crate_3, packing_shed)"
    - "crate_at(crate_4, row_2)"
    - "crate_at(crate_5, packing_shed)"
    - crate_empty(crate_1)
    - crate_empty(crate_2)
    - crate_empty(crate_4)
    - "in_crate(gala_apples, crate_3)"
    - "in_crate(conference_pears, crate_5)"
    - "grows_in(gala_apples, row_1)"
    - "grows_in(granny_smith_apples, row_2)"
    - "grows_in(conference_pears, row_3)"
    - "grows_in(victoria_plums, row_4)"
    - "trap_in(trap_1, row_1)"
    - "trap_in(trap_2, row_3)"
    - "trap_in(trap_3, row_3)"
    - "pallet_in(pallet_1, packing_shed)"
