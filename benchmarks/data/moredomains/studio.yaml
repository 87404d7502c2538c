# A floor assistant robot in a TV studio: it moves between the two stages, the wardrobe, the
# prop room and the control room, fetches props, costumes and the script and hands them to the
# actors, switches cameras on and off and starts and stops their recording, sets the brightness
# and colour of the lights, mutes and unmutes microphones, sets the clapperboard and calls cues.
name: studio
description: A TV studio floor robot that carries props, costumes and scripts to actors, switches cameras and starts or stops recording, sets light brightness and colour, mutes and unmutes microphones, sets the clapperboard's scene and take and calls cues.

types:
  place: {description: somewhere the robot can go}
  stage: {parent: place, description: a studio stage with its own cameras and lights}
  room: {parent: place, description: a room off the studio floor}
  device: {description: equipment fixed on a stage}
  camera: {parent: device, description: a studio camera}
  light: {parent: device, description: a dimmable colour light}
  microphone: {parent: device, description: a microphone}
  item: {description: something the robot can carry}
  prop: {parent: item, description: a prop}
  costume: {parent: item, description: a costume}
  paperwork: {parent: item, description: a script or call sheet}
  tool: {parent: item, description: studio equipment the robot carries}
  person: {description: someone in the studio}
  actor: {parent: person, description: an actor}
  crew: {parent: person, description: a member of the crew}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  item_at: {args: [item, place], description: the item is at the place}
  holding: {args: [item], description: the robot holds the item}
  hands_free: {description: the robot holds nothing}
  belongs_to: {args: [item, actor], description: the prop or costume is the actor's}
  person_at: {args: [person, place], description: the person is at the place}
  has: {args: [person, item], description: the person has been handed the item}
  device_on: {args: [device, stage], description: the device is installed on the stage}
  camera_on: {args: [camera], description: the camera is powered on}
  recording: {args: [camera], description: the camera is recording}
  brightness: {args: [light, int], description: the light is dimmed to that many percent}
  light_colour: {args: [light, text], description: the colour of the light}
  muted: {args: [microphone], description: the microphone is muted}
  slate: {args: [int, int], description: the clapperboard shows this scene and take}
  cue_called: {args: [text], description: the robot has called the cue}

constants:
  clapperboard: tool

capabilities:
  - name: go_to
    description: Moves to a place.
    parameters:
      destination: place
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    tags: [locomotion]
    invoke: {ros_action: studio/go_to}
    phrases: ["go to {destination}", "move to {destination}"]

  - name: pick_up
    description: Picks up an item at the robot's place.
    parameters:
      item: item
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_at(item, at)", hands_free]
    effects: [holding(item), not hands_free, "not item_at(item, at)"]
    tags: [manipulation]
    invoke: {ros_action: studio/pick_up}
    phrases: ["pick up the {item}", "get the {item}", "fetch the {item}"]

  - name: put_down
    description: Puts the held item down at the robot's place.
    parameters:
      item: item
      at: {type: place, planning_only: true}
    preconditions: [holding(item), robot_at(at)]
    effects: ["item_at(item, at)", hands_free, not holding(item)]
    tags: [manipulation]
    invoke: {ros_action: studio/put_down}
    phrases: ["put down the {item}", "set the {item} down"]

  - name: hand_to
    description: Hands the held item to a person at the robot's place.
    parameters:
      item: item
      person: person
      at: {type: place, planning_only: true}
    preconditions: [holding(item), robot_at(at), "person_at(person, at)"]
    effects: ["has(person, item)", hands_free, not holding(item)]
    tags: [manipulation]
    invoke: {ros_action: studio/hand_to}
    phrases: ["hand the {item} to {person}", "give {person} the {item}"]

  - name: switch_on_camera
    description: Powers on a camera on the robot's stage.
    parameters:
      camera: camera
      at: {type: stage, planning_only: true}
    preconditions: [robot_at(at), "device_on(camera, at)", not camera_on(camera)]
    effects: [camera_on(camera)]
    tags: [camera]
    invoke: {ros_service: studio/camera_power}

  - name: switch_off_camera
    description: Powers off a camera on the robot's stage that is not recording.
    parameters:
      camera: camera
      at: {type: stage, planning_only: true}
    preconditions: [robot_at(at), "device_on(camera, at)", camera_on(camera), not recording(camera)]
    effects: [not camera_on(camera)]
    tags: [camera]
    invoke: {ros_service: studio/camera_power}

  - name: start_recording
    description: Starts recording on a powered camera.
    parameters:
      camera: camera
    preconditions: [camera_on(camera), not recording(camera)]
    effects: [recording(camera)]
    tags: [camera]
    invoke: {ros_service: studio/record}
    phrases: ["start recording on {camera}", "record with {camera}", "roll {camera}"]

  - name: stop_recording
    description: Stops the recording of a camera.
    parameters:
      camera: camera
    preconditions: [recording(camera)]
    effects: [not recording(camera)]
    tags: [camera]
    invoke: {ros_service: studio/record}
    phrases: ["stop recording on {camera}", "cut {camera}"]

  - name: set_brightness
    description: Dims a light on the robot's stage to a percentage.
    parameters:
      light: light
      percent: {type: int, min: 0, max: 100, description: brightness in percent}
      at: {type: stage, planning_only: true}
    preconditions: [robot_at(at), "device_on(light, at)"]
    effects: ["brightness(light, percent)"]
    tags: [lighting]
    invoke: {ros_service: studio/dimmer}
    phrases: ["set {light} to {percent} percent", "dim {light} to {percent} percent"]

  - name: set_light_colour
    description: Changes the colour of a light on the robot's stage.
    parameters:
      light: light
      colour: {type: text, choices: [warm white, daylight, red, blue, amber, green], description: the colour}
      at: {type: stage, planning_only: true}
    preconditions: [robot_at(at), "device_on(light, at)"]
    effects: ["light_colour(light, colour)"]
    tags: [lighting]
    invoke: {ros_service: studio/light_colour}
    phrases: ["make {light} {colour}", "change {light} to {colour}"]

  - name: mute_mic
    description: Mutes a microphone on the robot's stage.
    parameters:
      microphone: microphone
      at: {type: stage, planning_only: true}
    preconditions: [robot_at(at), "device_on(microphone, at)", not muted(microphone)]
    effects: [muted(microphone)]
    tags: [sound]
    invoke: {ros_service: studio/mic}
    phrases: ["mute the {microphone}"]

  - name: unmute_mic
    description: Unmutes a microphone on the robot's stage.
    parameters:
      microphone: microphone
      at: {type: stage, planning_only: true}
    preconditions: [robot_at(at), "device_on(microphone, at)", muted(microphone)]
    effects: [not muted(microphone)]
    tags: [sound]
    invoke: {ros_service: studio/mic}

  - name: set_clapperboard
    description: Writes the scene and take numbers on the held clapperboard.
    parameters:
      scene: {type: int, min: 1, max: 300, description: scene number}
      take: {type: int, min: 1, max: 99, description: take number}
    preconditions: [holding(clapperboard)]
    effects: ["slate(scene, take)"]
    tags: [production]
    invoke: {ros_action: studio/slate}
    phrases: ["set the clapperboard to scene {scene} take {take}", "mark scene {scene} take {take}"]

  - name: call_cue
    description: Calls a cue over the studio talkback.
    parameters:
      message: {type: text, description: the cue to call}
    effects: [cue_called(message)]
    tags: [production]
    invoke: {ros_service: studio/talkback}
    phrases: ["call the cue {message}", "call {message}", "announce {message}"]

world:
  objects:
    dock: {type: place, aliases: [charger, charging dock]}
    stage_1: {type: stage, aliases: [main stage, studio floor], attributes: {show: drama}}
    stage_2: {type: stage, aliases: [news set, small stage], attributes: {show: news}}
    wardrobe: {type: room, aliases: [costume room, dressing room]}
    prop_room: {type: room, aliases: [prop room, props store]}
    control_room: {type: room, aliases: [control room, gallery]}
    camera_1: {type: camera, aliases: [camera], attributes: {position: front}}
    camera_2: {type: camera, aliases: [camera, crane camera], attributes: {position: crane}}
    camera_3: {type: camera, aliases: [camera], attributes: {position: desk}}
    light_1: {type: light, aliases: [key light, light], attributes: {role: key}}
    light_2: {type: light, aliases: [fill light, light], attributes: {role: fill}}
    light_3: {type: light, aliases: [spotlight, spot, light], attributes: {role: spot}}
    mic_1: {type: microphone, aliases: [boom mic, boom, microphone, mic]}
    mic_2: {type: microphone, aliases: [desk mic, microphone, mic]}
    crown: {type: prop, attributes: {colour: gold, owner: Ana}}
    sword_1: {type: prop, aliases: [sword, wooden sword], attributes: {material: wood, owner: Tom}}
    sword_2: {type: prop, aliases: [sword, steel sword], attributes: {material: steel, owner: Tom}}
    umbrella: {type: prop, attributes: {colour: red}}
    gown: {type: costume, aliases: [costume, dress, ball gown], attributes: {owner: Ana, colour: blue}}
    coat: {type: costume, aliases: [costume, long coat], attributes: {owner: Tom, colour: black}}
    uniform: {type: costume, aliases: [costume], attributes: {owner: Priya, colour: green}}
    script: {type: paperwork, aliases: [screenplay], attributes: {title: The Last Train}}
    call_sheet: {type: paperwork, aliases: [call sheet, schedule]}
    clapperboard: {type: tool, aliases: [clapper, slate, clapper board]}
    ana: {type: actor}
    tom: {type: actor}
    priya: {type: actor, aliases: [presenter]}
    ms_osei: {type: crew, aliases: [director, Ms. Osei]}
  facts:
    - robot_at(dock)
    - hands_free
    - "device_on(camera_1, stage_1)"
    - "device_on(camera_2, stage_1)"
    - "device_on(camera_3, stage_2)"
    - "device_on(light_1, stage_1)"
    - "device_on(light_2, stage_1)"
    - "device_on(light_3, stage_2)"
    - "device_on(mic_1, stage_1)"
    - "device_on(mic_2, stage_2)"
    - camera_on(camera_3)
    - recording(camera_3)
    - muted(mic_1)
    - "item_at(crown, prop_room)"
    - "item_at(sword_1, prop_room)"
    - "item_at(sword_2, stage_1)"
    - "item_at(umbrella, prop_room)"
    - "item_at(gown, wardrobe)"
    - "item_at(coat, wardrobe)"
    - "item_at(uniform, wardrobe)"
    - "item_at(script, control_room)"
    - "item_at(call_sheet, control_room)"
    - "item_at(clapperboard, stage_1)"
    - "belongs_to(crown, ana)"
    - "belongs_to(sword_1, tom)"
    - "belongs_to(sword_2, tom)"
    - "belongs_to(gown, ana)"
    - "belongs_to(coat, tom)"
    - "belongs_to(uniform, priya)"
    - "person_at(ana, stage_1)"
    - "person_at(tom, wardrobe)"
    - "person_at(priya, stage_2)"
    - "person_at(ms_osei, control_room)"
