# A free-flying assistant robot on a space station: a cube with a small arm ending in a sample
# gripper, a camera with a floodlight, a speaker and a screen. It flies between the station's
# modules through hatches (which must be open), carries cargo bags, tools and samples, stores
# samples in the lab freezer, takes photos, inventory scans and air readings, talks to the crew
# and docks on its charger in node 1.
name: station
description: A free-flying space-station assistant robot that flies between modules through hatches, carries cargo and tools, freezes samples, takes photos, inventory scans and air readings, talks to the crew and docks on its charger.

types:
  module: {description: a module of the station the robot can fly into}
  hatch: {description: a hatch between two modules}
  item: {description: something the robot can carry in its gripper}
  cargo_bag: {parent: item, description: a soft cargo transfer bag}
  tool: {parent: item, description: a hand tool}
  sample: {parent: item, description: a science sample in a tube}
  crew: {description: a crew member}
  freezer: {description: a science freezer with compartments at set temperatures}
  charger: {description: the robot's charging dock}

predicates:
  robot_in: {args: [module], description: the robot is in the module}
  connects: {args: [hatch, module, module], description: the hatch leads from the first module to the second}
  hatch_open: {args: [hatch], description: the hatch is open}
  item_in: {args: [item, module], description: the item is in the module}
  holding: {args: [item], description: the robot's gripper holds the item}
  hand_empty: {description: the robot's gripper holds nothing}
  arm_folded: {description: the robot's arm is folded in against its body}
  floodlight_on: {description: the robot's camera floodlight is on}
  docked: {description: the robot is docked on its charger}
  charger_in: {args: [charger, module], description: the charger is in the module}
  freezer_in: {args: [freezer, module], description: the freezer is in the module}
  crew_in: {args: [crew, module], description: the crew member is in the module}
  received: {args: [crew, item], description: the crew member has been handed the item}
  in_freezer: {args: [sample, freezer], description: the sample is stored in the freezer}
  kept_at: {args: [sample, int], description: the sample is kept at that temperature in degrees Celsius}
  photo_of: {args: [module], description: a photo of the module has been taken and saved}
  inventory_list: {args: [module], description: an inventory list of the cargo in the module has been made from an RFID scan}
  air_reading: {args: [module], description: "the air quality of the module (CO2, oxygen, humidity) has been measured and logged"}
  told: {args: [crew, text], description: the robot has told the crew member the message over its speaker}
  on_screen: {args: [text], description: the robot's screen shows the text}
  waited: {args: [float], description: the robot has held its position that many minutes}

capabilities:
  - name: fly_to
    description: Flies to a neighbouring module through an open hatch. The arm must be folded; leaves the charger.
    parameters:
      module: module
      speed: {type: float, min: 0.05, max: 0.5, default: 0.2, description: metres per second}
      from: {type: module, planning_only: true}
      via: {type: hatch, planning_only: true}
    preconditions: [robot_in(from), "connects(via, from, module)", hatch_open(via), arm_folded]
    effects: [robot_in(module), not robot_in(from), not docked]
    cost: 2
    tags: [flight]
    invoke: {ros_action: astro/fly_to}
    phrases: ["fly to the {module}", "go to the {module}", "move to the {module}"]

  - name: open_hatch
    description: Opens a hatch of the module the robot is in.
    parameters:
      hatch: hatch
      at: {type: module, planning_only: true}
      to: {type: module, planning_only: true}
    preconditions: [robot_in(at), "connects(hatch, at, to)", not hatch_open(hatch)]
    effects: [hatch_open(hatch)]
    tags: [hatches]
    invoke: {ros_action: astro/open_hatch}
    phrases: ["open the {hatch}"]

  - name: close_hatch
    description: Closes a hatch of the module the robot is in.
    parameters:
      hatch: hatch
      at: {type: module, planning_only: true}
      to: {type: module, planning_only: true}
    preconditions: [robot_in(at), "connects(hatch, at, to)", hatch_open(hatch)]
    effects: [not hatch_open(hatch)]
    tags: [hatches]
    invoke: {ros_action: astro/close_hatch}
    phrases: ["close the {hatch}", "shut the {hatch}"]

  - name: grab_item
    description: Grabs an item in the robot's module with the gripper. The arm must be unfolded and the gripper empty.
    parameters:
      item: item
      at: {type: module, planning_only: true}
    preconditions: [robot_in(at), "item_in(item, at)", hand_empty, not arm_folded]
    effects: [holding(item), not hand_empty, "not item_in(item, at)"]
    tags: [manipulation]
    invoke: {ros_action: astro/grab}
    phrases: ["grab the {item}", "pick up the {item}", "take the {item}"]

  - name: put_down
    description: Puts the held item down in the module the robot is in, in a cargo net.
    parameters:
      item: item
      module: module
    preconditions: [holding(item), robot_in(module)]
    effects: ["item_in(item, module)", hand_empty, not holding(item)]
    tags: [manipulation]
    invoke: {ros_action: astro/release}
    phrases: ["put the {item} down", "leave the {item} in the {module}", "put down the {item}"]

  - name: hand_over
    description: Hands the held item to a crew member in the same module.
    parameters:
      item: item
      crew: crew
      at: {type: module, planning_only: true}
    preconditions: [holding(item), robot_in(at), "crew_in(crew, at)"]
    effects: ["received(crew, item)", hand_empty, not holding(item)]
    tags: [manipulation, crew]
    invoke: {ros_action: astro/hand_over}
    phrases: ["give the {item} to {crew}", "hand the {item} to {crew}", "hand {crew} the {item}"]

  - name: store_sample
    description: Stores the held sample in a freezer compartment set to a temperature. The robot must be at the freezer.
    parameters:
      sample: sample
      freezer: freezer
      temperature: {type: int, min: -95, max: 4, default: -80, description: degrees Celsius}
      at: {type: module, planning_only: true}
    preconditions: [holding(sample), robot_in(at), "freezer_in(freezer, at)"]
    effects: ["in_freezer(sample, freezer)", "kept_at(sample, temperature)", hand_empty, not holding(sample)]
    tags: [science]
    invoke: {ros_action: astro/store_sample}
    phrases: ["put the {sample} in the {freezer}", "store the {sample} in the {freezer} at {temperature} degrees"]

  - name: take_photo
    description: Takes a photo of the module the robot is in; needs the floodlight on.
    parameters:
      module: module
    preconditions: [robot_in(module), floodlight_on]
    effects: [photo_of(module)]
    tags: [camera]
    invoke: {ros_service: astro/take_photo}
    phrases: ["take a photo of the {module}", "take a picture of the {module}"]

  - name: scan_inventory
    description: Scans the RFID tags of the cargo in the module the robot is in and makes an inventory list.
    parameters:
      module: module
    preconditions: [robot_in(module)]
    effects: [inventory_list(module)]
    tags: [camera]
    invoke: {ros_action: astro/inventory_scan}
    phrases: ["scan the inventory of the {module}", "do an inventory scan of the {module}"]

  - name: read_air_quality
    description: Measures the air quality (CO2, oxygen, humidity) in the module the robot is in and logs it.
    parameters:
      module: module
      duration: {type: int, min: 1, max: 30, default: 2, description: minutes}
    preconditions: [robot_in(module)]
    effects: [air_reading(module)]
    tags: [sensing]
    invoke: {ros_action: astro/air_quality}
    phrases: ["measure the air quality in the {module}", "check the air in the {module}"]

  - name: dock
    description: Docks on the charger in the robot's module. The arm must be folded.
    parameters:
      charger: charger
      at: {type: module, planning_only: true}
    preconditions: [robot_in(at), "charger_in(charger, at)", arm_folded, not docked]
    effects: [docked]
    tags: [energy]
    invoke: {ros_action: astro/dock}
    phrases: ["dock", "dock on the {charger}", "return to the {charger}"]

  - name: fold_arm
    description: Folds the arm in against the body.
    preconditions: [not arm_folded]
    effects: [arm_folded]
    tags: [manipulation]
    invoke: {ros_action: astro/fold_arm}
    phrases: ["fold the arm", "fold your arm", "stow your arm"]

  - name: unfold_arm
    description: Unfolds the arm so that the gripper can reach.
    preconditions: [arm_folded]
    effects: [not arm_folded]
    tags: [manipulation]
    invoke: {ros_action: astro/unfold_arm}
    phrases: ["unfold the arm", "unfold your arm"]

  - name: tell_crew
    description: Tells a crew member in the same module a message over the speaker.
    parameters:
      crew: crew
      message: {type: text, description: the message to speak}
      at: {type: module, planning_only: true}
    preconditions: [robot_in(at), "crew_in(crew, at)"]
    effects: ["told(crew, message)"]
    tags: [crew, speech]
    invoke: {ros_service: astro/speak}
    phrases: ["tell {crew} {message}", "say {message} to {crew}"]

  - name: show_text
    description: Shows a text on the robot's screen.
    parameters:
      text: {type: text, description: the text to show}
    effects: [on_screen(text)]
    tags: [crew]
    invoke: {ros_service: astro/screen}
    phrases: ["show {text} on the screen", "display {text}"]

  - name: light_on
    description: Switches the camera floodlight on.
    effects: [floodlight_on]
    tags: [camera]
    invoke: {ros_service: astro/floodlight_on}
    phrases: ["turn on the floodlight", "switch the light on"]

  - name: light_off
    description: Switches the camera floodlight off.
    effects: [not floodlight_on]
    tags: [camera]
    invoke: {ros_service: astro/floodlight_off}
    phrases: ["turn off the floodlight", "switch the light off"]

  - name: hold_position
    description: Holds its position in the air for a while.
    parameters:
      minutes: {type: float, min: 0.1, max: 60, description: minutes}
    effects: [waited(minutes)]
    tags: [flight]
    invoke: {ros_action: astro/hold}
    phrases: ["wait {minutes} minutes", "hold position for {minutes} minutes"]

world:
  objects:
    lab: {type: module, aliases: [laboratory]}
    galley: {type: module, aliases: [kitchen]}
    airlock: {type: module}
    node_1: {type: module}
    node_2: {type: module}
    stowage: {type: module, aliases: [storage]}
    lab_hatch: {type: hatch}
    galley_hatch: {type: hatch}
    node_hatch: {type: hatch, aliases: [node 2 hatch]}
    airlock_hatch: {type: hatch}
    stowage_hatch: {type: hatch}
    charging_dock: {type: charger, aliases: [charger, dock]}
    lab_freezer: {type: freezer, aliases: [freezer, melfi]}
    anna: {type: crew, attributes: {role: commander}}
    kenji: {type: crew, attributes: {role: flight engineer}}
    maria: {type: crew, attributes: {role: flight engineer}}
    food_bag: {type: cargo_bag, aliases: [bag], attributes: {colour: blue, size: large, contents: food}}
    spares_bag: {type: cargo_bag, aliases: [bag, spare parts bag], attributes: {colour: white, size: small, contents: spare parts}}
    trash_bag: {type: cargo_bag, aliases: [bag, rubbish bag], attributes: {colour: black, size: large, contents: trash}}
    drill: {type: tool, aliases: [power drill], attributes: {owner: kenji}}
    small_wrench: {type: tool, aliases: [wrench], attributes: {size: small}}
    large_wrench: {type: tool, aliases: [wrench], attributes: {size: large}}
    multimeter: {type: tool, attributes: {owner: anna}}
    blood_sample: {type: sample, aliases: [tube]}
    water_sample: {type: sample, aliases: [tube]}
    plant_sample: {type: sample, aliases: [tube]}
  facts:
    - robot_in(node_1)
    - docked
    - arm_folded
    - hand_empty
    - "connects(lab_hatch, lab, node_1)"
    - "connects(lab_hatch, node_1, lab)"
    - "connects(galley_hatch, galley, node_1)"
    - "connects(galley_hatch, node_1, galley)"
    - "connects(node_hatch, node_1, node_2)"
    - "connects(node_hatch, node_2, node_1)"
    - "connects(airlock_hatch, node_2, airlock)"
    - "connects(airlock_hatch, airlock, node_2)"
    - "connects(stowage_hatch, node_2, stowage)"
    - "connects(stowage_hatch, stowage, node_2)"
    - hatch_open(lab_hatch)
    - hatch_open(galley_hatch)
    - hatch_open(node_hatch)
    - "charger_in(charging_dock, node_1)"
    - "freezer_in(lab_freezer, lab)"
    - "crew_in(anna, lab)"
    - "crew_in(kenji, galley)"
    - "crew_in(maria, airlock)"
    - "item_in(food_bag, stowage)"
    - "item_in(spares_bag, stowage)"
    - "item_in(trash_bag, galley)"
    - "item_in(drill, node_2)"
    - "item_in(small_wrench, stowage)"
    - "item_in(large_wrench, node_2)"
    - "item_in(multimeter, lab)"
    - "item_in(blood_sample, lab)"
    - "item_in(water_sample, lab)"
    - "item_in(plant_sample, lab)"
