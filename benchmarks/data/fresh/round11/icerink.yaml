# An ice-rink service robot: hands out rental skates, moves cones, runs the ice resurfacer,
# works the PA and the scoreboard, looks after the bench heaters and takes photos of visitors.
name: icerink
description: A service robot at an ice rink that carries skates and cones, drives the resurfacer, makes PA announcements, updates the scoreboard, controls heaters and photographs visitors.

types:
  place: {description: a spot in the rink building the robot can drive to}
  rink: {parent: place, description: an ice surface}
  bench: {parent: place, description: a players' or spectators' bench}
  locker: {parent: place, description: a storage locker in the changing area}
  bay: {parent: place, description: the garage where the ice resurfacer is parked}
  item: {description: something the robot can carry}
  skates: {parent: item, description: a pair of rental or hockey skates}
  cone: {parent: item, description: a plastic training cone}
  visitor: {description: a person at the rink}
  heater: {description: an overhead radiant heater}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  item_at: {args: [item, place], description: the item is at the place}
  holding: {args: [item], description: the robot holds the item in its gripper}
  gripper_empty: {description: the robot's gripper holds nothing}
  arm_raised: {description: the robot's lifting arm is up}
  beacon_lit: {description: the robot's orange warning beacon light is flashing}
  given: {args: [item, visitor], description: the item has been handed to the visitor}
  visitor_at: {args: [visitor, place], description: the visitor is at the place}
  resurfaced: {args: [rink], description: the ice of the rink has been resurfaced}
  announced: {args: [text], description: the message was announced over the PA system}
  displayed: {args: [text], description: the message is shown on the scoreboard}
  heater_in: {args: [heater, place], description: the heater hangs above the place}
  heater_running: {args: [heater], description: the heater is switched on}
  heater_setting: {args: [heater, int], description: the heater is set to this temperature in degrees}
  photographed: {args: [visitor], description: the robot has taken a photo of the visitor}

capabilities:
  - name: go_to
    description: Drives the robot to a place; the lifting arm must be down while driving.
    parameters:
      destination: place
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), not arm_raised, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    tags: [mobility]
    phrases: ["go to the {destination}", "drive to the {destination}", "head over to the {destination}"]

  - name: pick_up
    description: Picks up an item at the robot's place with the gripper.
    parameters:
      item: item
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_at(item, at)", gripper_empty]
    effects: [holding(item), not gripper_empty, "not item_at(item, at)"]
    tags: [manipulation]
    phrases: ["pick up the {item}", "grab the {item}"]

  - name: put_down
    description: Sets the held item down at the place where the robot is.
    parameters:
      item: item
      place: place
    preconditions: [holding(item), robot_at(place)]
    effects: ["item_at(item, place)", gripper_empty, not holding(item)]
    tags: [manipulation]
    phrases: ["put the {item} on the {place}", "leave the {item} at the {place}", "put the {item} in the {place}"]

  - name: hand_over
    description: Hands the held item to a visitor standing at the robot's place.
    parameters:
      item: item
      visitor: visitor
      at: {type: place, planning_only: true}
    preconditions: [holding(item), robot_at(at), "visitor_at(visitor, at)"]
    effects: ["given(item, visitor)", gripper_empty, not holding(item)]
    tags: [manipulation, service]
    phrases: ["give the {item} to {visitor}", "hand {visitor} the {item}"]

  - name: lower_arm
    description: Lowers the robot's lifting arm to its stowed position.
    preconditions: [arm_raised]
    effects: [not arm_raised]
    tags: [body]
    phrases: ["lower your arm", "put your arm down"]

  - name: beacon_on
    description: Switches on the robot's orange warning beacon.
    preconditions: [not beacon_lit]
    effects: [beacon_lit]
    tags: [body, safety]
    phrases: ["turn on your beacon", "switch the warning light on"]

  - name: beacon_off
    description: Switches off the robot's orange warning beacon.
    preconditions: [beacon_lit]
    effects: [not beacon_lit]
    tags: [body, safety]
    phrases: ["turn off your beacon", "switch the warning light off"]

  - name: resurface_ice
    description: Drives the ice resurfacer (the Zamboni) from its bay over a rink to lay a fresh sheet of ice; the warning beacon must be on.
    parameters:
      rink: rink
      at: {type: bay, planning_only: true}
    preconditions: [robot_at(at), beacon_lit]
    effects: [resurfaced(rink)]
    cost: 3
    tags: [ice]
    phrases: ["resurface the {rink}", "flood the {rink}"]

  - name: announce
    description: Speaks a message over the rink's PA system.
    parameters:
      message: {type: text, description: the words to announce}
    effects: [announced(message)]
    tags: [speech]
    phrases: ["announce {message}", "say {message} over the PA"]

  - name: show_on_scoreboard
    description: Shows a message on the scoreboard above the main rink.
    parameters:
      message: {type: text, description: the text to show}
    effects: [displayed(message)]
    tags: [display]
    phrases: ["show {message} on the scoreboard", "put {message} on the scoreboard"]

  - name: heater_on
    description: Switches on a heater above the robot's place and sets its temperature.
    parameters:
      heater: heater
      temperature: {type: int, min: 10, max: 30, default: 20, description: degrees}
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "heater_in(heater, at)"]
    effects: [heater_running(heater), "heater_setting(heater, temperature)"]
    tags: [climate]
    phrases: ["turn on the {heater}", "set the {heater} to {temperature} degrees"]

  - name: heater_off
    description: Switches off a heater above the robot's place.
    parameters:
      heater: heater
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "heater_in(heater, at)", heater_running(heater)]
    effects: [not heater_running(heater)]
    tags: [climate]
    phrases: ["turn off the {heater}", "switch off the {heater}"]

  - name: take_photo
    description: Takes a photo of a visitor at the robot's place.
    parameters:
      visitor: visitor
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "visitor_at(visitor, at)"]
    effects: [photographed(visitor)]
    tags: [camera]
    phrases: ["take a photo of {visitor}", "photograph {visitor}"]

