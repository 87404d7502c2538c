# A wheeled yard robot for a small livery stable: it drives between the stalls, the yard, the
# feed room, the tack room, the wash bay and the paddocks, carries one piece of gear at a time in
# its gripper, hangs hay nets (arm raised), makes up feed buckets, fills water troughs, leads
# horses on a lead rope, opens and closes the paddock gates, makes announcements over its speaker
# and photographs horses for the owners.
name: stable
description: A stable-yard robot that drives around the barn, carries tack, hay nets and feed buckets, hangs hay nets, makes up feeds, fills water troughs, leads and turns out horses, works the paddock gates, speaks and takes photos.

types:
  place: {parent: object, description: somewhere in the stable the robot can drive to}
  area: {parent: place, description: "a place in the barn or yard: a stall, the yard, a room or the wash bay"}
  stall: {parent: area, description: a horse's stall (loose box)}
  paddock: {parent: place, description: a grass field behind a gate}
  horse: {parent: object, description: a horse kept at the stable}
  gear: {parent: object, description: something the robot can carry in its gripper}
  hay_net: {parent: gear, description: a net of hay hung up in a stall}
  feed_bucket: {parent: gear, description: a bucket a horse is fed from}
  tack: {parent: gear, description: "riding equipment: a saddle, a bridle or a rug"}
  gate: {parent: object, description: a gate from the yard into a paddock}
  trough: {parent: object, description: a water trough}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  holding: {args: [gear], description: the robot's gripper holds the item}
  gripper_empty: {description: the robot's gripper holds nothing}
  arm_raised: {description: "the robot's arm is raised (when false it is lowered and stowed)"}
  item_at: {args: [gear, place], description: the item is at the place}
  horse_in: {args: [horse, place], description: the horse is in the place}
  net_hung: {args: [hay_net, stall], description: the hay net hangs in the stall}
  bucket_empty: {args: [feed_bucket], description: the feed bucket is empty}
  feed_in: {args: [feed_bucket, text], description: the bucket is filled with that feed}
  ration_of: {args: [feed_bucket, float], description: the bucket holds that many kilograms of feed}
  trough_in: {args: [trough, place], description: the trough stands in the place}
  trough_full: {args: [trough], description: the trough is full of water}
  water_added: {args: [trough, int], description: that many litres of water were run into the trough}
  gate_at: {args: [gate, place], description: the gate is worked from the place}
  gate_of: {args: [gate, paddock], description: the gate leads into the paddock}
  gate_open: {args: [gate], description: the gate is open}
  announced: {args: [text], description: the robot has announced the message over its speaker}
  photographed: {args: [horse], description: the robot has taken a photo of the horse}

constants:
  feed_room: area

capabilities:
  - name: drive_to
    description: Drives the robot to a place in the stable. The arm must be lowered first.
    parameters:
      destination: place
      speed: {type: float, min: 0.2, max: 1.5, default: 0.8, description: metres per second}
      from: {type: place, planning_only: true, description: where the robot is before it drives}
    preconditions: [robot_at(from), not arm_raised, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 1
    tags: [locomotion]
    invoke: {ros_action: stable/drive_to}
    phrases: ["go to the {destination}", "drive to the {destination}", "head to the {destination}"]

  - name: pick_up
    description: Picks up a piece of gear (tack, a hay net or a bucket) at the robot's place with the gripper.
    parameters:
      item: gear
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_at(item, at)", gripper_empty]
    effects: [holding(item), not gripper_empty, "not item_at(item, at)"]
    tags: [manipulation]
    invoke: {ros_action: stable/pick_up}
    phrases: ["pick up the {item}", "grab the {item}", "fetch the {item}"]

  - name: put_down
    description: Puts the held item down at the robot's place.
    parameters:
      item: gear
      place: place
    preconditions: [holding(item), robot_at(place)]
    effects: ["item_at(item, place)", gripper_empty, not holding(item)]
    tags: [manipulation]
    invoke: {ros_action: stable/put_down}
    phrases: ["put the {item} in the {place}", "leave the {item} in the {place}", "drop the {item} off at the {place}"]

  - name: hang_hay_net
    description: Hangs the held hay net on the hook in a stall. The arm must be raised.
    parameters:
      net: hay_net
      stall: stall
    preconditions: [holding(net), robot_at(stall), arm_raised]
    effects: ["net_hung(net, stall)", gripper_empty, not holding(net)]
    tags: [manipulation, feeding]
    invoke: {ros_action: stable/hang_hay_net}
    phrases: ["hang the {net} in {stall}", "hang up the {net} in {stall}"]

  - name: fill_bucket
    description: Fills the held empty feed bucket from the bins in the feed room.
    parameters:
      bucket: feed_bucket
      feed: {type: text, choices: [oats, pellets, chaff, mash, barley], default: pellets, description: the kind of feed}
      amount: {type: float, min: 0.25, max: 5, default: 1, description: kilograms of feed}
    preconditions: [holding(bucket), robot_at(feed_room), bucket_empty(bucket)]
    effects: ["feed_in(bucket, feed)", "ration_of(bucket, amount)", not bucket_empty(bucket)]
    tags: [feeding]
    invoke: {ros_action: stable/fill_bucket}
    phrases: ["fill the {bucket} with {feed}", "make up the {bucket} with {feed}"]

  - name: fill_trough
    description: Fills a water trough at the robot's place from the hose with the given litres of water.
    parameters:
      trough: trough
      litres: {type: int, min: 10, max: 400, default: 100, description: litres of water}
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "trough_in(trough, at)"]
    effects: [trough_full(trough), "water_added(trough, litres)"]
    tags: [feeding]
    invoke: {ros_action: stable/fill_trough}
    phrases: ["fill the {trough}", "top up the {trough}"]

  - name: lead_horse
    description: Leads a horse on the lead rope from where it is to a stall, the yard or the wash bay. Needs an empty gripper and the arm lowered.
    parameters:
      horse: horse
      destination: area
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), "horse_in(horse, from)", gripper_empty, not arm_raised, from != destination]
    effects: ["horse_in(horse, destination)", "not horse_in(horse, from)", robot_at(destination), not robot_at(from)]
    tags: [horses]
    invoke: {ros_action: stable/lead_horse}
    phrases: ["lead {horse} to the {destination}", "walk {horse} to the {destination}"]

  - name: turn_out
    description: Leads a horse out through the open gate of a paddock and lets it loose there.
    parameters:
      horse: horse
      paddock: paddock
      from: {type: area, planning_only: true}
      gate: {type: gate, planning_only: true}
    preconditions: [robot_at(from), "horse_in(horse, from)", gripper_empty, not arm_raised, "gate_of(gate, paddock)", gate_open(gate)]
    effects: ["horse_in(horse, paddock)", "not horse_in(horse, from)", robot_at(paddock), not robot_at(from)]
    tags: [horses]
    invoke: {ros_action: stable/turn_out}
    phrases: ["turn out {horse} into the {paddock}", "turn {horse} out into the {paddock}", "let {horse} out into the {paddock}"]

  - name: open_gate
    description: Opens a paddock gate from the yard side.
    parameters:
      gate: gate
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "gate_at(gate, at)", not gate_open(gate)]
    effects: [gate_open(gate)]
    tags: [gates]
    invoke: {ros_action: stable/open_gate}
    phrases: ["open the {gate}", "swing open the {gate}"]

  - name: close_gate
    description: Closes and latches a paddock gate from the yard side.
    parameters:
      gate: gate
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "gate_at(gate, at)", gate_open(gate)]
    effects: [not gate_open(gate)]
    tags: [gates]
    invoke: {ros_action: stable/close_gate}
    phrases: ["close the {gate}", "shut the {gate}", "latch the {gate}"]

  - name: raise_arm
    description: Raises the robot's arm to hook height.
    preconditions: [not arm_raised]
    effects: [arm_raised]
    tags: [body]
    invoke: {ros_action: stable/raise_arm}
    phrases: ["raise your arm", "lift your arm", "put your arm up"]

  - name: lower_arm
    description: Lowers and stows the robot's arm.
    preconditions: [arm_raised]
    effects: [not arm_raised]
    tags: [body]
    invoke: {ros_action: stable/lower_arm}
    phrases: ["lower your arm", "put your arm down", "stow your arm"]

  - name: announce
    description: Says a message aloud over the robot's speaker.
    parameters:
      message: {type: text, description: the words to say}
    effects: [announced(message)]
    tags: [speech]
    invoke: {ros_service: stable/speak}
    phrases: ["say {message}", "announce {message}", "call out {message}"]

  - name: take_photo
    description: Photographs a horse where it stands, for its owner.
    parameters:
      horse: horse
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "horse_in(horse, at)"]
    effects: [photographed(horse)]
    tags: [camera]
    invoke: {ros_service: stable/take_photo}
    phrases: ["take a photo of {horse}", "snap {horse}"]

