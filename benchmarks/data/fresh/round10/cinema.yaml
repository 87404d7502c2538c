# A service robot for a three-screen multiplex: it drives between the screens, the lobby and the
# back rooms, collects lost property and returns it to guests, carries snack trays, cleans seats,
# hangs film posters with its telescopic arm, runs the projectors and the sound from the booth,
# switches the house lights, makes announcements and photographs faults for maintenance.
name: cinema
description: A multiplex cinema robot that drives around the building, carries lost property and snack trays, cleans seats, hangs posters, starts projectors, sets the sound, switches house lights, announces and takes photos.

types:
  place: {parent: object, description: a room or area of the cinema the robot can drive to}
  screen: {parent: place, description: an auditorium where films are shown}
  guest: {parent: object, description: a visitor of the cinema}
  item: {parent: object, description: something the robot can carry in its gripper}
  lost_item: {parent: item, description: a belonging a guest left behind}
  tray: {parent: item, description: a snack tray from the concession stand}
  poster: {parent: item, description: a film poster}
  fixture: {parent: object, description: something fixed in a place}
  seat: {parent: fixture, description: a seat in a screen}
  frame: {parent: fixture, description: a poster frame on a wall}
  projector: {parent: fixture, description: a film projector in the projection booth}
  machine: {parent: fixture, description: a machine at the concession stand}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  item_in: {args: [item, place], description: the item lies in the place}
  guest_in: {args: [guest, place], description: the guest is in the place}
  installed_in: {args: [fixture, place], description: the fixture is installed in the place}
  holding: {args: [item], description: the robot holds the item in its gripper}
  gripper_empty: {description: the robot's gripper holds nothing}
  arm_raised: {description: the robot's telescopic arm is raised}
  has_item: {args: [guest, item], description: the guest has been handed the item}
  dirty: {args: [seat], description: the seat is dirty}
  frame_empty: {args: [frame], description: the frame holds no poster}
  poster_in: {args: [poster, frame], description: the poster hangs in the frame}
  projector_for: {args: [projector, screen], description: the projector shows the film in the screen}
  projector_running: {args: [projector], description: the projector is running}
  lights_on: {args: [screen], description: the house lights in the screen are on}
  volume: {args: [screen, int], description: the sound in the screen is set to this percent}
  announced: {args: [text], description: the robot has announced the message}
  photographed: {args: [fixture], description: the robot has taken a photo of the fixture}

constants:
  projection_booth: place

capabilities:
  - name: go_to
    description: Drives the robot to a place in the cinema. The arm must be lowered first.
    parameters:
      destination: place
      speed: {type: float, min: 0.2, max: 1.2, default: 0.6, description: metres per second}
      from: {type: place, planning_only: true, description: where the robot is before it drives}
    preconditions: [robot_at(from), not arm_raised, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [mobility]
    invoke: {ros_action: cinema/drive_to}
    phrases: ["go to the {destination}", "drive to the {destination}", "head over to the {destination}"]

  - name: pick_up
    description: Picks up an item lying where the robot is, with an empty gripper and the arm lowered.
    parameters:
      item: item
      grip: {type: text, choices: [gentle, firm], default: gentle, description: how hard the gripper closes}
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_in(item, at)", gripper_empty, not arm_raised]
    effects: [holding(item), not gripper_empty, "not item_in(item, at)"]
    tags: [manipulation]
    invoke: {ros_action: cinema/pick}
    phrases: ["pick up the {item}", "collect the {item}"]

  - name: put_down
    description: Puts the held item down in the place where the robot is.
    parameters:
      item: item
      place: place
    preconditions: [holding(item), robot_at(place)]
    effects: ["item_in(item, place)", gripper_empty, not holding(item)]
    tags: [manipulation]
    invoke: {ros_action: cinema/place}
    phrases: ["put the {item} down in the {place}", "leave the {item} in the {place}", "drop the {item} off at the {place}"]

  - name: hand_over
    description: Hands the held item to a guest who is in the same place as the robot.
    parameters:
      item: item
      guest: guest
      at: {type: place, planning_only: true}
    preconditions: [holding(item), robot_at(at), "guest_in(guest, at)"]
    effects: ["has_item(guest, item)", gripper_empty, not holding(item)]
    tags: [manipulation, service]
    invoke: {ros_action: cinema/hand_over}
    phrases: ["give the {item} to {guest}", "hand the {item} to {guest}", "return the {item} to {guest}"]

  - name: clean_seat
    description: Vacuums and wipes a seat in the screen where the robot is; needs an empty gripper and the arm lowered.
    parameters:
      seat: seat
      mode: {type: text, choices: [quick, deep], default: quick, description: how thorough the cleaning is}
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "installed_in(seat, at)", gripper_empty, not arm_raised]
    effects: [not dirty(seat)]
    cost: 2
    tags: [cleaning]
    invoke: {ros_action: cinema/clean_seat}
    phrases: ["clean {seat}", "wipe down {seat}", "vacuum {seat}"]

  - name: start_projector
    description: Starts a projector in the projection booth so that its film plays in its screen.
    parameters:
      projector: projector
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "installed_in(projector, at)"]
    effects: [projector_running(projector)]
    tags: [projection]
    invoke: {ros_service: cinema/start_projector}
    phrases: ["start the {projector}", "switch on the {projector}", "turn on the {projector}"]

  - name: set_volume
    description: Sets the sound level of a screen from the sound rack in the projection booth.
    parameters:
      screen: screen
      level: {type: int, min: 0, max: 100, description: percent}
    preconditions: [robot_at(projection_booth)]
    effects: ["volume(screen, level)"]
    tags: [projection]
    invoke: {ros_service: cinema/set_volume}
    phrases: ["set the volume in {screen} to {level} percent", "turn the sound in {screen} to {level} percent"]

  - name: lights_up
    description: Switches on the house lights of a screen at its wall panel.
    parameters:
      screen: screen
    preconditions: [robot_at(screen)]
    effects: [lights_on(screen)]
    tags: [lighting]
    invoke: {ros_service: cinema/house_lights_on}
    phrases: ["switch on the lights in {screen}", "turn the lights on in {screen}", "bring the lights up in {screen}"]

  - name: lights_down
    description: Switches off the house lights of a screen at its wall panel.
    parameters:
      screen: screen
    preconditions: [robot_at(screen)]
    effects: [not lights_on(screen)]
    tags: [lighting]
    invoke: {ros_service: cinema/house_lights_off}
    phrases: ["switch off the lights in {screen}", "turn the lights off in {screen}", "take the lights down in {screen}"]

  - name: raise_arm
    description: Raises the robot's telescopic arm to wall height, for hanging posters.
    preconditions: [not arm_raised]
    effects: [arm_raised]
    tags: [manipulation]
    invoke: {ros_action: cinema/arm_up}
    phrases: ["raise your arm", "put your arm up", "extend your arm"]

  - name: lower_arm
    description: Lowers the robot's telescopic arm to its driving position.
    preconditions: [arm_raised]
    effects: [not arm_raised]
    tags: [manipulation]
    invoke: {ros_action: cinema/arm_down}
    phrases: ["lower your arm", "put your arm down", "retract your arm"]

  - name: hang_poster
    description: Hangs the held poster in an empty frame where the robot is, with the arm raised.
    parameters:
      poster: poster
      frame: frame
      at: {type: place, planning_only: true}
    preconditions: [holding(poster), arm_raised, robot_at(at), "installed_in(frame, at)", frame_empty(frame)]
    effects: ["poster_in(poster, frame)", gripper_empty, not holding(poster), not frame_empty(frame)]
    tags: [manipulation, marketing]
    invoke: {ros_action: cinema/hang_poster}
    phrases: ["hang the {poster} in {frame}", "put up the {poster} in {frame}", "mount the {poster} in {frame}"]

  - name: announce
    description: Announces a message through the robot's loudspeaker.
    parameters:
      message: {type: text, description: the words to announce}
      chime: {type: bool, default: true, description: play a chime before the message}
    effects: [announced(message)]
    tags: [service]
    invoke: {ros_service: cinema/announce}
    phrases: ["announce {message}", "say {message}", "tell the guests {message}"]

  - name: take_photo
    description: Takes a photo of a seat, frame, projector or machine where the robot is, for the maintenance team.
    parameters:
      subject: fixture
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "installed_in(subject, at)"]
    effects: [photographed(subject)]
    tags: [maintenance]
    invoke: {ros_service: cinema/camera}
    phrases: ["take a photo of the {subject}", "take a picture of the {subject}"]

