# A conveyor-belt sushi bar's service robot: it drives between the kitchen, the prep counter,
# the belt's loading point, the dishwasher rack and the seats, carries one coloured plate at a
# time in its gripper, runs the belt, cooks rice, tops up condiments at the seats, rings the
# bell for the chef, makes announcements, prints bills and photographs dishes for the menu.
name: sushi
description: A sushi-bar robot that carries coloured plates between the counter, the conveyor belt, the seats and the dishwasher rack, runs the belt, cooks rice, refills condiments, rings the bell, announces, prints bills and photographs dishes.

types:
  place: {description: a spot in the restaurant the robot can drive to}
  station: {parent: place, description: "a work spot: the prep counter, the belt's loading point or the dishwasher rack"}
  seat: {parent: place, description: where guests sit}
  table: {parent: seat, description: a dining table}
  booth: {parent: seat, description: a booth with benches}
  plate: {description: "a coloured plate, with a dish on it or empty"}
  condiment: {description: a condiment the robot carries in its caddy}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  plate_at: {args: [plate, place], description: the plate is at the place}
  holding: {args: [plate], description: the robot's gripper holds the plate}
  gripper_empty: {description: the robot's gripper holds nothing}
  arm_raised: {description: the robot's arm is raised}
  belt_running: {description: the conveyor belt is running}
  belt_speed: {args: [int], description: the belt was started at this speed in percent}
  rice_cooking: {description: the rice cooker is on and cooking}
  rice_timer: {args: [int], description: the rice cooker timer was set to this many minutes}
  stocked: {args: [condiment, seat], description: the condiment has been topped up at the seat}
  bell_rung: {description: the bell has been rung}
  announced: {args: [text], description: the robot has announced the message through its speaker}
  bill_printed: {args: [seat], description: the bill (receipt) for the seat has been printed}
  photographed: {args: [plate], description: the robot has taken a photo of the plate}
  empty: {args: [plate], description: the plate has been eaten from and is empty}

constants:
  kitchen: place

capabilities:
  - name: drive_to
    description: Drives the robot to a place. The arm must be lowered while driving.
    parameters:
      destination: place
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), not arm_raised, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 1
    tags: [locomotion]
    invoke: {ros_action: sushibot/drive_to}
    phrases: ["go to the {destination}", "drive to the {destination}", "roll over to the {destination}"]

  - name: raise_arm
    description: Raises the robot's arm.
    preconditions: [not arm_raised]
    effects: [arm_raised]
    tags: [body]
    invoke: {ros_action: sushibot/arm_up}
    phrases: ["raise your arm", "lift your arm", "put your arm up"]

  - name: lower_arm
    description: Lowers the robot's arm to its driving position.
    preconditions: [arm_raised]
    effects: [not arm_raised]
    tags: [body]
    invoke: {ros_action: sushibot/arm_down}
    phrases: ["lower your arm", "put your arm down", "tuck your arm in"]

  - name: pick_up_plate
    description: Picks up a plate at the robot's place with the empty gripper.
    parameters:
      plate: plate
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "plate_at(plate, at)", gripper_empty]
    effects: [holding(plate), not gripper_empty, "not plate_at(plate, at)"]
    cost: 1
    tags: [manipulation]
    invoke: {ros_action: sushibot/pick_plate}
    phrases: ["pick up the {plate}", "grab the {plate}", "lift the {plate}"]

  - name: serve_plate
    description: Serves the held plate to the table or booth the robot is at.
    parameters:
      plate: plate
      seat: seat
    preconditions: [holding(plate), robot_at(seat)]
    effects: ["plate_at(plate, seat)", gripper_empty, not holding(plate)]
    cost: 1
    tags: [manipulation, service]
    invoke: {ros_action: sushibot/serve_plate}
    phrases: ["serve the {plate} to {seat}", "serve {seat} the {plate}", "bring the {plate} to {seat}"]

  - name: set_down_plate
    description: Sets the held plate down on the prep counter, the belt or the dishwasher rack.
    parameters:
      plate: plate
      spot: station
    preconditions: [holding(plate), robot_at(spot)]
    effects: ["plate_at(plate, spot)", gripper_empty, not holding(plate)]
    cost: 1
    tags: [manipulation]
    invoke: {ros_action: sushibot/set_down_plate}
    phrases: ["put the {plate} on the {spot}", "set the {plate} down on the {spot}", "load the {plate} onto the {spot}"]

  - name: start_belt
    description: Starts the conveyor belt at a speed.
    parameters:
      speed: {type: int, min: 10, max: 100, default: 50, description: percent of full speed}
    preconditions: [not belt_running]
    effects: [belt_running, belt_speed(speed)]
    tags: [belt]
    invoke: {ros_service: sushibot/belt_start}
    phrases: ["start the belt", "start the conveyor at {speed} percent", "run the belt at {speed} percent"]

  - name: stop_belt
    description: Stops the conveyor belt.
    preconditions: [belt_running]
    effects: [not belt_running]
    tags: [belt]
    invoke: {ros_service: sushibot/belt_stop}
    phrases: ["stop the belt", "switch off the conveyor", "turn the belt off"]

  - name: cook_rice
    description: Starts the rice cooker in the kitchen with its timer set in minutes.
    parameters:
      minutes: {type: int, min: 10, max: 90, default: 45, description: minutes}
    preconditions: [robot_at(kitchen), not rice_cooking]
    effects: [rice_cooking, rice_timer(minutes)]
    tags: [kitchen]
    invoke: {ros_service: sushibot/rice_cooker}
    phrases: ["cook rice for {minutes} minutes", "start the rice cooker for {minutes} minutes", "put the rice on"]

  - name: refill_condiment
    description: Tops up a condiment from the robot's caddy at the table or booth it is at.
    parameters:
      condiment: condiment
      seat: seat
    preconditions: [robot_at(seat)]
    effects: ["stocked(condiment, seat)"]
    tags: [service]
    invoke: {ros_action: sushibot/refill}
    phrases: ["refill the {condiment} at {seat}", "top up the {condiment} at {seat}"]

  - name: ring_bell
    description: Rings the bell at the counter to call the chef.
    effects: [bell_rung]
    tags: [signal]
    invoke: {ros_service: sushibot/bell}
    phrases: ["ring the bell", "sound the bell"]

  - name: announce
    description: Announces a message to the guests through the robot's speaker.
    parameters:
      message: {type: text, description: the words to announce}
    effects: [announced(message)]
    tags: [speech]
    invoke: {ros_service: sushibot/tts}
    phrases: ["announce {message}", "say {message}", "tell the guests {message}"]

  - name: print_bill
    description: Prints the bill (the receipt) for the table or booth the robot is at, counting its plates.
    parameters:
      seat: seat
    preconditions: [robot_at(seat)]
    effects: [bill_printed(seat)]
    tags: [service]
    invoke: {ros_service: sushibot/print_bill}
    phrases: ["print the bill for {seat}", "print the receipt for {seat}"]

  - name: take_photo
    description: Takes a photo of a plate at the robot's place, for the menu.
    parameters:
      plate: plate
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "plate_at(plate, at)"]
    effects: [photographed(plate)]
    tags: [camera]
    invoke: {ros_service: sushibot/camera}
    phrases: ["take a photo of the {plate}", "photograph the {plate}", "snap a picture of the {plate}"]

