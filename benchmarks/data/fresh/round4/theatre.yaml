# A theatre stagehand robot: a heavy tracked base with a lifting fork for scenery, a clamp arm
# for hand props, a mast carrying a spotlight and a small fog nozzle, a speaker for calls to the
# cast and a headset link to the stage manager. It drives between the wings, the prop store, the
# fly gallery and the stage, carries and sets props and scenery, flies numbered lines in and out,
# runs cues and lays spike marks with tape.
name: theatre
description: A stagehand robot that moves props and scenery, flies lines, runs the spotlight, fog and cues, marks positions with tape and calls the cast.

types:
  place: {description: an area of the theatre the robot can drive to}
  wing: {parent: place, description: a side wing beside the stage}
  item: {description: something the robot can carry}
  prop: {parent: item, description: a hand prop the clamp arm can carry}
  scenery: {parent: item, description: a scenery piece carried on the lifting fork}
  flown_piece: {description: a piece of scenery or lighting hung on a fly line}
  line: {description: a numbered fly line in the fly gallery}
  cue: {description: a lighting or sound cue in the prompt book}
  position: {description: a position on the stage floor that can carry a spike mark}
  actor: {description: a member of the cast}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  prop_at: {args: [prop, place], description: the prop is set at the place}
  holding: {args: [prop], description: the clamp arm holds the prop}
  arm_empty: {description: the clamp arm holds nothing}
  arm_folded: {description: the clamp arm is folded against the robot's body}
  scenery_at: {args: [scenery, place], description: the scenery piece stands at the place}
  on_fork: {args: [scenery], description: the scenery piece is loaded on the lifting fork}
  fork_empty: {description: nothing is loaded on the lifting fork}
  mast_raised: {description: the mast with the spotlight and the fog nozzle is raised}
  spotlight_on: {description: the robot's spotlight is switched on}
  spot_level: {args: [int], description: the spotlight has been set to this level in percent}
  fogged: {args: [place, float], description: fog has been released at the place for that many seconds}
  hangs_on: {args: [flown_piece, line], description: the piece hangs on the fly line}
  line_in: {args: [line], description: the line is flown in and its piece is lowered to its stage position}
  headset_linked: {description: the headset link to the stage manager is connected}
  cue_run: {args: [cue], description: the cue has been run}
  spike_mark: {args: [position, text], description: a spike mark of tape in that colour is on the position}
  announced: {args: [text], description: the call has been announced to the cast over the speaker}
  actor_at: {args: [actor, place], description: the actor is at the place}
  has_prop: {args: [actor, prop], description: the actor has been handed the prop}

constants:
  stage: place
  fly_gallery: place

capabilities:
  - name: drive_to
    description: Drives the tracked base to a place. The mast must be lowered while driving.
    parameters:
      destination: place
      speed: {type: float, min: 0.1, max: 1.5, default: 0.5, description: metres per second}
      from: {type: place, planning_only: true, description: where the robot is before it drives}
    preconditions: [robot_at(from), not mast_raised, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [locomotion]
    invoke: {ros_action: stagehand/drive_to}
    phrases: ["drive to the {destination}", "go to the {destination}", "move to the {destination}"]

  - name: pick_prop
    description: Unfolds the clamp arm and picks up a prop at the robot's place.
    parameters:
      prop: prop
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "prop_at(prop, at)", arm_empty]
    effects: [holding(prop), not arm_empty, "not prop_at(prop, at)", not arm_folded]
    tags: [props]
    invoke: {ros_action: stagehand/clamp_pick}
    phrases: ["pick up the {prop}", "grab the {prop}", "take the {prop}"]

  - name: set_prop
    description: Sets the prop the clamp arm holds down at the robot's place.
    parameters:
      prop: prop
      place: place
    preconditions: [holding(prop), robot_at(place)]
    effects: ["prop_at(prop, place)", arm_empty, not holding(prop)]
    tags: [props]
    invoke: {ros_action: stagehand/clamp_place}
    phrases: ["set the {prop} on the {place}", "put the {prop} down", "place the {prop} in the {place}"]

  - name: hand_prop
    description: Hands the prop the clamp arm holds to an actor at the robot's place.
    parameters:
      prop: prop
      actor: actor
      at: {type: place, planning_only: true}
    preconditions: [holding(prop), robot_at(at), "actor_at(actor, at)"]
    effects: ["has_prop(actor, prop)", arm_empty, not holding(prop)]
    tags: [props]
    invoke: {ros_action: stagehand/clamp_hand_over}
    phrases: ["hand the {prop} to {actor}", "give {actor} the {prop}"]

  - name: fold_arm
    description: Folds the empty clamp arm against the body, out of the way of the fork.
    preconditions: [arm_empty, not arm_folded]
    effects: [arm_folded]
    tags: [props]
    invoke: {ros_service: stagehand/fold_arm}
    phrases: ["fold the arm", "tuck the clamp arm in"]

  - name: load_scenery
    description: Lifts a scenery piece at the robot's place onto the fork. The clamp arm must be folded.
    parameters:
      piece: scenery
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "scenery_at(piece, at)", fork_empty, arm_folded]
    effects: [on_fork(piece), not fork_empty, "not scenery_at(piece, at)"]
    tags: [scenery]
    invoke: {ros_action: stagehand/fork_load}
    phrases: ["load the {piece}", "lift the {piece} onto the fork"]

  - name: unload_scenery
    description: Sets the scenery piece on the fork down at the robot's place.
    parameters:
      piece: scenery
      place: place
    preconditions: [on_fork(piece), robot_at(place)]
    effects: ["scenery_at(piece, place)", fork_empty, not on_fork(piece)]
    tags: [scenery]
    invoke: {ros_action: stagehand/fork_unload}
    phrases: ["unload the {piece}", "set the {piece} down on the {place}"]

  - name: raise_mast
    description: Raises the mast that carries the spotlight and the fog nozzle.
    preconditions: [not mast_raised]
    effects: [mast_raised]
    tags: [mast]
    invoke: {ros_action: stagehand/mast_up}
    phrases: ["raise the mast", "put the mast up"]

  - name: lower_mast
    description: Lowers the mast. The spotlight must be off first.
    preconditions: [mast_raised, not spotlight_on]
    effects: [not mast_raised]
    tags: [mast]
    invoke: {ros_action: stagehand/mast_down}
    phrases: ["lower the mast", "bring the mast down"]

  - name: set_spotlight
    description: Switches the spotlight on at a level. The mast must be raised.
    parameters:
      level: {type: int, min: 1, max: 100, default: 100, description: percent}
    preconditions: [mast_raised]
    effects: [spotlight_on, spot_level(level)]
    tags: [lighting]
    invoke: {ros_service: stagehand/spotlight}
    phrases: ["set the spotlight to {level} percent", "bring the spot up to {level}", "turn the spotlight on"]

  - name: spotlight_off
    description: Switches the spotlight off.
    preconditions: [spotlight_on]
    effects: [not spotlight_on]
    tags: [lighting]
    invoke: {ros_service: stagehand/spotlight_off}
    phrases: ["switch the spotlight off", "kill the spot"]

  - name: release_fog
    description: Releases fog from the nozzle on the mast at the robot's place. The mast must be raised.
    parameters:
      duration: {type: float, min: 1, max: 60, default: 5, description: seconds}
      at: {type: place, planning_only: true}
    preconditions: [mast_raised, robot_at(at)]
    effects: ["fogged(at, duration)"]
    tags: [effects]
    invoke: {ros_action: stagehand/fog}
    phrases: ["release fog for {duration} seconds", "run the fog machine"]

  - name: fly_in
    description: Lowers a fly line in from the fly gallery, bringing its piece down to the stage. The clamp arm must be empty to work the rope.
    parameters:
      line: line
    preconditions: [robot_at(fly_gallery), arm_empty, not line_in(line)]
    effects: [line_in(line)]
    tags: [flying]
    invoke: {ros_action: stagehand/fly_in}
    phrases: ["fly in {line}", "lower {line}"]

  - name: fly_out
    description: Raises a fly line out from the fly gallery, taking its piece up out of sight. The clamp arm must be empty to work the rope.
    parameters:
      line: line
    preconditions: [robot_at(fly_gallery), arm_empty, line_in(line)]
    effects: [not line_in(line)]
    tags: [flying]
    invoke: {ros_action: stagehand/fly_out}
    phrases: ["fly out {line}", "raise {line}"]

  - name: connect_headset
    description: Connects the headset link to the stage manager.
    preconditions: [not headset_linked]
    effects: [headset_linked]
    tags: [comms]
    invoke: {ros_service: stagehand/headset_connect}
    phrases: ["connect the headset", "get on headset"]

  - name: run_cue
    description: Runs a lighting or sound cue on the stage manager's call. Needs the headset link.
    parameters:
      cue: cue
    preconditions: [headset_linked]
    effects: [cue_run(cue)]
    tags: [cues]
    invoke: {ros_service: stagehand/run_cue}
    phrases: ["run {cue}", "go {cue}", "fire {cue}"]

  - name: mark_position
    description: Lays a spike mark of tape on a position on the stage floor with the clamp arm.
    parameters:
      position: position
      tape: {type: text, choices: [white, yellow, glow], default: white, description: colour of the spike tape}
    preconditions: [robot_at(stage), arm_empty]
    effects: ["spike_mark(position, tape)"]
    tags: [marking]
    invoke: {ros_action: stagehand/spike_mark}
    phrases: ["mark {position} with {tape} tape", "put a spike mark on {position}"]

  - name: announce
    description: Announces a call to the cast over the robot's speaker.
    parameters:
      message: {type: text, description: the call to announce}
    effects: [announced(message)]
    tags: [comms]
    invoke: {ros_service: stagehand/speaker}
    phrases: ["announce {message}", "call {message} over the speaker", "say {message}"]

world:
  objects:
    stage: {type: place, aliases: [deck], description: the stage itself}
    stage_left_wing: {type: wing, aliases: [stage left, SL, left wing]}
    stage_right_wing: {type: wing, aliases: [stage right, SR, right wing]}
    prop_store: {type: place, aliases: [props store, prop room]}
    fly_gallery: {type: place, aliases: [fly floor, flies]}
    red_lantern: {type: prop, aliases: [lantern], attributes: {colour: red, size: small}}
    brass_lantern: {type: prop, aliases: [lantern], attributes: {material: brass, size: large}}
    teacup: {type: prop, aliases: [cup], attributes: {colour: white, size: small}}
    umbrella: {type: prop, attributes: {colour: black, owner: leo}}
    fan: {type: prop, attributes: {colour: black, owner: maya}}
    letter: {type: prop, attributes: {owner: maya}}
    rapier_1: {type: prop, aliases: [rapier, sword], attributes: {owner: tom}}
    rapier_2: {type: prop, aliases: [rapier, sword], attributes: {owner: leo}}
    throne: {type: scenery, attributes: {colour: gold, size: large}}
    staircase: {type: scenery, aliases: [stairs, treads]}
    garden_bench: {type: scenery, aliases: [bench], attributes: {colour: green}}
    stone_bench: {type: scenery, aliases: [bench], attributes: {colour: grey}}
    lx_bar: {type: flown_piece, aliases: [first electric, LX bar], attributes: {kind: lighting bar}}
    chandelier: {type: flown_piece, attributes: {colour: gold}}
    moon: {type: flown_piece, attributes: {colour: silver}}
    forest_backdrop: {type: flown_piece, aliases: [backdrop, forest cloth], attributes: {colour: green}}
    street_backdrop: {type: flown_piece, aliases: [backdrop, street cloth], attributes: {colour: grey}}
    line_1: line
    line_2: line
    line_3: line
    line_4: line
    line_5: line
    line_6: line
    cue_12: {type: cue, aliases: [blackout], attributes: {department: lighting}}
    cue_13: {type: cue, aliases: [sunrise], attributes: {department: lighting}}
    cue_20: {type: cue, aliases: [thunder, thunder roll], attributes: {department: sound}}
    cue_21: {type: cue, aliases: [thunder, thunder crack], attributes: {department: sound}}
    downstage_centre: {type: position, aliases: [DSC, downstage center]}
    centre_stage: {type: position, aliases: [CS, center stage]}
    upstage_left: {type: position, aliases: [USL]}
    upstage_right: {type: position, aliases: [USR]}
    maya: actor
    tom: actor
    leo: actor
  facts:
    - robot_at(stage_right_wing)
    - arm_empty
    - arm_folded
    - fork_empty
    - "prop_at(red_lantern, prop_store)"
    - "prop_at(letter, prop_store)"
    - "prop_at(rapier_1, prop_store)"
    - "prop_at(rapier_2, prop_store)"
    - "prop_at(brass_lantern, stage_left_wing)"
    - "prop_at(teacup, stage_left_wing)"
    - "prop_at(umbrella, stage_left_wing)"
    - "prop_at(fan, stage_right_wing)"
    - "scenery_at(throne, stage_right_wing)"
    - "scenery_at(staircase, stage_right_wing)"
    - "scenery_at(garden_bench, stage_left_wing)"
    - "scenery_at(stone_bench, prop_store)"
    - "hangs_on(lx_bar, line_1)"
    - "hangs_on(chandelier, line_2)"
    - "hangs_on(moon, line_4)"
    - "hangs_on(forest_backdrop, line_5)"
    - "hangs_on(street_backdrop, line_6)"
    - line_in(line_1)
    - line_in(line_2)
    - "actor_at(maya, stage_left_wing)"
    - "actor_at(tom, stage_right_wing)"
    - "actor_at(leo, stage)"
