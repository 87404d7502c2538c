# A fitness-centre assistant robot: walks between the gym's areas with its arm lowered,
# carries gear (dumbbells, kettlebells, mats, towels) back to racks or to members, wipes down
# machines, runs treadmills, unlocks lockers, works the lights and the sound system, makes
# announcements and prints receipts at the front desk.
name: gym
description: A fitness-centre robot that tidies gear, wipes machines, runs treadmills, unlocks lockers, controls lights and music, and helps at the reception desk.

constants:
  reception: area

types:
  place: {description: somewhere in the gym the robot can stand}
  area: {parent: place, description: a room or zone of the gym}
  storage: {parent: place, description: "a rack, shelf or stand where gear is kept"}
  gear: {description: a piece of equipment the robot can carry}
  dumbbell: {parent: gear}
  kettlebell: {parent: gear}
  mat: {parent: gear, description: an exercise or yoga mat}
  towel: {parent: gear}
  bottle: {parent: gear, description: a water bottle}
  machine: {description: a fixed piece of gym equipment}
  treadmill: {parent: machine}
  bench: {parent: machine, description: a weight bench}
  locker: {description: a member's locker in the changing room}
  member: {description: a person who trains at the gym}

predicates:
  robot_at: {args: [place], description: the robot stands at the place}
  gear_at: {args: [gear, place], description: the gear lies at the place}
  holding: {args: [gear], description: the robot holds the gear in its gripper}
  gripper_empty: {description: the robot's gripper holds nothing}
  arm_up: {description: the robot's arm is raised}
  handed: {args: [gear, member], description: the robot has handed the gear to the member}
  member_at: {args: [member, place], description: the member is at the place}
  storage_in: {args: [storage, area], description: the rack or shelf stands in the area}
  machine_in: {args: [machine, area], description: the machine stands in the area}
  locker_in: {args: [locker, area], description: the locker is in the area}
  dirty: {args: [machine], description: the machine is sweaty and needs wiping}
  sanitized: {args: [machine], description: the machine has been wiped and disinfected}
  treadmill_running: {args: [treadmill], description: the treadmill belt is running}
  timer_set: {args: [treadmill, int], description: the treadmill's session timer is set to that many minutes}
  belt_speed: {args: [treadmill, float], description: the treadmill belt runs at that many kilometres per hour}
  locked: {args: [locker], description: the locker is locked}
  lights_on: {args: [area], description: the ceiling lights of the area are on}
  music_playing: {args: [text], description: the sound system plays that playlist}
  volume_at: {args: [int], description: the sound system's volume in percent}
  announced: {args: [text], description: the robot has announced the message over the speakers}
  receipt_printed: {args: [member], description: a receipt for the member has been printed at the desk}

capabilities:
  - name: walk_to
    description: Drives to a place in the gym; the arm must be lowered first for safety.
    parameters:
      destination: place
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), not arm_up, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [mobility]
    invoke: {ros_action: gym/walk_to}
    phrases: ["go to the {destination}", "walk over to the {destination}", "head to the {destination}"]

  - name: pick_up
    description: Picks up a piece of gear at the robot's place with the empty gripper.
    parameters:
      gear: gear
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "gear_at(gear, at)", gripper_empty]
    effects: [holding(gear), not gripper_empty, "not gear_at(gear, at)"]
    tags: [handling]
    invoke: {ros_action: gym/pick_up}
    phrases: ["pick up the {gear}", "grab the {gear}", "collect the {gear}"]

  - name: put_down
    description: Puts the held gear down at the robot's place, for example back on its rack.
    parameters:
      gear: gear
      place: place
    preconditions: [holding(gear), robot_at(place)]
    effects: ["gear_at(gear, place)", gripper_empty, not holding(gear)]
    tags: [handling]
    invoke: {ros_action: gym/put_down}
    phrases: ["put the {gear} on the {place}", "return the {gear} to the {place}", "rerack the {gear} on the {place}"]

  - name: hand_over
    description: Hands the held gear to a member standing at the robot's place.
    parameters:
      gear: gear
      member: member
      at: {type: place, planning_only: true}
    preconditions: [holding(gear), robot_at(at), "member_at(member, at)"]
    effects: ["handed(gear, member)", gripper_empty, not holding(gear)]
    tags: [handling]
    invoke: {ros_action: gym/hand_over}
    phrases: ["give the {gear} to {member}", "hand {member} the {gear}"]

  - name: wipe_down
    description: Wipes and disinfects a machine in the robot's area.
    parameters:
      machine: machine
      at: {type: area, planning_only: true}
    preconditions: [robot_at(at), "machine_in(machine, at)"]
    effects: [sanitized(machine), not dirty(machine)]
    tags: [cleaning]
    invoke: {ros_action: gym/wipe_down}
    phrases: ["wipe down the {machine}", "clean the {machine}", "disinfect the {machine}"]

  - name: start_treadmill
    description: Starts a treadmill in the robot's area with a session timer and a belt speed.
    parameters:
      treadmill: treadmill
      minutes: {type: int, min: 1, max: 120, default: 30, description: minutes}
      speed: {type: float, min: 1.0, max: 20.0, default: 5.0, description: kilometres per hour}
      at: {type: area, planning_only: true}
    preconditions: [robot_at(at), "machine_in(treadmill, at)", not treadmill_running(treadmill)]
    effects: [treadmill_running(treadmill), "timer_set(treadmill, minutes)", "belt_speed(treadmill, speed)"]
    tags: [machines]
    invoke: {ros_service: gym/start_treadmill}
    phrases: ["start the {treadmill}", "start the {treadmill} for {minutes} minutes", "set the {treadmill} to {speed} km/h"]

  - name: stop_treadmill
    description: Stops a running treadmill in the robot's area.
    parameters:
      treadmill: treadmill
      at: {type: area, planning_only: true}
    preconditions: [robot_at(at), "machine_in(treadmill, at)", treadmill_running(treadmill)]
    effects: [not treadmill_running(treadmill)]
    tags: [machines]
    invoke: {ros_service: gym/stop_treadmill}
    phrases: ["stop the {treadmill}", "halt the {treadmill} belt"]

  - name: unlock_locker
    description: Unlocks a locker in the robot's area with the master key.
    parameters:
      locker: locker
      at: {type: area, planning_only: true}
    preconditions: [robot_at(at), "locker_in(locker, at)", locked(locker)]
    effects: [not locked(locker)]
    tags: [lockers]
    invoke: {ros_service: gym/unlock_locker}
    phrases: ["unlock the {locker}", "open the {locker}"]

  - name: lower_arm
    description: Lowers the robot's own arm to its driving position.
    parameters: {}
    preconditions: [arm_up]
    effects: [not arm_up]
    tags: [body]
    invoke: {ros_action: gym/lower_arm}
    phrases: ["lower your arm", "put your arm down"]

  - name: lights_on
    description: Switches on the ceiling lights of an area.
    parameters:
      area: area
    effects: [lights_on(area)]
    tags: [building]
    invoke: {ros_service: gym/lights_on}
    phrases: ["turn on the lights in the {area}", "switch on the {area} lights"]

  - name: lights_off
    description: Switches off the ceiling lights of an area.
    parameters:
      area: area
    preconditions: [lights_on(area)]
    effects: [not lights_on(area)]
    tags: [building]
    invoke: {ros_service: gym/lights_off}
    phrases: ["turn off the lights in the {area}", "switch off the {area} lights"]

  - name: play_music
    description: Plays a playlist on the gym's sound system at a volume.
    parameters:
      playlist: {type: text, choices: [pop, rock, chill, hiit], default: pop, description: the playlist}
      volume: {type: int, min: 0, max: 100, default: 50, description: percent}
    effects: [music_playing(playlist), volume_at(volume)]
    tags: [sound]
    invoke: {ros_service: gym/play_music}
    phrases: ["play {playlist} music", "put on the {playlist} playlist", "play some music at {volume} percent"]

  - name: announce
    description: Announces a message over the gym's speakers.
    parameters:
      message: {type: text, description: the words to announce}
    effects: [announced(message)]
    tags: [sound]
    invoke: {ros_service: gym/announce}
    phrases: ["announce {message}", "make an announcement saying {message}"]

  - name: print_receipt
    description: Prints a receipt for a member at the reception desk printer.
    parameters:
      member: member
    preconditions: [robot_at(reception)]
    effects: [receipt_printed(member)]
    tags: [reception]
    invoke: {ros_service: gym/print_receipt}
    phrases: ["print a receipt for {member}", "print {member}'s receipt"]

world:
  objects:
    reception: {type: area, aliases: [front desk, reception desk, desk]}
    weights_area: {type: area, aliases: [weight room, free weights area]}
    cardio_zone: {type: area, aliases: [cardio area, cardio]}
    stretch_zone: {type: area, aliases: [stretching area, stretching zone]}
    locker_room: {type: area, aliases: [changing room]}
    dumbbell_rack: {type: storage, aliases: [rack]}
    kettlebell_rack: {type: storage, aliases: [rack]}
    mat_shelf: {type: storage, aliases: [shelf]}
    towel_shelf: {type: storage, aliases: [shelf]}
    dumbbell_1: {type: dumbbell, attributes: {colour: red, size: small, weight: 5 kg}}
    dumbbell_2: {type: dumbbell, attributes: {colour: blue, size: large, weight: 20 kg}}
    dumbbell_3: {type: dumbbell, attributes: {colour: grey, size: medium, weight: 10 kg}}
    kettlebell_1: {type: kettlebell, attributes: {colour: black, weight: 16 kg}}
    kettlebell_2: {type: kettlebell, attributes: {colour: orange, weight: 8 kg}}
    mat_1: {type: mat, aliases: [yoga mat], attributes: {colour: purple}}
    mat_2: {type: mat, aliases: [yoga mat], attributes: {colour: green}}
    mat_3: {type: mat, aliases: [yoga mat], attributes: {colour: blue}}
    towel_1: {type: towel, attributes: {colour: white}}
    towel_2: {type: towel, attributes: {colour: white}}
    towel_3: {type: towel, attributes: {colour: grey}}
    water_bottle: {type: bottle, attributes: {owner: maria}}
    treadmill_1: treadmill
    treadmill_2: treadmill
    treadmill_3: treadmill
    bench_1: {type: bench, attributes: {kind: flat bench}}
    bench_2: {type: bench, attributes: {kind: incline bench}}
    locker_1: {type: locker, attributes: {owner: tom}}
    locker_2: {type: locker, attributes: {owner: maria}}
    locker_3: {type: locker, attributes: {owner: priya}}
    locker_4: locker
    maria: {type: member, description: a member on the treadmills}
    tom: {type: member, description: a member lifting weights}
    priya: {type: member, description: a member checking in at the desk}
  facts:
    - robot_at(reception)
    - arm_up
    - gripper_empty
    - "storage_in(dumbbell_rack, weights_area)"
    - "storage_in(kettlebell_rack, weights_area)"
    - "storage_in(mat_shelf, stretch_zone)"
    - "storage_in(towel_shelf, locker_room)"
    - "gear_at(dumbbell_1, weights_area)"
    - "gear_at(dumbbell_2, weights_area)"
    - "gear_at(dumbbell_3, dumbbell_rack)"
    - "gear_at(kettlebell_1, stretch_zone)"
    - "gear_at(kettlebell_2, kettlebell_rack)"
    - "gear_at(mat_1, stretch_zone)"
    - "gear_at(mat_2, stretch_zone)"
    - "gear_at(mat_3, mat_shelf)"
    - "gear_at(towel_1, towel_shelf)"
    - "gear_at(towel_2, cardio_zone)"
    - "gear_at(towel_3, towel_shelf)"
    - "gear_at(water_bottle, cardio_zone)"
    - "machine_in(treadmill_1, cardio_zone)"
    - "machine_in(treadmill_2, cardio_zone)"
    - "machine_in(treadmill_3, cardio_zone)"
    - "machine_in(bench_1, weights_area)"
    - "machine_in(bench_2, weights_area)"
    - "locker_in(locker_1, locker_room)"
    - "locker_in(locker_2, locker_room)"
    - "locker_in(locker_3, locker_room)"
    - "locker_in(locker_4, locker_room)"
    - dirty(bench_1)
    - dirty(treadmill_2)
    - treadmill_running(treadmill_3)
    - locked(locker_1)
    - locked(locker_2)
    - locked(locker_3)
    - lights_on(reception)
    - lights_on(weights_area)
    - lights_on(cardio_zone)
    - lights_on(locker_room)
    - "member_at(maria, cardio_zone)"
    - "member_at(tom, weights_area)"
    - "member_at(priya, reception)"
