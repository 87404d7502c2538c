# A service robot for a bowling alley: it drives between the lanes, the racks, the front desk
# and the snack bar, carries one thing at a time in its gripper (balls, pairs of shoes, drinks,
# snacks), hands things to players, resets the pins, oils a lane with its lane oiler (the buffer
# pad must be lowered and the amber beacon flashing), sanitizes shoes, writes on the score
# screens, makes announcements and starts the game timers of the lanes.
name: bowling
description: A bowling alley service robot that fetches balls, shoes, drinks and snacks, resets pins, oils lanes, sanitizes shoes, writes on score screens, announces and starts lane timers.

types:
  place: {parent: object, description: a place in the bowling alley the robot can drive to}
  lane: {parent: place, description: a bowling lane with its approach and ball return}
  item: {parent: object, description: a thing the robot can carry in its gripper}
  ball: {parent: item, description: a house or personal bowling ball}
  shoes: {parent: item, description: a pair of rental bowling shoes}
  drink: {parent: item, description: a drink from the snack bar}
  snack: {parent: item, description: food from the snack bar}
  person: {parent: object, description: a player or guest}
  screen: {parent: object, description: the score screen above a lane}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  item_at: {args: [item, place], description: the item lies at the place (on a lane it sits on the ball return)}
  holding: {args: [item], description: the robot holds the item in its gripper}
  gripper_empty: {description: the robot's gripper holds nothing}
  has: {args: [person, item], description: the person has been handed the item}
  person_at: {args: [person, place], description: the person is at the place}
  pins_set: {args: [lane], description: a full rack of ten pins stands on the lane}
  lane_oiled: {args: [lane], description: the lane has a fresh coat of oil}
  pad_lowered: {description: the lane oiler's buffer pad under the robot is lowered}
  beacon_on: {description: the robot's amber warning beacon is flashing}
  mounted_at: {args: [screen, lane], description: the score screen hangs above the lane}
  showing: {args: [screen, text], description: the score screen shows the text}
  announced: {args: [text], description: the robot has announced the text over the loudspeakers}
  timer_set: {args: [lane, int], description: the game timer of the lane runs for that many minutes}
  sanitized: {args: [shoes], description: the pair of shoes has been sprayed with disinfectant}

capabilities:
  - name: drive_to
    description: Drives the robot to a place in the alley. The buffer pad must be raised.
    parameters:
      place: place
      from: {type: place, planning_only: true, description: where the robot is before it drives}
    preconditions: [robot_at(from), not pad_lowered]
    effects: [robot_at(place), not robot_at(from)]
    cost: 2
    tags: [locomotion]
    invoke: {ros_action: bowling/drive_to, interface: nav2_msgs/action/NavigateToPose}
    phrases: ["drive to the {place}", "go to the {place}", "head over to the {place}"]

  - name: pick_up
    description: Picks up an item at the robot's place with the empty gripper.
    parameters:
      item: item
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_at(item, at)", gripper_empty]
    effects: [holding(item), not gripper_empty, "not item_at(item, at)"]
    tags: [manipulation]
    invoke: {ros_action: bowling/pick_up}
    phrases: ["pick up the {item}", "grab the {item}", "take the {item}"]

  - name: put_down
    description: Puts the held item down at the robot's place.
    parameters:
      item: item
      place: place
    preconditions: [holding(item), robot_at(place)]
    effects: ["item_at(item, place)", gripper_empty, not holding(item)]
    tags: [manipulation]
    invoke: {ros_action: bowling/put_down}
    phrases: ["put the {item} on the {place}", "put down the {item}", "drop off the {item} at the {place}"]

  - name: hand_over
    description: Hands the held item to a person at the robot's place.
    parameters:
      item: item
      person: person
      at: {type: place, planning_only: true}
    preconditions: [holding(item), robot_at(at), "person_at(person, at)"]
    effects: ["has(person, item)", gripper_empty, not holding(item)]
    tags: [manipulation, service]
    invoke: {ros_action: bowling/hand_over}
    phrases: ["give the {item} to {person}", "hand {person} the {item}", "serve {person} the {item}"]

  - name: reset_pins
    description: Triggers the pinsetter of the lane the robot is at, so ten pins stand again.
    parameters:
      lane: lane
    preconditions: [robot_at(lane)]
    effects: [pins_set(lane)]
    tags: [lanes]
    invoke: {ros_service: bowling/reset_pins}
    phrases: ["reset the pins on {lane}", "set up the pins on {lane}", "respot the pins on {lane}"]

  - name: oil_lane
    description: Runs the lane oiler down the lane the robot is at. Needs the buffer pad lowered and the beacon flashing.
    parameters:
      lane: lane
    preconditions: [robot_at(lane), pad_lowered, beacon_on]
    effects: [lane_oiled(lane)]
    cost: 3
    tags: [lanes, maintenance]
    invoke: {ros_action: bowling/oil_lane}
    phrases: ["oil {lane}", "condition {lane}", "run the oiler on {lane}"]

  - name: lower_pad
    description: Lowers the buffer pad of the lane oiler.
    effects: [pad_lowered]
    tags: [maintenance]
    invoke: {ros_service: bowling/pad_down}
    phrases: ["lower the buffer pad", "drop the pad", "put the pad down"]

  - name: raise_pad
    description: Raises the buffer pad of the lane oiler so the robot can drive.
    preconditions: [pad_lowered]
    effects: [not pad_lowered]
    tags: [maintenance]
    invoke: {ros_service: bowling/pad_up}
    phrases: ["raise the buffer pad", "pull the pad up"]

  - name: switch_beacon_on
    description: Switches the amber warning beacon on.
    preconditions: [not beacon_on]
    effects: [beacon_on]
    tags: [safety]
    invoke: {ros_service: bowling/beacon_on}
    phrases: ["turn on the beacon", "switch the warning beacon on"]

  - name: switch_beacon_off
    description: Switches the amber warning beacon off.
    preconditions: [beacon_on]
    effects: [not beacon_on]
    tags: [safety]
    invoke: {ros_service: bowling/beacon_off}
    phrases: ["turn off the beacon", "switch the warning beacon off"]

  - name: show_message
    description: Writes a text on the score screen of the lane the robot is at, from the lane console.
    parameters:
      screen: screen
      message: {type: text, description: the text to show}
      at: {type: lane, planning_only: true}
    preconditions: [robot_at(at), "mounted_at(screen, at)"]
    effects: ["showing(screen, message)"]
    tags: [display]
    invoke: {ros_service: bowling/show_message}
    phrases: ["show {message} on the {screen}", "display {message} on the {screen}", "write {message} on the {screen}"]

  - name: announce
    description: Announces a message over the loudspeakers of the alley.
    parameters:
      message: {type: text, description: the message to announce}
    effects: [announced(message)]
    tags: [speech]
    invoke: {ros_service: bowling/announce}
    phrases: ["announce {message}", "say {message}", "call out {message}"]

  - name: start_timer
    description: Starts the game timer of a lane for a number of minutes.
    parameters:
      lane: lane
      minutes: {type: int, min: 1, max: 240, description: minutes}
    effects: ["timer_set(lane, minutes)"]
    tags: [lanes]
    invoke: {ros_service: bowling/start_timer}
    phrases: ["start a {minutes} minute timer on {lane}", "set the timer on {lane} to {minutes} minutes"]

  - name: sanitize_shoes
    description: Sprays the held pair of shoes with disinfectant.
    parameters:
      shoes: shoes
    preconditions: [holding(shoes)]
    effects: [sanitized(shoes)]
    tags: [maintenance]
    invoke: {ros_action: bowling/spray_shoes}
    phrases: ["sanitize the {shoes}", "disinfect the {shoes}", "spray the {shoes}"]

world:
  objects:
    charging_dock: {type: place, aliases: [dock, charger]}
    front_desk: {type: place, aliases: [desk, counter]}
    snack_bar: {type: place, aliases: [bar, concession stand]}
    ball_rack: {type: place, aliases: [rack], description: the rack of house balls}
    shoe_rack_1: {type: place, aliases: [rack, shoe rack], attributes: {side: left}}
    shoe_rack_2: {type: place, aliases: [rack, shoe rack], attributes: {side: right}}
    lane_1: lane
    lane_2: lane
    lane_3: lane
    lane_4: lane
    screen_1: {type: screen, aliases: [score screen, scoreboard]}
    screen_2: {type: screen, aliases: [score screen, scoreboard]}
    screen_3: {type: screen, aliases: [score screen, scoreboard]}
    screen_4: {type: screen, aliases: [score screen, scoreboard]}
    ball_1: {type: ball, aliases: [bowling ball], attributes: {colour: red, weight: "8 lb"}}
    ball_2: {type: ball, aliases: [bowling ball], attributes: {colour: blue, weight: "10 lb"}}
    ball_3: {type: ball, aliases: [bowling ball], attributes: {colour: blue, weight: "12 lb"}}
    ball_4: {type: ball, aliases: [bowling ball], attributes: {colour: grey, weight: "14 lb"}}
    ball_5: {type: ball, aliases: [bowling ball], attributes: {colour: black, weight: "16 lb", owner: marcus}}
    shoes_1: {type: shoes, aliases: [pair, bowling shoes], attributes: {size: small, colour: red}}
    shoes_2: {type: shoes, aliases: [pair, bowling shoes], attributes: {size: medium, colour: blue}}
    shoes_3: {type: shoes, aliases: [pair, bowling shoes], attributes: {size: large, colour: blue}}
    shoes_4: {type: shoes, aliases: [pair, bowling shoes], attributes: {size: large, colour: grey}}
    cola: {type: drink, aliases: [coke, soda], attributes: {flavour: cola, can: red}}
    root_beer: {type: drink, aliases: [soda], attributes: {flavour: root beer, can: brown}}
    lemonade: drink
    water: {type: drink, aliases: [bottle of water, water bottle]}
    nachos: snack
    fries: {type: snack, aliases: [chips]}
    dana: {type: person, description: a league bowler}
    marcus: {type: person, description: a regular with his own ball}
    ellie: {type: person, description: a girl at her birthday party}
  facts:
    - robot_at(charging_dock)
    - gripper_empty
    - "item_at(ball_1, ball_rack)"
    - "item_at(ball_2, ball_rack)"
    - "item_at(ball_3, ball_rack)"
    - "item_at(ball_4, lane_3)"
    - "item_at(ball_5, lane_3)"
    - "item_at(shoes_1, shoe_rack_1)"
    - "item_at(shoes_2, shoe_rack_1)"
    - "item_at(shoes_3, shoe_rack_2)"
    - "item_at(shoes_4, front_desk)"
    - "item_at(cola, snack_bar)"
    - "item_at(root_beer, snack_bar)"
    - "item_at(lemonade, snack_bar)"
    - "item_at(water, snack_bar)"
    - "item_at(nachos, snack_bar)"
    - "item_at(fries, snack_bar)"
    - "person_at(dana, lane_1)"
    - "person_at(marcus, lane_3)"
    - "person_at(ellie, lane_3)"
    - "mounted_at(screen_1, lane_1)"
    - "mounted_at(screen_2, lane_2)"
    - "mounted_at(screen_3, lane_3)"
    - "mounted_at(screen_4, lane_4)"
    - pins_set(lane_1)
    - pins_set(lane_2)
    - lane_oiled(lane_1)