world:
  objects:
    lobby: {type: place, aliases: [foyer]}
    concession_stand: {type: place, aliases: [snack bar, kiosk, concessions]}
    projection_booth: {type: place, aliases: [booth, projection room]}
    lost_property_office: {type: place, aliases: [lost property]}
    storeroom: {type: place, aliases: [store room, stockroom]}
    screen_1: {type: screen}
    screen_2: {type: screen}
    screen_3: {type: screen}
    priya: {type: guest, aliases: [Priya]}
    mr_okafor: {type: guest, aliases: [Mr Okafor]}
    mrs_lee: {type: guest, aliases: [Mrs Lee]}
    red_scarf: {type: lost_item, aliases: [scarf], attributes: {colour: red, owner: priya}}
    phone: {type: lost_item, aliases: [mobile, mobile phone], attributes: {colour: black, owner: mr_okafor}}
    black_umbrella: {type: lost_item, aliases: [umbrella, brolly], attributes: {colour: black, size: large, owner: mrs_lee}}
    blue_umbrella: {type: lost_item, aliases: [umbrella, brolly], attributes: {colour: blue, size: small}}
    tray_1: {type: tray, attributes: {colour: red, size: large}}
    tray_2: {type: tray, attributes: {colour: grey, size: large}}
    kids_tray: {type: tray, aliases: [kids tray, kids' tray], attributes: {colour: red, size: small}}
    poster_lighthouse: {type: poster, attributes: {film: The Last Lighthouse}}
    poster_moonfall: {type: poster, attributes: {film: Moonfall Express}}
    poster_tigers: {type: poster, attributes: {film: Paper Tigers}}
    frame_1: {type: frame, attributes: {side: left}}
    frame_2: {type: frame, attributes: {side: right}}
    frame_3: {type: frame}
    seat_a1: {type: seat, attributes: {row: A}}
    seat_a2: {type: seat, attributes: {row: A}}
    seat_b4: {type: seat, attributes: {row: B}}
    seat_b5: {type: seat, aliases: [recliner], attributes: {row: B, style: recliner}}
    seat_c7: {type: seat, aliases: [recliner], attributes: {row: C, style: recliner}}
    projector_1: {type: projector}
    projector_2: {type: projector}
    projector_3: {type: projector}
    popcorn_machine: {type: machine, aliases: [popcorn maker]}
  facts:
    - robot_at(lobby)
    - gripper_empty
    - "guest_in(priya, lobby)"
    - "guest_in(mr_okafor, screen_2)"
    - "guest_in(mrs_lee, concession_stand)"
    - "item_in(red_scarf, screen_2)"
    - "item_in(phone, screen_1)"
    - "item_in(black_umbrella, screen_1)"
    - "item_in(blue_umbrella, screen_3)"
    - "item_in(tray_1, concession_stand)"
    - "item_in(tray_2, concession_stand)"
    - "item_in(kids_tray, concession_stand)"
    - "item_in(poster_lighthouse, storeroom)"
    - "item_in(poster_moonfall, storeroom)"
    - "item_in(poster_tigers, storeroom)"
    - "installed_in(frame_1, lobby)"
    - "installed_in(frame_2, lobby)"
    - "installed_in(frame_3, concession_stand)"
    - frame_empty(frame_1)
    - frame_empty(frame_3)
    - "installed_in(seat_a1, screen_1)"
    - "installed_in(seat_a2, screen_1)"
    - "installed_in(seat_b4, screen_2)"
    - "installed_in(seat_b5, screen_2)"
    - "installed_in(seat_c7, screen_3)"
    - dirty(seat_a2)
    - dirty(seat_b4)
    - dirty(seat_b5)
    - dirty(seat_c7)
    - "installed_in(projector_1, projection_booth)"
    - "installed_in(projector_2, projection_booth)"
    - "installed_in(projector_3, projection_booth)"
    - "projector_for(projector_1, screen_1)"
    - "projector_for(projector_2, screen_2)"
    - "projector_for(projector_3, screen_3)"
    - projector_running(projector_3)
    - "installed_in(popcorn_machine, concession_stand)"
    - lights_on(screen_1)
    - lights_on(screen_2)