world:
  objects:
    kitchen: {type: place, description: the kitchen with the rice cooker}
    prep_counter: {type: station, aliases: [counter, chef's counter], description: where the chef puts finished plates}
    belt: {type: station, aliases: [conveyor, conveyor belt, sushi belt], description: the loading point of the conveyor belt}
    dish_rack: {type: station, aliases: [rack, dishwasher rack, dish rack], description: the dishwasher rack for used plates}
    entrance: {type: place, aliases: [door, front door]}
    table_1: table
    table_2: table
    table_3: table
    window_booth: {type: booth, attributes: {side: window}}
    corner_booth: {type: booth, attributes: {side: corner}}
    salmon_nigiri: {type: plate, aliases: [sake nigiri], attributes: {colour: red, kind: nigiri, price: "300 yen"}}
    tuna_nigiri: {type: plate, aliases: [maguro nigiri], attributes: {colour: red, kind: nigiri, price: "300 yen"}}
    ebi_nigiri: {type: plate, aliases: [ebi, shrimp nigiri, prawn nigiri], attributes: {colour: blue, kind: nigiri, price: "200 yen", seat: table_3}, description: ordered by table 3}
    tamago_nigiri: {type: plate, aliases: [tamago, egg nigiri], attributes: {colour: yellow, kind: nigiri, price: "150 yen"}}
    unagi_nigiri: {type: plate, aliases: [unagi, eel nigiri], attributes: {colour: gold, kind: nigiri, price: "500 yen"}}
    kappa_maki: {type: plate, aliases: [cucumber maki, cucumber roll], attributes: {colour: green, kind: maki, size: small, price: "100 yen"}}
    tekka_maki: {type: plate, aliases: [tekka roll], attributes: {colour: grey, kind: maki, size: small, price: "250 yen"}}
    futomaki: {type: plate, attributes: {colour: grey, kind: maki, size: large, price: "250 yen"}}
    california_roll: {type: plate, attributes: {colour: blue, kind: maki, size: large, price: "200 yen"}}
    used_plate_1: {type: plate, attributes: {colour: red, price: "300 yen"}}
    used_plate_2: {type: plate, attributes: {colour: blue, price: "200 yen"}}
    used_plate_3: {type: plate, attributes: {colour: green, price: "100 yen"}}
    soy_sauce: {type: condiment, aliases: [soy, shoyu]}
    pickled_ginger: {type: condiment, aliases: [ginger, gari]}
    wasabi: {type: condiment}
  facts:
    - robot_at(kitchen)
    - gripper_empty
    - arm_raised
    - "plate_at(salmon_nigiri, prep_counter)"
    - "plate_at(tamago_nigiri, prep_counter)"
    - "plate_at(unagi_nigiri, prep_counter)"
    - "plate_at(california_roll, prep_counter)"
    - "plate_at(tuna_nigiri, belt)"
    - "plate_at(ebi_nigiri, belt)"
    - "plate_at(kappa_maki, belt)"
    - "plate_at(tekka_maki, belt)"
    - "plate_at(futomaki, belt)"
    - "plate_at(used_plate_1, table_2)"
    - "plate_at(used_plate_2, table_2)"
    - "plate_at(used_plate_3, corner_booth)"
    - empty(used_plate_1)
    - empty(used_plate_2)
    - empty(used_plate_3)
    - "stocked(soy_sauce, table_1)"
    - "stocked(pickled_ginger, table_1)"
    - "stocked(wasabi, table_1)"
    - "stocked(soy_sauce, window_booth)"
    - "stocked(wasabi, corner_booth)"
