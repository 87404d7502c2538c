# An apiary robot: a small tracked rover with one gripper and a built-in smoker. It drives
# between the shed, the bee suit rack, the visitor gate, the packing table, the honey extractor
# and the hives; it smokes, opens, inspects, closes and feeds hives, carries frames, supers,
# jars, suits and the syrup bucket, fills and labels jars, and talks to visitors.
name: apiary
description: A beekeeping robot that tends hives, moves frames and supers, fills and labels honey jars, and looks after visitors.

types:
  place: {description: a spot in the apiary the robot can drive to}
  hive: {parent: place, description: a beehive on its stand}
  extractor: {parent: place, description: the honey extractor where jars are filled}
  item: {description: a thing the robot's gripper can carry}
  frame: {parent: item, description: a hive frame}
  honey_super: {parent: item, description: a honey super box that sits on top of a hive}
  jar: {parent: item, description: a honey jar}
  bee_suit: {parent: item, description: a protective bee suit for a visitor}
  feeder: {parent: item, description: a bucket of sugar syrup used to feed hives}
  person: {description: someone in the apiary}
  beekeeper: {parent: person, description: a beekeeper who works here}
  visitor: {parent: person, description: a guest visiting the apiary}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  item_at: {args: [item, place], description: the item is at the place}
  holding: {args: [item], description: the robot's gripper holds the item}
  gripper_empty: {description: the robot's gripper holds nothing}
  person_at: {args: [person, place], description: the person is at the place}
  has: {args: [person, item], description: the person has been handed the item}
  smoker_lit: {description: the robot's built-in smoker is lit}
  smoked: {args: [hive], description: the bees of the hive have been calmed with smoke}
  hive_open: {args: [hive], description: the lid of the hive is off}
  inspected: {args: [hive], description: the hive has been inspected}
  fed: {args: [hive], description: the hive has been fed sugar syrup}
  jar_empty: {args: [jar], description: the jar is empty}
  filled: {args: [jar, int], description: the jar has been filled with that many grams of honey}
  labelled: {args: [jar, text], description: the jar carries a label with the text}
  said: {args: [text], description: the robot has said the message aloud}

capabilities:
  - name: go_to
    description: Drives the robot to a place in the apiary.
    parameters:
      destination: place
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    tags: [locomotion]
    invoke: {ros_action: apiary/drive_to}
    phrases: ["go to {destination}", "drive to {destination}", "head to {destination}", "walk to {destination}"]

  - name: pick_up
    description: Picks up an item at the robot's place with the empty gripper.
    parameters:
      item: item
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_at(item, at)", gripper_empty]
    effects: [holding(item), not gripper_empty, "not item_at(item, at)"]
    tags: [manipulation]
    invoke: {ros_action: apiary/grip}
    phrases: ["pick up {item}", "grab {item}", "take {item}", "lift {item}"]

  - name: put_down
    description: Puts the held item down at the robot's place.
    parameters:
      item: item
      location: place
    preconditions: [holding(item), robot_at(location)]
    effects: ["item_at(item, location)", gripper_empty, not holding(item)]
    tags: [manipulation]
    invoke: {ros_action: apiary/release}
    phrases: ["put {item} on {location}", "put {item} in {location}", "place {item} on {location}", "put down {item}", "set down {item}"]

  - name: hand_over
    description: Hands the held item to a person at the robot's place.
    parameters:
      item: item
      person: person
      at: {type: place, planning_only: true}
    preconditions: [holding(item), robot_at(at), "person_at(person, at)"]
    effects: ["has(person, item)", gripper_empty, not holding(item)]
    tags: [manipulation, social]
    invoke: {ros_action: apiary/hand_over}
    phrases: ["give {item} to {person}", "hand {item} to {person}", "give {person} {item}"]

  - name: light_smoker
    description: Lights the robot's built-in smoker.
    preconditions: [not smoker_lit]
    effects: [smoker_lit]
    tags: [smoker]
    invoke: {ros_service: apiary/smoker_on}
    phrases: ["light the smoker", "fire up the smoker"]

  - name: put_out_smoker
    description: Puts out the robot's built-in smoker.
    preconditions: [smoker_lit]
    effects: [not smoker_lit]
    tags: [smoker]
    invoke: {ros_service: apiary/smoker_off}
    phrases: ["put out the smoker", "extinguish the smoker"]

  - name: smoke_hive
    description: Puffs smoke into the entrance of a hive to calm the bees; the smoker must be lit.
    parameters:
      hive: hive
    preconditions: [smoker_lit, robot_at(hive)]
    effects: [smoked(hive)]
    tags: [hive_work]
    invoke: {ros_action: apiary/smoke}
    phrases: ["smoke {hive}", "calm {hive} with smoke"]

  - name: open_hive
    description: Lifts the lid off a hive whose bees have been smoked; needs the empty gripper.
    parameters:
      hive: hive
    preconditions: [robot_at(hive), smoked(hive), gripper_empty, not hive_open(hive)]
    effects: [hive_open(hive)]
    tags: [hive_work]
    invoke: {ros_action: apiary/open_hive}
    phrases: ["open {hive}", "take the lid off {hive}"]

  - name: close_hive
    description: Puts the lid back on an open hive.
    parameters:
      hive: hive
    preconditions: [robot_at(hive), hive_open(hive)]
    effects: [not hive_open(hive)]
    tags: [hive_work]
    invoke: {ros_action: apiary/close_hive}
    phrases: ["close {hive}", "put the lid back on {hive}"]

  - name: inspect_hive
    description: Inspects the frames of an open hive with the camera.
    parameters:
      hive: hive
    preconditions: [robot_at(hive), hive_open(hive)]
    effects: [inspected(hive)]
    tags: [hive_work, sensing]
    invoke: {ros_action: apiary/inspect}
    phrases: ["inspect {hive}", "check {hive}", "look inside {hive}"]

  - name: feed_hive
    description: Pours sugar syrup from the held syrup bucket into the feeder of a hive.
    parameters:
      hive: hive
      bucket: {type: feeder, planning_only: true}
    preconditions: [robot_at(hive), holding(bucket)]
    effects: [fed(hive)]
    tags: [hive_work]
    invoke: {ros_action: apiary/feed}
    phrases: ["feed {hive}", "give {hive} syrup"]

  - name: fill_jar
    description: Fills the held empty jar at the honey extractor with a weight of honey.
    parameters:
      jar: jar
      grams: {type: int, min: 50, max: 1000, description: grams of honey}
      at: {type: extractor, planning_only: true}
    preconditions: [holding(jar), robot_at(at), jar_empty(jar)]
    effects: ["filled(jar, grams)", not jar_empty(jar)]
    tags: [honey]
    invoke: {ros_action: apiary/fill_jar}
    phrases: ["fill {jar} with {grams} grams", "fill {jar} with {grams} grams of honey"]

  - name: label_jar
    description: Prints a label with a text and sticks it on the held jar.
    parameters:
      jar: jar
      text: {type: text, description: the text printed on the label}
    preconditions: [holding(jar)]
    effects: ["labelled(jar, text)"]
    tags: [honey]
    invoke: {ros_action: apiary/label}
    phrases: ["label {jar} {text}", "stick a label on {jar} saying {text}"]

  - name: say
    description: Says a message aloud through the robot's speaker.
    parameters:
      message: {type: text, description: the message to speak}
    effects: [said(message)]
    tags: [social]
    invoke: {ros_service: apiary/speak}
    phrases: ["say {message}", "announce {message}", "tell the visitors {message}"]

world:
  objects:
    shed: {type: place, aliases: [tool shed]}
    suit_rack: {type: place, aliases: [rack, bee suit rack]}
    gate: {type: place, aliases: [visitor gate, entrance]}
    packing_table: {type: place, aliases: [table, packing bench]}
    extractor: {type: extractor, aliases: [honey extractor, spinner]}
    hive_1: {type: hive, attributes: {colour: blue}}
    hive_2: {type: hive, attributes: {colour: yellow, size: large}}
    hive_3: {type: hive, attributes: {colour: grey}}
    hive_4: {type: hive, aliases: [nuc, nucleus hive], attributes: {colour: yellow, size: small}}
    hive_5: {type: hive, attributes: {colour: white}}
    frame_1: {type: frame, attributes: {depth: deep, foundation: wax}}
    frame_2: {type: frame, attributes: {depth: deep, foundation: plastic}}
    frame_3: {type: frame, attributes: {depth: shallow, foundation: wax}}
    super_1: {type: honey_super, aliases: [super], attributes: {colour: white}}
    super_2: {type: honey_super, aliases: [super], attributes: {colour: green}}
    jar_1: {type: jar, attributes: {size: small, lid: gold}}
    jar_2: {type: jar, attributes: {size: small, lid: black}}
    jar_3: {type: jar, attributes: {size: large, lid: gold}}
    jar_4: {type: jar, attributes: {size: large, lid: black}}
    suit_s: {type: bee_suit, aliases: [suit], attributes: {size: small}}
    suit_m: {type: bee_suit, aliases: [suit], attributes: {size: medium}}
    suit_l: {type: bee_suit, aliases: [suit], attributes: {size: large}}
    syrup_bucket: {type: feeder, aliases: [bucket, syrup, syrup feeder]}
    maria: {type: beekeeper, attributes: {role: beekeeper}}
    tom: {type: beekeeper, attributes: {role: beekeeper}}
    priya: {type: visitor, attributes: {role: visitor}}
    leo: {type: visitor, attributes: {role: visitor}}
  facts:
    - robot_at(shed)
    - gripper_empty
    - "item_at(frame_1, shed)"
    - "item_at(frame_2, shed)"
    - "item_at(frame_3, shed)"
    - "item_at(super_1, shed)"
    - "item_at(super_2, shed)"
    - "item_at(syrup_bucket, shed)"
    - "item_at(jar_1, packing_table)"
    - "item_at(jar_2, packing_table)"
    - "item_at(jar_3, packing_table)"
    - "item_at(jar_4, packing_table)"
    - "item_at(suit_s, suit_rack)"
    - "item_at(suit_m, suit_rack)"
    - "item_at(suit_l, suit_rack)"
    - jar_empty(jar_1)
    - jar_empty(jar_2)
    - jar_empty(jar_3)
    - fed(hive_3)
    - "person_at(maria, shed)"
    - "person_at(tom, extractor)"
    - "person_at(priya, gate)"
    - "person_at(leo, gate)"
