# A campsite helper robot: a small wheeled rover with one gripper and a headlamp that fetches and
# carries things around the site, fills water containers at the tap, lights and puts out fires,
# lights lanterns, throws litter away, pins notices on the board and passes messages to people.
name: campsite
description: A campsite helper robot that drives between pitches and facilities, carries one thing at a time, fetches water, tends the fire pits, lights lanterns, bins litter and passes on messages.

types:
  place: {parent: object, description: a spot on the campsite the robot can drive to}
  pitch: {parent: place, description: a numbered camping pitch}
  fire_pit: {parent: place, description: a stone ring for a campfire}
  tap: {parent: place, description: a water tap}
  board: {parent: place, description: a notice board}
  item: {parent: object, description: a thing the robot can carry in its gripper}
  lantern: {parent: item, description: a camping lantern}
  water_container: {parent: item, description: a container for water}
  firewood: {parent: item, description: a bundle of firewood}
  rubbish: {parent: item, description: litter left lying around}
  bin: {parent: object, description: a wheelie bin for waste}
  person: {parent: object, description: someone on the campsite}
  camper: {parent: person, description: a guest staying on a pitch}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  item_at: {args: [item, place], description: the item is at the place}
  holding: {args: [item], description: the robot holds the item in its gripper}
  gripper_empty: {description: the robot's gripper holds nothing}
  headlamp_on: {description: the robot's headlamp is switched on}
  person_at: {args: [person, place], description: the person is at the place}
  has: {args: [person, item], description: the person has been given the item}
  full: {args: [water_container], description: the water container is full of water}
  fire_lit: {args: [fire_pit], description: a fire is burning in the fire pit}
  lantern_lit: {args: [lantern], description: the lantern is lit}
  bin_at: {args: [bin, place], description: the bin stands at the place}
  in_bin: {args: [item, bin], description: the item has been thrown away in the bin}
  notice_posted: {args: [text], description: a notice with the text is pinned on the notice board}
  told: {args: [person, text], description: the robot has told the person the message}
  waited: {args: [int], description: the robot has waited that many minutes}

capabilities:
  - name: drive_to
    description: Drives the robot to a place on the campsite.
    parameters:
      destination: place
      from: {type: place, planning_only: true, description: where the robot is before it drives}
    preconditions: [robot_at(from), from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [locomotion]
    invoke: {ros_action: camp/drive_to}
    phrases: ["drive to the {destination}", "go to the {destination}", "head over to the {destination}"]

  - name: pick_up
    description: Picks up an item at the robot's place with the empty gripper.
    parameters:
      thing: item
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_at(thing, at)", gripper_empty]
    effects: [holding(thing), not gripper_empty, "not item_at(thing, at)"]
    tags: [manipulation]
    invoke: {ros_action: camp/pick_up}
    phrases: ["pick up the {thing}", "grab the {thing}", "fetch the {thing}"]

  - name: put_down
    description: Puts the held item down at the robot's place.
    parameters:
      thing: item
      place: place
    preconditions: [holding(thing), robot_at(place)]
    effects: ["item_at(thing, place)", gripper_empty, not holding(thing)]
    tags: [manipulation]
    invoke: {ros_action: camp/put_down}
    phrases: ["put down the {thing} at the {place}", "leave the {thing} at the {place}", "drop off the {thing} at the {place}"]

  - name: give_item
    description: Gives the held item to a person standing where the robot is.
    parameters:
      thing: item
      person: person
      at: {type: place, planning_only: true}
    preconditions: [holding(thing), robot_at(at), "person_at(person, at)"]
    effects: ["has(person, thing)", gripper_empty, not holding(thing)]
    tags: [manipulation, social]
    invoke: {ros_action: camp/give}
    phrases: ["give the {thing} to {person}", "give {person} the {thing}", "pass the {thing} to {person}"]

  - name: throw_away
    description: Throws the held item away in a bin where the robot is.
    parameters:
      thing: item
      bin: bin
      at: {type: place, planning_only: true}
    preconditions: [holding(thing), robot_at(at), "bin_at(bin, at)"]
    effects: ["in_bin(thing, bin)", gripper_empty, not holding(thing)]
    tags: [manipulation, cleaning]
    invoke: {ros_action: camp/throw_away}
    phrases: ["throw the {thing} in the {bin}", "throw away the {thing} in the {bin}", "dispose of the {thing} in the {bin}"]

  - name: fill_container
    description: Fills the held water container with water at a tap.
    parameters:
      container: water_container
      at: {type: tap, planning_only: true}
    preconditions: [holding(container), robot_at(at), not full(container)]
    effects: [full(container)]
    tags: [water]
    invoke: {ros_action: camp/fill}
    phrases: ["fill the {container}", "fill up the {container}", "fill the {container} with water"]

  - name: light_fire
    description: Lights a fire in a fire pit that has firewood in it.
    parameters:
      pit: fire_pit
      wood: {type: firewood, planning_only: true, description: the firewood in the pit}
    preconditions: [robot_at(pit), "item_at(wood, pit)", not fire_lit(pit)]
    effects: [fire_lit(pit)]
    tags: [fire]
    invoke: {ros_action: camp/light_fire}
    phrases: ["light the {pit}", "light a fire in the {pit}", "start a fire in the {pit}"]

  - name: put_out_fire
    description: Puts out the fire in a fire pit by pouring the held full water container over it.
    parameters:
      pit: fire_pit
      container: {type: water_container, planning_only: true, description: the container the robot holds}
    preconditions: [robot_at(pit), fire_lit(pit), holding(container), full(container)]
    effects: [not fire_lit(pit), not full(container)]
    tags: [fire, water]
    invoke: {ros_action: camp/put_out_fire}
    phrases: ["put out the fire in the {pit}", "put out the {pit}", "extinguish the {pit}"]

  - name: light_lantern
    description: Lights a lantern the robot holds.
    parameters:
      lantern: lantern
    preconditions: [holding(lantern), not lantern_lit(lantern)]
    effects: [lantern_lit(lantern)]
    tags: [lighting]
    invoke: {ros_service: camp/light_lantern}
    phrases: ["light the {lantern}", "switch on the {lantern}", "turn on the {lantern}"]

  - name: switch_on_headlamp
    description: Switches the robot's headlamp on.
    preconditions: [not headlamp_on]
    effects: [headlamp_on]
    tags: [lighting]
    invoke: {ros_service: camp/headlamp_on}
    phrases: ["switch on your headlamp", "turn on the headlamp"]

  - name: switch_off_headlamp
    description: Switches the robot's headlamp off.
    preconditions: [headlamp_on]
    effects: [not headlamp_on]
    tags: [lighting]
    invoke: {ros_service: camp/headlamp_off}
    phrases: ["switch off your headlamp", "turn off the headlamp"]

  - name: post_notice
    description: Prints a notice and pins it on the notice board.
    parameters:
      message: {type: text, description: the text of the notice}
      board: {type: board, planning_only: true}
    preconditions: [robot_at(board)]
    effects: [notice_posted(message)]
    tags: [communication]
    invoke: {ros_action: camp/post_notice}
    phrases: ["post a notice saying {message}", "pin up a notice saying {message}", "put up a notice saying {message}"]

  - name: tell_person
    description: Tells a person standing where the robot is a message.
    parameters:
      person: person
      message: {type: text, description: the message to speak}
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "person_at(person, at)"]
    effects: ["told(person, message)"]
    tags: [communication, social]
    invoke: {ros_service: camp/tell}
    phrases: ["tell {person} {message}", "let {person} know {message}"]

  - name: wait
    description: Waits for a number of minutes.
    parameters:
      minutes: {type: int, min: 1, max: 240, description: minutes}
    effects: [waited(minutes)]
    tags: [timing]
    invoke: {ros_action: camp/wait}
    phrases: ["wait {minutes} minutes", "wait for {minutes} minutes"]

world:
  objects:
    reception: {type: place, aliases: [office, site office]}
    main_gate: {type: place, aliases: [gate, entrance]}
    woodshed: {type: place, aliases: [wood store]}
    shower_block: {type: place, aliases: [showers]}
    bin_store: {type: place, aliases: [bin area]}
    water_tap: {type: tap, aliases: [tap, standpipe]}
    notice_board: {type: board, aliases: [board]}
    pitch_1: pitch
    pitch_2: pitch
    pitch_3: pitch
    pitch_4: pitch
    main_fire_pit: {type: fire_pit, aliases: [campfire, main fire], attributes: {size: large}}
    lakeside_fire_pit: {type: fire_pit, aliases: [lakeside pit, lakeside fire], attributes: {size: small}}
    yellow_lantern: {type: lantern, aliases: [lantern], attributes: {colour: yellow, size: large}}
    green_lantern: {type: lantern, aliases: [lantern], attributes: {colour: green, size: small}}
    blue_jerrycan: {type: water_container, aliases: [jerrycan, water carrier], attributes: {colour: blue, size: large}}
    grey_jerrycan: {type: water_container, aliases: [jerrycan, water carrier], attributes: {colour: grey, size: small}}
    fire_bucket: {type: water_container, aliases: [bucket], attributes: {colour: red}}
    oak_logs: {type: firewood, aliases: [logs], attributes: {wood: oak}}
    pine_logs: {type: firewood, aliases: [logs], attributes: {wood: pine}}
    crisp_packet: {type: rubbish, aliases: [wrapper]}
    empty_cans: {type: rubbish, aliases: [cans, tins]}
    glass_bottle: {type: rubbish, aliases: [bottle, empty bottle]}
    waste_bin: {type: bin, aliases: [general waste, black bin], attributes: {colour: black}}
    recycling_bin: {type: bin, aliases: [recycling], attributes: {colour: green}}
    anna: {type: camper, description: the camper on pitch 2}
    tom: {type: camper, description: the camper on pitch 4}
    maggie: {type: person, aliases: [warden, site warden], description: the site warden}
  facts:
    - robot_at(reception)
    - gripper_empty
    - "item_at(yellow_lantern, shower_block)"
    - "item_at(green_lantern, pitch_1)"
    - "item_at(blue_jerrycan, shower_block)"
    - "item_at(grey_jerrycan, pitch_2)"
    - "item_at(fire_bucket, main_fire_pit)"
    - full(fire_bucket)
    - fire_lit(main_fire_pit)
    - "item_at(oak_logs, woodshed)"
    - "item_at(pine_logs, woodshed)"
    - "item_at(crisp_packet, pitch_3)"
    - "item_at(empty_cans, main_fire_pit)"
    - "item_at(glass_bottle, pitch_4)"
    - "bin_at(waste_bin, bin_store)"
    - "bin_at(recycling_bin, bin_store)"
    - "person_at(anna, pitch_2)"
    - "person_at(tom, pitch_4)"
    - "person_at(maggie, reception)"