world:
  objects:
    stall_1: {type: stall}
    stall_2: {type: stall}
    stall_3: {type: stall}
    stall_4: {type: stall}
    stall_5: {type: stall}
    yard: {type: area, aliases: [stable yard]}
    feed_room: {type: area, aliases: [feed store]}
    tack_room: {type: area}
    wash_bay: {type: area}
    north_paddock: {type: paddock}
    south_paddock: {type: paddock}
    north_gate: {type: gate, aliases: [gate], attributes: {colour: green}}
    south_gate: {type: gate, aliases: [gate], attributes: {colour: white}}
    yard_trough: {type: trough, aliases: [trough, water trough]}
    north_trough: {type: trough, aliases: [trough, water trough]}
    south_trough: {type: trough, aliases: [trough, water trough]}
    bella: {type: horse, attributes: {coat: bay, kind: mare}}
    duke: {type: horse, attributes: {coat: grey, kind: gelding}}
    misty: {type: horse, attributes: {coat: grey, kind: mare}}
    shadow: {type: horse, attributes: {coat: black, kind: gelding}}
    pepper: {type: horse, attributes: {coat: chestnut, kind: pony, size: small}}
    hay_net_1: {type: hay_net, aliases: [hay net, haynet, net], attributes: {colour: green, size: small}}
    hay_net_2: {type: hay_net, aliases: [hay net, haynet, net], attributes: {colour: green, size: large}}
    hay_net_3: {type: hay_net, aliases: [hay net, haynet, net], attributes: {colour: blue, size: large}}
    red_bucket: {type: feed_bucket, aliases: [bucket], attributes: {colour: red, owner: bella}}
    blue_bucket: {type: feed_bucket, aliases: [bucket], attributes: {colour: blue, owner: duke}}
    black_bucket: {type: feed_bucket, aliases: [bucket], attributes: {colour: black, owner: shadow}}
    yellow_bucket: {type: feed_bucket, aliases: [bucket], attributes: {colour: yellow, owner: pepper}}
    brown_saddle: {type: tack, attributes: {kind: saddle, colour: brown, size: large, owner: bella}}
    black_saddle: {type: tack, attributes: {kind: saddle, colour: black, size: large, owner: duke}}
    pony_saddle: {type: tack, attributes: {kind: saddle, colour: tan, size: small, owner: pepper}}
    brown_bridle: {type: tack, attributes: {kind: bridle, colour: brown, owner: bella}}
    black_bridle: {type: tack, attributes: {kind: bridle, colour: black, owner: duke}}
    navy_rug: {type: tack, attributes: {kind: rug, colour: navy, owner: misty}}
  facts:
    - robot_at(yard)
    - gripper_empty
    - "horse_in(bella, stall_1)"
    - "horse_in(duke, stall_2)"
    - "horse_in(misty, stall_3)"
    - "horse_in(shadow, south_paddock)"
    - "horse_in(pepper, stall_5)"
    - "item_at(hay_net_1, feed_room)"
    - "item_at(hay_net_2, feed_room)"
    - "item_at(hay_net_3, yard)"
    - "item_at(red_bucket, feed_room)"
    - "item_at(blue_bucket, feed_room)"
    - "item_at(black_bucket, yard)"
    - "item_at(yellow_bucket, stall_5)"
    - bucket_empty(red_bucket)
    - bucket_empty(blue_bucket)
    - bucket_empty(yellow_bucket)
    - "feed_in(black_bucket, oats)"
    - "item_at(brown_saddle, tack_room)"
    - "item_at(pony_saddle, tack_room)"
    - "item_at(brown_bridle, tack_room)"
    - "item_at(black_bridle, tack_room)"
    - "item_at(black_saddle, yard)"
    - "item_at(navy_rug, wash_bay)"
    - "gate_at(north_gate, yard)"
    - "gate_at(south_gate, yard)"
    - "gate_of(north_gate, north_paddock)"
    - "gate_of(south_gate, south_paddock)"
    - "trough_in(yard_trough, yard)"
    - "trough_in(north_trough, north_paddock)"
    - "trough_in(south_trough, south_paddock)"
    - trough_full(south_trough)
