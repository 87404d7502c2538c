# A car-repair workshop robot: a mobile base with a lifting arm that takes interchangeable tool
# heads (wrench, tyre gun, oil pump), a torque sensor in the wrench, a work light, a tablet for
# the job cards and a speaker. It drives between the bays, the parts store, the tyre rack and the
# customer desk, works the car lifts, swaps tyres, drains and refills oil, torques wheel nuts,
# fetches parts, writes notes on job cards and tells people things.
name: garage
description: A workshop robot that drives between the repair bays, the parts store, the tyre rack and the customer desk, works the car lifts, swaps tyres, changes oil, torques wheel nuts, fetches parts, writes job card notes and talks to mechanics and customers.

types:
  place: {description: a place in the workshop}
  bay: {parent: place, description: a repair bay with a car lift}
  car: {description: a customer's car in for work}
  lift: {description: a car lift in a repair bay}
  tool_head: {description: an interchangeable tool head for the robot's arm}
  part: {description: a spare part the robot can carry in its tray}
  tyre_set: {parent: part, description: a set of four tyres on rims}
  person: {description: a mechanic or a customer}
  job_card: {description: "the job card of a car, kept on the robot's tablet"}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  arm_folded: {description: the robot's lifting arm is folded in against the base}
  light_on: {description: the robot's work light is on}
  head_free: {description: no tool head is fitted to the robot's arm}
  head_fitted: {args: [tool_head], description: the tool head is fitted to the robot's arm}
  car_in: {args: [car, bay], description: the car stands in the bay}
  lift_in: {args: [lift, bay], description: the lift is in the bay}
  lift_raised: {args: [lift], description: the lift is raised with its car up in the air}
  part_at: {args: [part, place], description: the part is at the place}
  carrying: {args: [part], description: the robot carries the part in its tray}
  person_at: {args: [person, place], description: the person is at the place}
  tyres_fitted: {args: [car, tyre_set], description: the tyre set has been fitted to the car}
  nuts_torqued: {args: [car, int], description: the car's wheel nuts are tightened to this torque in newton metres}
  oil_drained: {args: [car], description: the old engine oil has been drained from the car}
  oil_refilled: {args: [car, float], description: the car's engine has been refilled with this many litres of oil}
  brake_report: {args: [car], description: a brake inspection report for the car is on its job card}
  noted: {args: [job_card, text], description: the note is written on the job card}
  told: {args: [person, text], description: the robot has told the person the message}

constants:
  wrench: tool_head
  tyre_gun: tool_head
  oil_pump: tool_head

capabilities:
  - name: drive_to
    description: Drives the robot's base to a place in the workshop; the arm must be folded.
    parameters:
      destination: place
      speed: {type: float, min: 1, max: 8, default: 4, description: kilometres per hour}
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), arm_folded, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [base]
    phrases: ["drive to the {destination}", "go to the {destination}", "move to the {destination}"]

  - name: fold_arm
    description: Folds the lifting arm in against the base.
    effects: [arm_folded]
    tags: [arm]
    phrases: ["fold the arm", "stow your arm"]

  - name: unfold_arm
    description: Unfolds the lifting arm so it can reach and work.
    preconditions: [arm_folded]
    effects: [not arm_folded]
    tags: [arm]
    phrases: ["unfold the arm", "extend your arm"]

  - name: switch_on_light
    description: Switches on the robot's work light.
    parameters:
      brightness: {type: text, choices: [dim, bright], default: bright, description: how bright the light is}
    effects: [light_on]
    tags: [light]
    phrases: ["switch on the work light", "turn the light on"]

  - name: switch_off_light
    description: Switches off the robot's work light.
    effects: [not light_on]
    tags: [light]
    phrases: ["switch off the work light", "turn the light off"]

  - name: raise_lift
    description: Raises the car lift in the bay where the robot is.
    parameters:
      lift: lift
      at: {type: bay, planning_only: true}
    preconditions: [robot_at(at), "lift_in(lift, at)", not lift_raised(lift)]
    effects: [lift_raised(lift)]
    tags: [lift]
    phrases: ["raise the {lift}", "put the {lift} up"]

  - name: lower_lift
    description: Lowers the car lift in the bay where the robot is; the arm must be folded out of the way.
    parameters:
      lift: lift
      at: {type: bay, planning_only: true}
    preconditions: [robot_at(at), "lift_in(lift, at)", lift_raised(lift), arm_folded]
    effects: [not lift_raised(lift)]
    tags: [lift]
    phrases: ["lower the {lift}", "bring the {lift} down"]

  - name: fit_tool_head
    description: Fits a tool head from the robot's own carousel to the bare arm; the arm must be folded.
    parameters:
      head: tool_head
    preconditions: [head_free, arm_folded]
    effects: [head_fitted(head), not head_free]
    tags: [arm]
    phrases: ["fit the {head}", "mount the {head}", "put the {head} on"]

  - name: remove_tool_head
    description: Takes the fitted tool head off the arm and back to the carousel; the arm must be folded.
    parameters:
      head: tool_head
    preconditions: [head_fitted(head), arm_folded]
    effects: [head_free, not head_fitted(head)]
    tags: [arm]
    phrases: ["remove the {head}", "take the {head} off"]

  - name: fetch_part
    description: Picks up a part at the robot's place with the arm and puts it in the tray.
    parameters:
      part: part
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "part_at(part, at)", not arm_folded]
    effects: [carrying(part), "not part_at(part, at)"]
    tags: [arm, parts]
    phrases: ["fetch the {part}", "pick up the {part}"]

  - name: put_down_part
    description: Takes a part out of the tray and sets it down at the robot's place.
    parameters:
      part: part
      place: place
    preconditions: [carrying(part), robot_at(place), not arm_folded]
    effects: ["part_at(part, place)", not carrying(part)]
    tags: [arm, parts]
    phrases: ["put the {part} down at the {place}", "leave the {part} at the {place}", "drop off the {part} at the {place}"]

  - name: swap_tyres
    description: Swaps the wheels of a raised car for a tyre set from the tray with the tyre gun, under the work light.
    parameters:
      car: car
      tyres: tyre_set
      at: {type: bay, planning_only: true}
      lift: {type: lift, planning_only: true}
    preconditions: [robot_at(at), "car_in(car, at)", "lift_in(lift, at)", lift_raised(lift), carrying(tyres), head_fitted(tyre_gun), not arm_folded, light_on]
    effects: ["tyres_fitted(car, tyres)", not carrying(tyres)]
    tags: [tyres]
    phrases: ["swap the tyres on the {car} for the {tyres}", "fit the {tyres} to the {car}", "change the tyres on the {car}"]

  - name: tighten_wheel_nuts
    description: Tightens a car's wheel nuts with the wrench head to a torque read by the torque sensor; the car must be on the ground.
    parameters:
      car: car
      torque: {type: int, min: 40, max: 250, default: 120, description: newton metres}
      at: {type: bay, planning_only: true}
      lift: {type: lift, planning_only: true}
    preconditions: [robot_at(at), "car_in(car, at)", "lift_in(lift, at)", not lift_raised(lift), head_fitted(wrench), not arm_folded]
    effects: ["nuts_torqued(car, torque)"]
    tags: [wheels]
    phrases: ["tighten the wheel nuts on the {car} to {torque} Nm", "tighten the wheel nuts on the {car}"]

  - name: drain_oil
    description: Drains the old engine oil from a raised car with the oil pump head, under the work light.
    parameters:
      car: car
      at: {type: bay, planning_only: true}
      lift: {type: lift, planning_only: true}
    preconditions: [robot_at(at), "car_in(car, at)", "lift_in(lift, at)", lift_raised(lift), head_fitted(oil_pump), not arm_folded, light_on]
    effects: [oil_drained(car)]
    tags: [oil]
    phrases: ["drain the oil from the {car}", "drain the {car}"]

  - name: refill_oil
    description: Refills a drained car's engine with a number of litres of fresh oil through the oil pump head.
    parameters:
      car: car
      litres: {type: float, min: 0.5, max: 8, description: litres of oil}
      grade: {type: text, choices: [5w30, 10w40], default: 5w30, description: the oil grade}
      at: {type: bay, planning_only: true}
    preconditions: [robot_at(at), "car_in(car, at)", oil_drained(car), head_fitted(oil_pump), not arm_folded]
    effects: ["oil_refilled(car, litres)", not oil_drained(car)]
    tags: [oil]
    phrases: ["refill the {car} with {litres} litres of oil", "fill the {car} up with {litres} litres"]

  - name: inspect_brakes
    description: Inspects the brakes of a raised car under the work light and files a brake report on its job card.
    parameters:
      car: car
      at: {type: bay, planning_only: true}
      lift: {type: lift, planning_only: true}
    preconditions: [robot_at(at), "car_in(car, at)", "lift_in(lift, at)", lift_raised(lift), light_on]
    effects: [brake_report(car)]
    tags: [inspection]
    phrases: ["inspect the brakes on the {car}", "check the brakes of the {car}"]

  - name: write_note
    description: Writes a note on a job card with the tablet.
    parameters:
      card: job_card
      note: {type: text, description: the note to write}
    effects: ["noted(card, note)"]
    tags: [tablet]
    phrases: ["write {note} on the {card}", "add {note} to the {card}"]

  - name: tell_person
    description: Tells a person a message through the speaker; the robot must be where the person is.
    parameters:
      person: person
      message: {type: text, description: the message to say}
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "person_at(person, at)"]
    effects: ["told(person, message)"]
    tags: [speech]
    phrases: ["tell {person} {message}", "let {person} know {message}", "say {message} to {person}"]

world:
  objects:
    bay_1: {type: bay, description: the first repair bay}
    bay_2: {type: bay, description: the second repair bay}
    bay_3: {type: bay, description: the third repair bay}
    parts_store: {type: place, aliases: [store, stores, parts room]}
    tyre_rack: {type: place, aliases: [rack]}
    customer_desk: {type: place, aliases: [desk, front desk, reception]}
    lift_1: {type: lift, description: the lift in bay 1}
    lift_2: {type: lift, description: the lift in bay 2}
    lift_3: {type: lift, description: the lift in bay 3}
    red_hatchback: {type: car, aliases: [hatchback, fiesta], attributes: {colour: red, owner: mrs_okafor, make: ford}}
    blue_van: {type: car, aliases: [van, transit], attributes: {colour: blue, owner: mr_lee, make: ford}}
    silver_estate: {type: car, aliases: [estate, passat], attributes: {colour: silver, owner: mr_lee, make: volkswagen}}
    wrench: {type: tool_head, aliases: [wrench head]}
    tyre_gun: {type: tool_head, aliases: [tyre gun, impact gun]}
    oil_pump: {type: tool_head, aliases: [oil pump, pump head]}
    oil_filter: {type: part, aliases: [oil filter, filter], attributes: {kind: filter}}
    air_filter: {type: part, aliases: [air filter, filter], attributes: {kind: filter}}
    front_brake_pads: {type: part, aliases: [brake pads, pads, front pads], attributes: {position: front}}
    rear_brake_pads: {type: part, aliases: [brake pads, pads, rear pads], attributes: {position: rear}}
    wiper_blades: {type: part, aliases: [wipers, wiper blades]}
    spark_plugs: {type: part, aliases: [plugs, spark plugs]}
    winter_tyres: {type: tyre_set, aliases: [winter tyres, winter set, tyres], attributes: {season: winter, size: large}}
    summer_tyres: {type: tyre_set, aliases: [summer tyres, summer set, tyres], attributes: {season: summer, size: small}}
    mike: {type: person, attributes: {kind: mechanic}}
    priya: {type: person, attributes: {kind: mechanic}}
    mrs_okafor: {type: person, attributes: {kind: customer}}
    mr_lee: {type: person, attributes: {kind: customer}}
    job_card_1: {type: job_card, attributes: {car: red_hatchback}}
    job_card_2: {type: job_card, attributes: {car: blue_van}}
    job_card_3: {type: job_card, attributes: {car: silver_estate}}
  facts:
    - robot_at(bay_1)
    - arm_folded
    - head_fitted(wrench)
    - "car_in(red_hatchback, bay_1)"
    - "car_in(blue_van, bay_2)"
    - "car_in(silver_estate, bay_3)"
    - "lift_in(lift_1, bay_1)"
    - "lift_in(lift_2, bay_2)"
    - "lift_in(lift_3, bay_3)"
    - lift_raised(lift_3)
    - oil_drained(silver_estate)
    - "part_at(oil_filter, parts_store)"
    - "part_at(air_filter, bay_3)"
    - "part_at(front_brake_pads, parts_store)"
    - "part_at(rear_brake_pads, parts_store)"
    - "part_at(wiper_blades, parts_store)"
    - "part_at(spark_plugs, parts_store)"
    - "part_at(winter_tyres, tyre_rack)"
    - "part_at(summer_tyres, tyre_rack)"
    - "person_at(mike, bay_2)"
    - "person_at(priya, bay_3)"
    - "person_at(mrs_okafor, customer_desk)"
    - "person_at(mr_lee, customer_desk)"
