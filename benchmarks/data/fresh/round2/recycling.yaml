# A sorting robot in a recycling depot: a mobile manipulator with a suction gripper on a folding
# arm, a material scanner, a warning beacon and an electromagnet under its chassis. It picks items
# off the sorting belt, the tipping floor or out of the wrong bin, sorts them into the bin for their
# material, runs the baler, weighs and labels bales, sweeps loose steel scrap with its magnet and
# makes announcements over its loudspeaker.
name: recycling
description: A depot sorting robot that drives between the belt, the bins, the baler and the dispatch bay, scans and sorts waste items into bins by material, compacts, weighs and labels bales, and has a warning beacon, a magnet and a loudspeaker.

types:
  place: {parent: object, description: a place on the depot floor the robot can drive to}
  area: {parent: place, description: an open floor area such as the belt side or the tipping floor}
  baler: {parent: area, description: the baling press with its platform scale}
  bin: {parent: place, description: a sorting bin that takes one material}
  item: {parent: object, description: a piece of waste the robot can pick up with its suction gripper}
  bale: {parent: object, description: "a bale of one material, too heavy for the robot to lift"}
  material: {parent: object, description: a recycling material}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  item_at: {args: [item, place], description: "the item lies at the place (on the belt, on the floor or in a bin)"}
  holding: {args: [item], description: the suction gripper holds the item}
  gripper_empty: {description: the suction gripper holds nothing}
  arm_folded: {description: the robot's arm is folded in against the chassis for driving}
  scanned: {args: [item], description: the item has been scanned and its material identified}
  made_of: {args: [item, material], description: the item is made of the material}
  accepts: {args: [bin, material], description: the bin takes items of the material}
  bale_at: {args: [bale, area], description: the bale stands at the area}
  compacted: {args: [bale], description: the bale has been pressed in the baler}
  bale_height: {args: [bale, int], description: the bale was pressed to this height in millimetres}
  weighed: {args: [bale], description: the bale's weight has been measured and recorded}
  labelled: {args: [bale, text], description: the bale carries a printed label with the text}
  beacon_on: {description: the robot's orange warning beacon is on}
  magnet_on: {description: the robot's electromagnet is switched on}
  swept: {args: [area], description: the area's floor has been swept clear of loose steel scrap}
  announced: {args: [text], description: the robot has announced the message over its loudspeaker}
  waited: {args: [float], description: the robot has waited that many seconds}
  speed_limit: {args: [float], description: the robot's driving speed is capped at this many metres per second}

capabilities:
  - name: drive_to
    description: Drives the robot to a place on the depot floor. The arm must be folded.
    parameters:
      destination: place
      speed: {type: float, min: 0.1, max: 1.5, default: 0.8, description: metres per second}
      from: {type: place, planning_only: true, description: where the robot is before it drives}
    preconditions: [robot_at(from), arm_folded, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [locomotion]
    invoke: {ros_action: sorter/drive_to}
    phrases: ["drive to the {destination}", "go to the {destination}", "move to the {destination}"]

  - name: fold_arm
    description: Folds the arm in against the chassis so the robot can drive.
    effects: [arm_folded]
    tags: [arm]
    invoke: {ros_action: sorter/fold_arm}
    phrases: ["fold the arm", "fold your arm", "tuck your arm in"]

  - name: unfold_arm
    description: Unfolds the arm so the gripper can reach items and bales.
    effects: [not arm_folded]
    tags: [arm]
    invoke: {ros_action: sorter/unfold_arm}
    phrases: ["unfold the arm", "unfold your arm"]

  - name: scan_item
    description: Scans an item at the robot's place with the material scanner to identify what it is made of. Needed before sorting it.
    parameters:
      item: item
      at: {type: place, planning_only: true, description: where the robot and the item are}
    preconditions: [robot_at(at), "item_at(item, at)"]
    effects: [scanned(item)]
    tags: [perception]
    invoke: {ros_action: sorter/scan}
    phrases: ["scan the {item}", "check what the {item} is made of"]

  - name: pick_item
    description: Picks up an item at the robot's place with the suction gripper. The arm must be unfolded and the gripper empty.
    parameters:
      item: item
      at: {type: place, planning_only: true, description: where the robot and the item are}
    preconditions: [robot_at(at), "item_at(item, at)", gripper_empty, not arm_folded]
    effects: [holding(item), not gripper_empty, "not item_at(item, at)"]
    tags: [manipulation]
    invoke: {ros_action: sorter/pick}
    phrases: ["pick up the {item}", "pick the {item} off the belt", "grab the {item}"]

  - name: sort_item
    description: Drops the held item into the bin for its material. The item must have been scanned and the robot must be at the bin.
    parameters:
      item: item
      bin: bin
      material: {type: material, planning_only: true, description: what the item is made of}
    preconditions: [holding(item), robot_at(bin), scanned(item), "made_of(item, material)", "accepts(bin, material)", not arm_folded]
    effects: ["item_at(item, bin)", gripper_empty, not holding(item)]
    tags: [manipulation, sorting]
    invoke: {ros_action: sorter/sort}
    phrases: ["sort the {item} into the {bin}", "put the {item} in the {bin}", "throw the {item} into the {bin}"]

  - name: drop_item
    description: Sets the held item down on the floor at the robot's place.
    parameters:
      item: item
      spot: area
    preconditions: [holding(item), robot_at(spot), not arm_folded]
    effects: ["item_at(item, spot)", gripper_empty, not holding(item)]
    tags: [manipulation]
    invoke: {ros_action: sorter/release}
    phrases: ["put down the {item}", "set the {item} down", "drop the {item} on the {spot}"]

  - name: compact_bale
    description: Runs the baler to press a loose bale. For safety the warning beacon must be on and the arm folded.
    parameters:
      bale: bale
      height: {type: int, min: 400, max: 1200, default: 800, description: target bale height in millimetres}
      at: {type: baler, planning_only: true, description: the baler the bale is in}
    preconditions: [robot_at(at), "bale_at(bale, at)", beacon_on, arm_folded, not compacted(bale)]
    effects: [compacted(bale), "bale_height(bale, height)"]
    cost: 3
    tags: [baling]
    invoke: {ros_action: sorter/run_baler}
    phrases: ["compact the {bale}", "run the baler on the {bale}"]

  - name: weigh_bale
    description: Weighs a compacted bale on the baler's platform scale and records its weight.
    parameters:
      bale: bale
      at: {type: baler, planning_only: true}
    preconditions: [robot_at(at), "bale_at(bale, at)", compacted(bale)]
    effects: [weighed(bale)]
    tags: [baling]
    invoke: {ros_service: sorter/weigh}
    phrases: ["weigh the {bale}"]

  - name: label_bale
    description: Prints a label with a text and sticks it on a weighed bale at the robot's place. The arm must be unfolded.
    parameters:
      bale: bale
      label_text: {type: text, description: the text printed on the label}
      at: {type: area, planning_only: true}
    preconditions: [robot_at(at), "bale_at(bale, at)", weighed(bale), not arm_folded]
    effects: ["labelled(bale, label_text)"]
    tags: [baling]
    invoke: {ros_action: sorter/label}
    phrases: ["label the {bale} {label_text}", "put a label {label_text} on the {bale}"]

  - name: switch_on_beacon
    description: Switches on the robot's warning beacon.
    parameters:
      pattern: {type: text, choices: [flashing, steady], default: flashing, description: how the beacon lights}
    effects: [beacon_on]
    tags: [safety]
    invoke: {ros_service: sorter/beacon_on}
    phrases: ["switch on the beacon", "turn the beacon on"]

  - name: switch_off_beacon
    description: Switches off the robot's warning beacon.
    effects: [not beacon_on]
    tags: [safety]
    invoke: {ros_service: sorter/beacon_off}
    phrases: ["switch off the beacon", "turn the beacon off"]

  - name: switch_on_magnet
    description: Switches on the electromagnet under the chassis.
    effects: [magnet_on]
    tags: [magnet]
    invoke: {ros_service: sorter/magnet_on}
    phrases: ["switch on the magnet", "turn the magnet on"]

  - name: switch_off_magnet
    description: Switches off the electromagnet, dropping what it holds into the scrap tray.
    effects: [not magnet_on]
    tags: [magnet]
    invoke: {ros_service: sorter/magnet_off}
    phrases: ["switch off the magnet", "turn the magnet off"]

  - name: sweep_scrap
    description: Drives slowly over an area with the magnet on to collect loose steel scrap from the floor. The arm must be folded.
    parameters:
      area: area
    preconditions: [robot_at(area), magnet_on, arm_folded]
    effects: [swept(area)]
    tags: [magnet, cleaning]
    invoke: {ros_action: sorter/sweep}
    phrases: ["sweep the {area} for scrap", "collect the scrap on the {area}"]

  - name: announce
    description: Announces a message to the depot crew over the robot's loudspeaker.
    parameters:
      message: {type: text, description: the message to announce}
      volume: {type: text, choices: [quiet, normal, loud], default: normal}
    effects: [announced(message)]
    tags: [speech]
    invoke: {ros_service: sorter/announce}
    phrases: ["announce {message}", "say {message}"]

  - name: wait
    description: Waits in place, for example for the belt to bring more items.
    parameters:
      duration: {type: float, min: 0, exclusive_min: true, max: 3600, description: seconds}
    effects: [waited(duration)]
    tags: [timing]
    invoke: {ros_action: sorter/wait}
    phrases: ["wait {duration} seconds", "wait for {duration} seconds"]

  - name: set_speed_limit
    description: Caps the robot's driving speed, for working near people.
    parameters:
      limit: {type: float, min: 0.1, max: 1.5, description: metres per second}
    effects: [speed_limit(limit)]
    tags: [safety]
    invoke: {ros_service: sorter/speed_limit}
    phrases: ["limit your speed to {limit}", "set the speed limit to {limit}"]

world:
  objects:
    charging_dock: {type: area, aliases: [dock, charger]}
    belt: {type: area, aliases: [conveyor, sorting belt, conveyor belt]}
    tipping_floor: {type: area, aliases: [tipping area]}
    dispatch_bay: {type: area, aliases: [loading bay]}
    baler: {type: baler, aliases: [baling press]}
    glass_bin: {type: bin, aliases: [glass bin, bottle bank], attributes: {colour: green}}
    cardboard_bin: {type: bin, aliases: [paper bin, cardboard bin], attributes: {colour: blue}}
    pet_bin: {type: bin, aliases: [plastic bin, PET bin], attributes: {colour: yellow}}
    hdpe_bin: {type: bin, aliases: [plastic bin, HDPE bin], attributes: {colour: orange}}
    aluminium_bin: {type: bin, aliases: [alu bin, aluminium bin], attributes: {colour: grey}}
    steel_bin: {type: bin, aliases: [steel bin, tin bin], attributes: {colour: grey}}
    reject_bin: {type: bin, aliases: [reject bin, general waste], attributes: {colour: black}}
    glass: material
    pet: {type: material, aliases: [PET]}
    hdpe: {type: material, aliases: [HDPE]}
    aluminium: {type: material, aliases: [aluminum, alu]}
    steel: {type: material, aliases: [tinplate]}
    cardboard: {type: material, aliases: [paper]}
    film: {type: material, aliases: [plastic film]}
    green_bottle: {type: item, aliases: [bottle, wine bottle], attributes: {colour: green, material: glass, kind: bottle}}
    water_bottle: {type: item, aliases: [bottle, water bottle], attributes: {colour: clear, material: pet, kind: bottle}}
    beer_bottle: {type: item, aliases: [bottle, beer bottle], attributes: {colour: brown, material: glass, kind: bottle}}
    milk_jug: {type: item, aliases: [jug, milk jug], attributes: {colour: white, material: hdpe, kind: jug}}
    soda_can: {type: item, aliases: [can, drinks can], attributes: {colour: red, material: aluminium, kind: can}}
    food_tin: {type: item, aliases: [can, tin, tin can], attributes: {colour: silver, material: steel, kind: can}}
    paint_tin: {type: item, aliases: [tin, paint can], attributes: {colour: blue, material: steel, kind: can}}
    pizza_box: {type: item, aliases: [box, pizza box], attributes: {colour: brown, material: cardboard, size: large, kind: box}}
    cereal_box: {type: item, aliases: [box, cereal box], attributes: {colour: yellow, material: cardboard, size: small, kind: box}}
    crisp_packet: {type: item, aliases: [packet, crisp bag], attributes: {colour: silver, material: film, kind: packet}}
    bale_10: {type: bale, attributes: {material: steel, grade: tinplate}}
    bale_11: {type: bale, attributes: {material: pet, grade: PET}}
    bale_12: {type: bale, attributes: {material: cardboard, grade: OCC}}
    bale_13: {type: bale, attributes: {material: aluminium, grade: UBC}}
  facts:
    - robot_at(charging_dock)
    - arm_folded
    - gripper_empty
    - "item_at(green_bottle, belt)"
    - "item_at(water_bottle, belt)"
    - "item_at(milk_jug, belt)"
    - "item_at(soda_can, belt)"
    - "item_at(food_tin, belt)"
    - "item_at(pizza_box, belt)"
    - "item_at(crisp_packet, belt)"
    - "item_at(beer_bottle, pet_bin)"
    - "item_at(cereal_box, tipping_floor)"
    - "item_at(paint_tin, tipping_floor)"
    - "made_of(green_bottle, glass)"
    - "made_of(water_bottle, pet)"
    - "made_of(beer_bottle, glass)"
    - "made_of(milk_jug, hdpe)"
    - "made_of(soda_can, aluminium)"
    - "made_of(food_tin, steel)"
    - "made_of(paint_tin, steel)"
    - "made_of(pizza_box, cardboard)"
    - "made_of(cereal_box, cardboard)"
    - "made_of(crisp_packet, film)"
    - "accepts(glass_bin, glass)"
    - "accepts(cardboard_bin, cardboard)"
    - "accepts(pet_bin, pet)"
    - "accepts(hdpe_bin, hdpe)"
    - "accepts(aluminium_bin, aluminium)"
    - "accepts(steel_bin, steel)"
    - "accepts(reject_bin, film)"
    - "bale_at(bale_10, dispatch_bay)"
    - "bale_at(bale_11, dispatch_bay)"
    - "bale_at(bale_12, baler)"
    - "bale_at(bale_13, baler)"
    - compacted(bale_10)
    - compacted(bale_11)
    - weighed(bale_10)
    - weighed(bale_11)
    - "labelled(bale_10, STEEL 0410)"