world:
  objects:
    rental_desk: {type: place, aliases: [rental counter, front desk, counter]}
    main_rink: {type: rink, aliases: [main ice, ice]}
    practice_rink: {type: rink, aliases: [practice ice, ice]}
    bench_1: {type: bench, attributes: {side: home}}
    bench_2: {type: bench, attributes: {side: away}}
    bench_3: {type: bench, description: the bench beside the practice rink}
    locker_1: {type: locker, attributes: {owner: maya}}
    locker_2: {type: locker, attributes: {owner: tom}}
    locker_3: {type: locker}
    resurfacer_bay: {type: bay, aliases: [zamboni bay, resurfacer bay]}
    skates_small: {type: skates, attributes: {size: small, colour: white}}
    skates_medium_black: {type: skates, attributes: {size: medium, colour: black}}
    skates_medium_white: {type: skates, attributes: {size: medium, colour: white}}
    skates_large: {type: skates, attributes: {size: large, colour: grey}}
    skates_hockey: {type: skates, aliases: [hockey skates], attributes: {size: large, colour: black, owner: tom}}
    cone_1: {type: cone, attributes: {colour: orange}}
    cone_2: {type: cone, attributes: {colour: orange}}
    cone_3: {type: cone, attributes: {colour: yellow}}
    cone_4: {type: cone, attributes: {colour: orange}}
    maya: visitor
    tom: visitor
    ines: visitor
    coach_dan: {type: visitor, aliases: [coach, dan]}
    heater_1: heater
    heater_2: heater
    heater_3: heater
  facts:
    - robot_at(rental_desk)
    - gripper_empty
    - arm_raised
    - "item_at(skates_small, rental_desk)"
    - "item_at(skates_medium_black, rental_desk)"
    - "item_at(skates_medium_white, rental_desk)"
    - "item_at(skates_large, bench_2)"
    - "item_at(skates_hockey, locker_2)"
    - "item_at(cone_1, resurfacer_bay)"
    - "item_at(cone_2, resurfacer_bay)"
    - "item_at(cone_3, main_rink)"
    - "item_at(cone_4, resurfacer_bay)"
    - "visitor_at(maya, bench_1)"
    - "visitor_at(tom, bench_2)"
    - "visitor_at(ines, rental_desk)"
    - "visitor_at(coach_dan, practice_rink)"
    - "heater_in(heater_1, bench_1)"
    - "heater_in(heater_2, bench_2)"
    - "heater_in(heater_3, rental_desk)"
    - heater_running(heater_2)
