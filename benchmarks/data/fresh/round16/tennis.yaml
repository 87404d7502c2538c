# A tennis-club groundskeeping robot: it drives between the courts, the clubhouse, the
# equipment shed and the members, carries baskets and rackets in its gripper, sweeps loose
# balls into its hopper with a front collector arm, loads and runs the ball machines, works the
# floodlight switches on the light posts, writes on the court scoreboards and takes photos of
# the courts for the maintenance log.
name: tennis
description: A tennis-club robot that drives around the club, carries gear, collects loose balls, runs the ball machines, switches floodlights, writes on scoreboards and photographs courts.

types:
  place: {description: somewhere the robot can drive to}
  court: {parent: place, description: a numbered tennis court}
  building: {parent: place, description: a club building}
  person: {parent: place, description: a club member or coach the robot can drive up to}
  gear: {description: something the robot can carry in its gripper}
  basket: {parent: gear, description: a wire basket for tennis balls}
  racket: {parent: gear, description: a tennis racket}
  net: {parent: gear, description: a spare tennis net}
  ball_tube: {parent: gear, description: a tube of new tennis balls}
  ball_machine: {description: a ball-throwing practice machine standing on a court}
  scoreboard: {description: an electronic scoreboard beside a court}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  item_at: {args: [gear, place], description: the gear is at the place}
  holding: {args: [gear], description: the robot holds the gear in its gripper}
  gripper_empty: {description: the robot's gripper holds nothing}
  collector_down: {description: the robot's ball collector arm is lowered to the ground}
  hopper_full: {description: the robot's ball hopper is full of collected balls}
  court_cleared: {args: [court], description: the loose balls on the court have been collected}
  basket_full: {args: [basket], description: the basket is full of balls}
  machine_at: {args: [ball_machine, court], description: the ball machine stands on the court}
  machine_loaded: {args: [ball_machine], description: the ball machine has balls in it}
  machine_running: {args: [ball_machine], description: the ball machine is throwing balls}
  machine_speed: {args: [ball_machine, int], description: the ball machine throws at this speed in kilometres per hour}
  machine_spin: {args: [ball_machine, text], description: the ball machine throws with this spin}
  has_floodlights: {args: [court], description: the court has floodlights}
  lights_on: {args: [court], description: the floodlights of the court are on}
  board_at: {args: [scoreboard, court], description: the scoreboard stands beside the court}
  showing: {args: [scoreboard, text], description: the scoreboard shows the message}
  photographed: {args: [court], description: a photo of the court has been taken for the maintenance log}

capabilities:
  - name: drive_to
    description: Drives the robot to a court, a building or a person.
    parameters:
      destination: place
      speed: {type: float, min: 0.2, max: 2.0, default: 1.0, description: metres per second}
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [driving]
    invoke: {ros_action: tennisbot/drive}
    phrases: ["drive to {destination}", "go to {destination}", "head over to {destination}"]

  - name: pick_up
    description: Picks up a basket, racket, net or ball tube with the gripper; the collector arm must be raised.
    parameters:
      item: gear
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_at(item, at)", gripper_empty, not collector_down]
    effects: [holding(item), not gripper_empty, "not item_at(item, at)"]
    tags: [handling]
    invoke: {ros_action: tennisbot/grip}
    phrases: ["pick up {item}", "grab {item}"]

  - name: put_down
    description: Puts the held gear down where the robot is, or hands it to the person it is with.
    parameters:
      item: gear
      destination: place
    preconditions: [holding(item), robot_at(destination)]
    effects: ["item_at(item, destination)", gripper_empty, not holding(item)]
    tags: [handling]
    invoke: {ros_action: tennisbot/release}
    phrases: ["put {item} down at {destination}", "drop off {item} at {destination}", "bring {item} to {destination}", "give {item} to {destination}"]

  - name: lower_collector
    description: Lowers the robot's front ball collector arm to the ground.
    preconditions: [not collector_down]
    effects: [collector_down]
    tags: [collecting]
    invoke: {ros_service: tennisbot/collector_down}
    phrases: ["lower the collector arm", "lower your arm"]

  - name: raise_collector
    description: Raises the robot's ball collector arm off the ground.
    preconditions: [collector_down]
    effects: [not collector_down]
    tags: [collecting]
    invoke: {ros_service: tennisbot/collector_up}
    phrases: ["raise the collector arm", "raise your arm"]

  - name: collect_balls
    description: Sweeps up the loose balls on the court the robot is on into its hopper; the collector arm must be down and the hopper empty.
    parameters:
      court: court
    preconditions: [robot_at(court), collector_down, not hopper_full]
    effects: [court_cleared(court), hopper_full]
    tags: [collecting]
    invoke: {ros_action: tennisbot/sweep_balls}
    phrases: ["collect the balls on {court}", "sweep up the balls on {court}", "clear the balls off {court}"]

  - name: empty_hopper
    description: Empties the hopper's balls into an empty basket standing where the robot is.
    parameters:
      basket: basket
      at: {type: place, planning_only: true}
    preconditions: [hopper_full, robot_at(at), "item_at(basket, at)", not basket_full(basket)]
    effects: [not hopper_full, basket_full(basket)]
    tags: [collecting]
    invoke: {ros_action: tennisbot/empty_hopper}
    phrases: ["empty the hopper into {basket}", "tip the balls into {basket}"]

  - name: load_machine
    description: Pours the balls of the held full basket into a ball machine on the robot's court.
    parameters:
      machine: ball_machine
      basket: basket
      at: {type: court, planning_only: true}
    preconditions: [holding(basket), basket_full(basket), robot_at(at), "machine_at(machine, at)"]
    effects: [machine_loaded(machine), not basket_full(basket)]
    tags: [machine]
    invoke: {ros_action: tennisbot/load_machine}
    phrases: ["load {machine} from {basket}", "fill {machine} with the balls from {basket}"]

  - name: start_machine
    description: Starts a loaded ball machine on the robot's court at a speed and spin.
    parameters:
      machine: ball_machine
      speed: {type: int, min: 20, max: 130, default: 60, description: kilometres per hour}
      spin: {type: text, choices: [flat, topspin, backspin], default: flat, description: the spin on the balls}
      at: {type: court, planning_only: true}
    preconditions: [robot_at(at), "machine_at(machine, at)", machine_loaded(machine), not machine_running(machine)]
    effects: [machine_running(machine), "machine_speed(machine, speed)", "machine_spin(machine, spin)"]
    tags: [machine]
    invoke: {ros_service: tennisbot/machine_start}
    phrases: ["start {machine} at {speed} km/h with {spin}", "start {machine}", "switch on {machine}"]

  - name: stop_machine
    description: Stops a running ball machine on the robot's court.
    parameters:
      machine: ball_machine
      at: {type: court, planning_only: true}
    preconditions: [robot_at(at), "machine_at(machine, at)", machine_running(machine)]
    effects: [not machine_running(machine)]
    tags: [machine]
    invoke: {ros_service: tennisbot/machine_stop}
    phrases: ["stop {machine}", "switch off {machine}"]

  - name: switch_on_floodlights
    description: Turns on the floodlights of the court the robot is on, at the light post's key switch.
    parameters:
      court: court
    preconditions: [robot_at(court), has_floodlights(court), not lights_on(court)]
    effects: [lights_on(court)]
    tags: [lighting]
    invoke: {ros_service: tennisbot/lights_on}
    phrases: ["switch on the floodlights on {court}", "turn on the lights on {court}"]

  - name: switch_off_floodlights
    description: Turns off the floodlights of the court the robot is on.
    parameters:
      court: court
    preconditions: [robot_at(court), lights_on(court)]
    effects: [not lights_on(court)]
    tags: [lighting]
    invoke: {ros_service: tennisbot/lights_off}
    phrases: ["switch off the floodlights on {court}", "turn off the lights on {court}"]

  - name: show_on_scoreboard
    description: Writes a message on a scoreboard beside the robot's court.
    parameters:
      scoreboard: scoreboard
      message: {type: text, description: the words to show}
      at: {type: court, planning_only: true}
    preconditions: [robot_at(at), "board_at(scoreboard, at)"]
    effects: ["showing(scoreboard, message)"]
    tags: [scoreboard]
    invoke: {ros_service: tennisbot/scoreboard_write}
    phrases: ["show {message} on {scoreboard}", "display {message} on {scoreboard}", "write {message} on {scoreboard}"]

  - name: take_photo
    description: Takes a photo of the court the robot is on for the maintenance log.
    parameters:
      court: court
    preconditions: [robot_at(court)]
    effects: [photographed(court)]
    tags: [camera]
    invoke: {ros_service: tennisbot/camera}
    phrases: ["take a photo of {court}", "snap a picture of {court}"]

world:
  objects:
    court_1: {type: court, aliases: [centre court, show court], attributes: {surface: hard}}
    court_2: {type: court, attributes: {surface: hard}}
    court_3: {type: court, attributes: {surface: clay}}
    court_4: {type: court, attributes: {surface: clay}}
    court_5: {type: court, attributes: {surface: grass}}
    clubhouse: {type: building, aliases: [club house, pavilion]}
    equipment_shed: {type: building, aliases: [shed, equipment store]}
    maya: {type: person, description: a junior member}
    tom: {type: person, description: a senior member}
    lena: {type: person, description: a senior member}
    coach_rui: {type: person, aliases: [rui, the coach], description: the club's head coach}
    basket_a: {type: basket, aliases: [basket], attributes: {colour: grey, size: small}}
    basket_b: {type: basket, aliases: [basket], attributes: {colour: yellow, size: large}}
    basket_c: {type: basket, aliases: [basket], attributes: {colour: yellow, size: large}}
    basket_d: {type: basket, aliases: [basket], attributes: {colour: blue, size: medium}}
    racket_1: {type: racket, attributes: {owner: maya, size: junior, colour: red, brand: babolat}}
    racket_2: {type: racket, attributes: {owner: tom, size: adult, colour: black, brand: wilson}}
    racket_3: {type: racket, attributes: {owner: lena, size: adult, colour: red, brand: yonex}}
    racket_4: {type: racket, aliases: [loaner racket, club racket], attributes: {size: junior, colour: blue, brand: wilson}}
    spare_net: {type: net, aliases: [net]}
    ball_tube: {type: ball_tube, aliases: [tube of new balls, can of balls, new balls]}
    machine_1: {type: ball_machine, aliases: [ball machine], attributes: {colour: green}}
    machine_2: {type: ball_machine, aliases: [ball machine], attributes: {colour: orange}}
    scoreboard_1: {type: scoreboard, aliases: [main scoreboard]}
    scoreboard_2: {type: scoreboard}
  facts:
    - robot_at(clubhouse)
    - gripper_empty
    - "item_at(basket_a, equipment_shed)"
    - "item_at(basket_b, equipment_shed)"
    - "item_at(basket_c, court_2)"
    - "item_at(basket_d, court_4)"
    - basket_full(basket_b)
    - basket_full(basket_c)
    - "item_at(racket_1, clubhouse)"
    - "item_at(racket_2, court_1)"
    - "item_at(racket_3, court_3)"
    - "item_at(racket_4, equipment_shed)"
    - "item_at(spare_net, equipment_shed)"
    - "item_at(ball_tube, clubhouse)"
    - "machine_at(machine_1, court_1)"
    - "machine_at(machine_2, court_3)"
    - machine_loaded(machine_2)
    - machine_running(machine_2)
    - has_floodlights(court_1)
    - has_floodlights(court_2)
    - has_floodlights(court_3)
    - lights_on(court_2)
    - "board_at(scoreboard_1, court_1)"
    - "board_at(scoreboard_2, court_3)"
    - court_cleared(court_5)
