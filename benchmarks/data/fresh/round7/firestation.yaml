# A fire-station support robot: a tracked base with a manipulator arm, a hose reel, a thermal
# camera on a telescopic mast and a loudspeaker. It drives between the engine bays, the hose
# tower, the equipment store, the drill yard and the watch room; handles hoses and kit, refills
# breathing-air (BA) cylinders, loads kit onto the engines, inspects ladders and logs defects,
# rings the station bell, reads thermal images and passes messages to the crew.
name: firestation
description: A fire-station support robot that drives between the bays, handles hoses, BA cylinders and kit, loads the engines, inspects ladders, reads thermal images and talks to the crew.

types:
  area: {description: a place in the fire station}
  bay: {parent: area, description: an engine bay where a fire engine is parked}
  item: {description: something the robot can carry with its gripper}
  hose: {parent: item, description: a fire hose}
  cylinder: {parent: item, description: a breathing-air cylinder of a BA set}
  kit: {parent: item, description: rescue or medical equipment carried on the engines}
  engine: {description: a fire engine}
  ladder: {description: a station ladder that needs regular inspection}
  firefighter: {description: a member of the crew}

predicates:
  robot_at: {args: [area], description: the robot is in the area}
  arm_folded: {description: the manipulator arm is folded against the robot's body}
  mast_raised: {description: the camera mast is raised}
  gripper_empty: {description: the robot's gripper holds nothing}
  holding: {args: [item], description: the robot holds the item in its gripper}
  item_at: {args: [item, area], description: the item is in the area}
  engine_in: {args: [engine, bay], description: the fire engine is parked in the bay}
  loaded_on: {args: [item, engine], description: the item is stowed on the fire engine}
  hose_rolled: {args: [hose], description: the hose is rolled up}
  hose_laid_out: {args: [hose], description: the hose is unrolled and laid out on the ground}
  pressure_checked: {args: [hose], description: a pressure reading of the hose has been taken}
  pressure_tested: {args: [hose, int], description: the hose held that test pressure in bar}
  cylinder_full: {args: [cylinder], description: the breathing-air cylinder is full}
  has_compressor: {args: [area], description: the breathing-air compressor is in the area}
  ladder_at: {args: [ladder, area], description: the ladder is in the area}
  ladder_inspected: {args: [ladder], description: an inspection report for the ladder has been filed}
  defect_logged: {args: [ladder, text], description: a defect with this note has been logged against the ladder}
  bell_button_at: {args: [area], description: the alarm bell push is in the area}
  alarm_ringing: {description: the station alarm bell is ringing}
  thermal_image_read: {args: [area], description: a thermal image of the area has been taken and read for hot spots}
  person_at: {args: [firefighter, area], description: the firefighter is in the area}
  told: {args: [firefighter, text], description: the robot has told the firefighter the message}

capabilities:
  - name: drive_to
    description: Drives the tracked base to an area of the station. The arm must be folded and the mast lowered.
    parameters:
      destination: area
      speed: {type: float, min: 0.5, max: 6.0, default: 3.0, description: driving speed in km/h}
      from: {type: area, planning_only: true, description: where the robot is before it drives}
    preconditions: [robot_at(from), arm_folded, not mast_raised, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [locomotion]
    invoke: {ros_action: firebot/drive_to}
    phrases: ["drive to the {destination}", "go to the {destination}", "move to the {destination}"]

  - name: fold_arm
    description: Folds the manipulator arm against the body for driving.
    effects: [arm_folded]
    tags: [manipulation]
    invoke: {ros_action: firebot/fold_arm}
    phrases: ["fold the arm", "fold your arm", "stow the arm"]

  - name: unfold_arm
    description: Unfolds the manipulator arm so it can grip and handle things.
    effects: [not arm_folded]
    tags: [manipulation]
    invoke: {ros_action: firebot/unfold_arm}
    phrases: ["unfold the arm", "unfold your arm", "deploy the arm"]

  - name: raise_mast
    description: Raises the camera mast to a height.
    parameters:
      height: {type: float, min: 1.0, max: 6.0, default: 4.0, description: mast height in metres}
    effects: [mast_raised]
    tags: [sensing]
    invoke: {ros_action: firebot/raise_mast}
    phrases: ["raise the mast", "raise the mast to {height} metres", "extend the mast"]

  - name: lower_mast
    description: Lowers the camera mast fully.
    effects: [not mast_raised]
    tags: [sensing]
    invoke: {ros_action: firebot/lower_mast}
    phrases: ["lower the mast", "retract the mast"]

  - name: pick_up
    description: Picks up an item in the robot's area with the gripper. The arm must be unfolded and the gripper empty.
    parameters:
      item: item
      at: {type: area, planning_only: true, description: where the item and the robot are}
    preconditions: [robot_at(at), "item_at(item, at)", gripper_empty, not arm_folded]
    effects: [holding(item), not gripper_empty, "not item_at(item, at)"]
    tags: [manipulation]
    invoke: {ros_action: firebot/pick}
    phrases: ["pick up the {item}", "grab the {item}"]

  - name: put_down
    description: Puts the held item down in the area where the robot is.
    parameters:
      item: item
      place: area
    preconditions: [holding(item), robot_at(place), not arm_folded]
    effects: ["item_at(item, place)", gripper_empty, not holding(item)]
    tags: [manipulation]
    invoke: {ros_action: firebot/place}
    phrases: ["put down the {item}", "put the {item} down in the {place}", "leave the {item} in the {place}"]

  - name: load_onto_engine
    description: Stows the held item in a locker of a fire engine parked in the robot's bay.
    parameters:
      item: item
      engine: engine
      bay: {type: bay, planning_only: true, description: the bay the engine is parked in}
    preconditions: [holding(item), robot_at(bay), "engine_in(engine, bay)", not arm_folded]
    effects: ["loaded_on(item, engine)", gripper_empty, not holding(item)]
    tags: [manipulation]
    invoke: {ros_action: firebot/load}
    phrases: ["load the {item} onto the {engine}", "put the {item} on the {engine}"]

  - name: unroll_hose
    description: Unrolls a rolled hose and lays it out in the robot's area.
    parameters:
      hose: hose
      at: {type: area, planning_only: true}
    preconditions: [robot_at(at), "item_at(hose, at)", hose_rolled(hose)]
    effects: [hose_laid_out(hose), not hose_rolled(hose)]
    tags: [hose]
    invoke: {ros_action: firebot/unroll_hose}
    phrases: ["unroll the {hose}", "lay out the {hose}"]

  - name: roll_up_hose
    description: Rolls a laid-out hose back up with the hose reel.
    parameters:
      hose: hose
      at: {type: area, planning_only: true}
    preconditions: [robot_at(at), "item_at(hose, at)", hose_laid_out(hose)]
    effects: [hose_rolled(hose), not hose_laid_out(hose)]
    tags: [hose]
    invoke: {ros_action: firebot/roll_hose}
    phrases: ["roll up the {hose}", "roll the {hose} up"]

  - name: test_hose_pressure
    description: Pressurises a laid-out hose and checks that it holds the test pressure.
    parameters:
      hose: hose
      pressure: {type: int, min: 5, max: 20, default: 10, description: test pressure in bar}
      at: {type: area, planning_only: true}
    preconditions: [robot_at(at), "item_at(hose, at)", hose_laid_out(hose)]
    effects: [pressure_checked(hose), "pressure_tested(hose, pressure)"]
    tags: [hose, sensing]
    invoke: {ros_action: firebot/pressure_test}
    phrases: ["check the pressure of the {hose}", "pressure test the {hose} at {pressure} bar", "test the {hose}"]

  - name: refill_cylinder
    description: Refills a breathing-air cylinder at the compressor. The cylinder must stand at the compressor and the arm be unfolded to connect it.
    parameters:
      cylinder: cylinder
      pressure: {type: int, min: 200, max: 300, default: 300, description: fill pressure in bar}
      at: {type: area, planning_only: true}
    preconditions: [robot_at(at), has_compressor(at), "item_at(cylinder, at)", not arm_folded]
    effects: [cylinder_full(cylinder)]
    tags: [breathing_air]
    invoke: {ros_action: firebot/refill_cylinder}
    phrases: ["refill the {cylinder}", "fill up the {cylinder}"]

  - name: inspect_ladder
    description: Inspects a ladder rung by rung with the arm and files an inspection report.
    parameters:
      ladder: ladder
      at: {type: area, planning_only: true}
    preconditions: [robot_at(at), "ladder_at(ladder, at)", not arm_folded]
    effects: [ladder_inspected(ladder)]
    tags: [inspection]
    invoke: {ros_action: firebot/inspect_ladder}
    phrases: ["inspect the {ladder}", "check the {ladder}"]

  - name: log_defect
    description: Logs a defect against an inspected ladder in the station's defect book.
    parameters:
      ladder: ladder
      note: {type: text, description: what is wrong with the ladder}
    preconditions: [ladder_inspected(ladder)]
    effects: ["defect_logged(ladder, note)"]
    tags: [inspection]
    invoke: {ros_service: firebot/log_defect}
    phrases: ["log a defect on the {ladder} saying {note}", "record the defect {note} on the {ladder}"]

  - name: ring_alarm_bell
    description: Rings the station alarm bell with the bell push in the watch room.
    parameters:
      at: {type: area, planning_only: true}
    preconditions: [robot_at(at), bell_button_at(at)]
    effects: [alarm_ringing]
    tags: [alarm]
    invoke: {ros_service: firebot/ring_bell}
    phrases: ["ring the alarm bell", "ring the bell", "sound the alarm"]

  - name: silence_alarm_bell
    description: Silences the station alarm bell.
    parameters:
      at: {type: area, planning_only: true}
    preconditions: [robot_at(at), bell_button_at(at), alarm_ringing]
    effects: [not alarm_ringing]
    tags: [alarm]
    invoke: {ros_service: firebot/silence_bell}
    phrases: ["silence the bell", "switch off the alarm bell"]

  - name: read_thermal_image
    description: Takes a thermal image of the area with the mast camera and reads it for hot spots. The mast must be raised.
    parameters:
      area: area
    preconditions: [robot_at(area), mast_raised]
    effects: [thermal_image_read(area)]
    tags: [sensing]
    invoke: {ros_action: firebot/thermal_image}
    phrases: ["take a thermal image of the {area}", "scan the {area} with the thermal camera"]

  - name: tell_firefighter
    description: Tells a firefighter in the robot's area a message over the loudspeaker.
    parameters:
      firefighter: firefighter
      message: {type: text, description: the message to say}
      at: {type: area, planning_only: true}
    preconditions: [robot_at(at), "person_at(firefighter, at)"]
    effects: ["told(firefighter, message)"]
    tags: [speech]
    invoke: {ros_service: firebot/speak}
    phrases: ["tell {firefighter} {message}", "say {message} to {firefighter}"]

world:
  objects:
    engine_bay_1: {type: bay, aliases: [bay 1, bay one]}
    engine_bay_2: {type: bay, aliases: [bay 2, bay two]}
    engine_bay_3: {type: bay, aliases: [bay 3, bay three]}
    hose_tower: {type: area, aliases: [tower]}
    equipment_store: {type: area, aliases: [store, stores, kit room]}
    drill_yard: {type: area, aliases: [yard]}
    watch_room: {type: area, aliases: [watch office]}
    pump_ladder: {type: engine, aliases: [fire engine, engine, pump], attributes: {call_sign: E21P1, kind: pump ladder}}
    rescue_tender: {type: engine, aliases: [fire engine, engine, tender], attributes: {call_sign: E21R6, kind: rescue tender}}
    hose_1: {type: hose, aliases: [hose, delivery hose], attributes: {size: large, diameter: 70 mm, colour: red}}
    hose_2: {type: hose, aliases: [hose, delivery hose], attributes: {size: small, diameter: 45 mm, colour: blue}}
    hose_3: {type: hose, aliases: [hose, delivery hose], attributes: {size: medium, diameter: 51 mm, colour: yellow}}
    cylinder_1: {type: cylinder, aliases: [air cylinder, BA cylinder], attributes: {owner: priya}}
    cylinder_2: {type: cylinder, aliases: [air cylinder, BA cylinder], attributes: {owner: tom}}
    cylinder_3: {type: cylinder, aliases: [air cylinder, BA cylinder], attributes: {owner: marcus}}
    first_aid_kit: {type: kit, aliases: [first-aid kit, trauma bag, medical bag], attributes: {colour: green}}
    hydraulic_cutter: {type: kit, aliases: [cutter, cutters]}
    hydraulic_spreader: {type: kit, aliases: [spreader]}
    ladder_1: {type: ladder, aliases: [extension ladder], attributes: {kind: extension ladder, length: 13.5 m}}
    ladder_2: {type: ladder, aliases: [roof ladder], attributes: {kind: roof ladder, length: 4 m}}
    ladder_3: {type: ladder, aliases: [extension ladder], attributes: {kind: extension ladder, length: 10.5 m}}
    priya: {type: firefighter, attributes: {role: watch manager}}
    tom: {type: firefighter, attributes: {role: firefighter}}
    marcus: {type: firefighter, attributes: {role: crew manager}}
  facts:
    - robot_at(equipment_store)
    - arm_folded
    - gripper_empty
    - "item_at(hose_1, hose_tower)"
    - "item_at(hose_2, hose_tower)"
    - "item_at(hose_3, drill_yard)"
    - hose_rolled(hose_1)
    - hose_rolled(hose_2)
    - hose_laid_out(hose_3)
    - "item_at(cylinder_1, equipment_store)"
    - "item_at(cylinder_2, equipment_store)"
    - "item_at(cylinder_3, engine_bay_2)"
    - cylinder_full(cylinder_2)
    - "item_at(first_aid_kit, equipment_store)"
    - "item_at(hydraulic_cutter, equipment_store)"
    - "item_at(hydraulic_spreader, equipment_store)"
    - has_compressor(equipment_store)
    - bell_button_at(watch_room)
    - "engine_in(pump_ladder, engine_bay_1)"
    - "engine_in(rescue_tender, engine_bay_2)"
    - "ladder_at(ladder_1, drill_yard)"
    - "ladder_at(ladder_2, drill_yard)"
    - "ladder_at(ladder_3, hose_tower)"
    - "person_at(priya, watch_room)"
    - "person_at(tom, drill_yard)"
    - "person_at(marcus, engine_bay_1)"
