# A hair salon assistant robot: it drives between the styling chairs, wash basins, the supply
# trolley and the front desk, carries towels, dryers and product bottles in its gripper, hands
# them to people on a fold-out serving tray, runs the salon's music player and booking screen,
# sweeps up cut hair with the sweeping brush and wipes the stations down.
name: hairsalon
description: A hair salon assistant robot that fetches and hands over towels, dryers and products, sweeps up hair, wipes down chairs and basins, and runs the music and the booking screen.

types:
  place: {description: a spot in the salon the robot can drive to}
  station: {parent: place, description: a place where a client is looked after}
  chair: {parent: station, description: a styling chair}
  basin: {parent: station, description: a wash basin for shampooing}
  item: {description: a thing the robot can carry in its gripper}
  towel: {parent: item, description: a salon towel}
  dryer: {parent: item, description: a hand-held hair dryer}
  bottle: {parent: item, description: a bottle of hair product}
  brush: {parent: item, description: the floor sweeping brush}
  person: {description: someone in the salon}
  client: {parent: person, description: a customer of the salon}
  stylist: {parent: person, description: a hairdresser working in the salon}
  player: {description: the salon's music player}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  item_at: {args: [item, place], description: the item lies at the place}
  holding: {args: [item], description: the robot holds the item in its gripper}
  gripper_empty: {description: the robot's gripper holds nothing}
  tray_out: {description: the robot's serving tray is folded out}
  status_lamp_on: {description: the robot's status lamp is lit}
  person_at: {args: [person, place], description: the person is at the place}
  handed: {args: [item, person], description: the item has been handed to the person}
  music_playing: {args: [player], description: the music player is playing music}
  volume: {args: [int], description: the music volume has been set to that many percent}
  shown: {args: [text], description: the booking screen shows the text}
  swept: {args: [place], description: the floor around the place has been swept}
  clean: {args: [station], description: the chair or basin has been wiped clean}

capabilities:
  - name: go_to
    description: Drives the robot to a place in the salon. The serving tray must be folded in while driving.
    parameters:
      destination: place
      from: {type: place, planning_only: true, description: where the robot is before it drives}
    preconditions: [robot_at(from), not tray_out, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    tags: [locomotion]
    invoke: {ros_action: salon/drive_to}
    phrases: ["go to the {destination}", "move to the {destination}", "head over to the {destination}"]

  - name: pick_up
    description: Picks up an item at the robot's place with the empty gripper.
    parameters:
      object: item
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_at(object, at)", gripper_empty]
    effects: [holding(object), not gripper_empty, "not item_at(object, at)"]
    tags: [manipulation]
    invoke: {ros_action: salon/pick}
    phrases: ["pick up the {object}", "grab the {object}", "fetch the {object}"]

  - name: put_down
    description: Puts the held item down at the robot's place.
    parameters:
      object: item
      place: place
    preconditions: [holding(object), robot_at(place)]
    effects: ["item_at(object, place)", gripper_empty, not holding(object)]
    tags: [manipulation]
    invoke: {ros_action: salon/place}
    phrases: ["put the {object} on the {place}", "put down the {object}", "set the {object} down at the {place}", "bring the {object} to the {place}"]

  - name: hand_over
    description: Hands the held item to a person at the robot's place on the serving tray; the tray must be out.
    parameters:
      object: item
      person: person
      at: {type: place, planning_only: true}
    preconditions: [holding(object), tray_out, robot_at(at), "person_at(person, at)"]
    effects: ["handed(object, person)", gripper_empty, not holding(object)]
    tags: [manipulation, social]
    invoke: {ros_action: salon/hand_over}
    phrases: ["hand the {object} to {person}", "give {person} the {object}", "pass the {object} to {person}"]

  - name: extend_tray
    description: Folds out the robot's serving tray.
    preconditions: [not tray_out]
    effects: [tray_out]
    tags: [body]
    invoke: {ros_service: salon/tray_out}
    phrases: ["extend your tray", "fold out your tray", "slide your tray out"]

  - name: retract_tray
    description: Folds the robot's serving tray back in.
    preconditions: [tray_out]
    effects: [not tray_out]
    tags: [body]
    invoke: {ros_service: salon/tray_in}
    phrases: ["retract your tray", "fold your tray away", "fold in your tray"]

  - name: turn_on_lamp
    description: Lights the robot's status lamp to show it is busy.
    preconditions: [not status_lamp_on]
    effects: [status_lamp_on]
    tags: [body]
    invoke: {ros_service: salon/lamp_on}
    phrases: ["turn on your status lamp", "switch your lamp on", "light your status lamp"]

  - name: turn_off_lamp
    description: Switches the robot's status lamp off.
    preconditions: [status_lamp_on]
    effects: [not status_lamp_on]
    tags: [body]
    invoke: {ros_service: salon/lamp_off}
    phrases: ["turn off your status lamp", "switch your lamp off"]

  - name: play_music
    description: Starts the music on the salon's music player.
    parameters:
      player: player
    preconditions: [not music_playing(player)]
    effects: [music_playing(player)]
    tags: [ambience]
    invoke: {ros_service: salon/music_play}
    phrases: ["play music", "put some music on", "start the music"]

  - name: pause_music
    description: Pauses the music on the salon's music player.
    parameters:
      player: player
    preconditions: [music_playing(player)]
    effects: [not music_playing(player)]
    tags: [ambience]
    invoke: {ros_service: salon/music_pause}
    phrases: ["pause the music", "stop the music", "turn the music off"]

  - name: set_volume
    description: Sets the volume of the playing music.
    parameters:
      level: {type: int, min: 0, max: 100, description: percent}
      player: {type: player, planning_only: true}
    preconditions: [music_playing(player)]
    effects: [volume(level)]
    tags: [ambience]
    invoke: {ros_service: salon/music_volume}
    phrases: ["set the volume to {level} percent", "turn the music to {level} percent"]

  - name: show_message
    description: Shows a text on the booking screen at the front desk.
    parameters:
      message: {type: text, description: the text to show}
    effects: [shown(message)]
    tags: [front_desk]
    invoke: {ros_service: salon/booking_screen}
    phrases: ["show {message} on the booking screen", "display {message}", "put {message} on the screen"]

  - name: sweep_floor
    description: Sweeps the cut hair off the floor around a place with the sweeping brush; the status lamp must be lit while sweeping.
    parameters:
      area: place
      brush: {type: brush, planning_only: true}
    preconditions: [robot_at(area), holding(brush), status_lamp_on]
    effects: [swept(area)]
    tags: [cleaning]
    invoke: {ros_action: salon/sweep}
    phrases: ["sweep the floor at the {area}", "sweep up the hair around the {area}", "sweep the {area}"]

  - name: wipe_down
    description: Wipes a styling chair or wash basin clean with disinfectant.
    parameters:
      station: station
    preconditions: [robot_at(station)]
    effects: [clean(station)]
    tags: [cleaning]
    invoke: {ros_action: salon/wipe}
    phrases: ["wipe down the {station}", "wipe the {station} clean", "disinfect the {station}"]

world:
  objects:
    reception_desk: {type: place, aliases: [reception, front desk, desk]}
    waiting_area: {type: place, aliases: [waiting room, lobby]}
    storeroom: {type: place, aliases: [stockroom, supply room, back room]}
    trolley: {type: place, aliases: [cart, supply trolley], description: the rolling supply trolley}
    chair_1: {type: chair, aliases: [styling chair], attributes: {colour: black}}
    chair_2: {type: chair, aliases: [styling chair], attributes: {colour: white}}
    chair_3: {type: chair, aliases: [styling chair], attributes: {colour: black}}
    basin_1: {type: basin, aliases: [wash basin, sink]}
    basin_2: {type: basin, aliases: [wash basin, sink]}
    white_towel: {type: towel, attributes: {colour: white, size: large}}
    grey_towel: {type: towel, attributes: {colour: grey, size: small}}
    black_towel: {type: towel, attributes: {colour: black, size: large}}
    purple_towel: {type: towel, attributes: {colour: purple, size: small}}
    dryer_1: {type: dryer, aliases: [hair dryer, hairdryer, blow dryer], attributes: {colour: black, size: large}}
    dryer_2: {type: dryer, aliases: [hair dryer, hairdryer, blow dryer], attributes: {colour: silver, size: small}}
    shampoo: {type: bottle, aliases: [shampoo bottle]}
    conditioner: {type: bottle, aliases: [conditioner bottle]}
    hairspray: {type: bottle, aliases: [hair spray, spray can]}
    sweeping_brush: {type: brush, aliases: [broom, floor brush]}
    maya: {type: client, description: a client waiting for her appointment}
    oscar: {type: client, description: a client having his hair cut}
    jules: {type: stylist}
    priya: {type: stylist}
    music_player: {type: player, aliases: [stereo, sound system]}
  facts:
    - robot_at(reception_desk)
    - gripper_empty
    - "item_at(white_towel, trolley)"
    - "item_at(grey_towel, trolley)"
    - "item_at(black_towel, basin_1)"
    - "item_at(purple_towel, storeroom)"
    - "item_at(dryer_1, chair_1)"
    - "item_at(dryer_2, storeroom)"
    - "item_at(shampoo, basin_1)"
    - "item_at(conditioner, basin_2)"
    - "item_at(hairspray, trolley)"
    - "item_at(sweeping_brush, storeroom)"
    - "person_at(maya, waiting_area)"
    - "person_at(oscar, chair_2)"
    - "person_at(jules, chair_2)"
    - "person_at(priya, basin_1)"
    - clean(chair_2)
    - clean(basin_2)
