# A car-park valet robot: a low flat tug that drives under a car, raises its lifting platform
# to carry the car between the drop-off zone, the bays on three levels and the pick-up zone,
# plugs electric cars into charging points, keeps the customers' keys in a key cabinet at the
# kiosk, photographs cars for the damage record, prints claim tickets and makes announcements.
name: valet
description: A valet robot that carries cars between bays on several levels, charges electric cars, handles keys from the key cabinet, photographs cars, prints claim tickets and makes announcements.

types:
  place: {parent: object, description: somewhere in the car park the robot can drive to}
  spot: {parent: place, description: a place where one car can stand}
  bay: {parent: spot, description: a numbered parking bay}
  charging_bay: {parent: bay, description: a parking bay with a charging point for electric cars}
  zone: {parent: spot, description: the drop-off or the pick-up zone at the entrance}
  office: {parent: place, description: the kiosk with the key cabinet}
  level: {parent: object, description: a floor of the car park}
  car: {parent: object, description: a customer's vehicle}
  key: {parent: object, description: a car key or key fob}
  customer: {parent: object, description: a person who left or collects a car}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  car_at: {args: [car, spot], description: the car stands at the spot}
  spot_free: {args: [spot], description: no car stands at the spot}
  on_level: {args: [place, level], description: the place is on that level of the car park}
  carrying: {args: [car], description: the robot carries the car on its platform}
  platform_empty: {description: the robot carries no car}
  lift_raised: {description: the robot's lifting platform is raised}
  plugged_in: {args: [car], description: the car is plugged into its charging point}
  charge_limit: {args: [car, int], description: the car charges up to that percentage}
  key_in_cabinet: {args: [key], description: the key hangs in the key cabinet}
  holding_key: {args: [key], description: the robot holds the key in its gripper}
  gripper_empty: {description: the robot's key gripper holds nothing}
  key_with: {args: [key, customer], description: the customer has the key}
  customer_at: {args: [customer, place], description: the customer waits at the place}
  photographed: {args: [car], description: a photo of the car has been taken for the damage record}
  ticket_printed: {args: [car], description: a claim ticket for the car has been printed}
  beacon_lit: {description: the robot's amber warning beacon is on}
  announced: {args: [text], description: the robot has announced the message over its speaker}
  waited: {args: [float], description: the robot has waited that many minutes}

capabilities:
  - name: drive_to
    description: Drives the robot to a place in the car park, with or without a car on its platform.
    parameters:
      destination: place
      speed: {type: float, min: 0.3, max: 2.5, default: 1.0, description: metres per second}
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [driving]
    invoke: {ros_action: valet/drive_to}
    phrases: ["drive to {destination}", "go to {destination}", "head to {destination}"]

  - name: pick_up_car
    description: Slides under a car at the robot's spot and raises the platform to carry it; the platform must be lowered first and the car unplugged.
    parameters:
      car: car
      at: {type: spot, planning_only: true}
    preconditions: [robot_at(at), "car_at(car, at)", platform_empty, not lift_raised, not plugged_in(car)]
    effects: [carrying(car), lift_raised, not platform_empty, "not car_at(car, at)", spot_free(at)]
    tags: [handling]
    invoke: {ros_action: valet/pick_up_car}
    phrases: ["pick up the {car}", "load the {car}", "lift the {car}"]

  - name: park_car
    description: Sets the carried car down in a free spot where the robot is and lowers the platform.
    parameters:
      car: car
      spot: spot
    preconditions: [carrying(car), robot_at(spot), spot_free(spot)]
    effects: ["car_at(car, spot)", platform_empty, not carrying(car), not lift_raised, not spot_free(spot)]
    tags: [handling]
    invoke: {ros_action: valet/park_car}
    phrases: ["park the {car} in {spot}", "set the {car} down in {spot}", "drop the {car} off at {spot}"]

  - name: lower_lift
    description: Lowers the robot's empty lifting platform.
    preconditions: [lift_raised, platform_empty]
    effects: [not lift_raised]
    tags: [handling]
    invoke: {ros_service: valet/lower_lift}
    phrases: ["lower the lift", "lower the platform", "put the lift down"]

  - name: plug_in_car
    description: Plugs an electric car standing in a charging bay into its charging point and sets the charge limit.
    parameters:
      car: car
      limit: {type: int, min: 50, max: 100, default: 80, description: percent}
      at: {type: charging_bay, planning_only: true}
    preconditions: [robot_at(at), "car_at(car, at)", not plugged_in(car)]
    effects: [plugged_in(car), "charge_limit(car, limit)"]
    tags: [charging]
    invoke: {ros_action: valet/plug_in}
    phrases: ["plug in the {car}", "charge the {car}", "charge the {car} to {limit} percent"]

  - name: unplug_car
    description: Unplugs a car from its charging point.
    parameters:
      car: car
      at: {type: spot, planning_only: true}
    preconditions: [robot_at(at), "car_at(car, at)", plugged_in(car)]
    effects: [not plugged_in(car)]
    tags: [charging]
    invoke: {ros_action: valet/unplug}
    phrases: ["unplug the {car}", "disconnect the {car}"]

  - name: fetch_key
    description: Takes a key out of the key cabinet at the kiosk with the gripper.
    parameters:
      key: key
      at: {type: office, planning_only: true}
    preconditions: [robot_at(at), key_in_cabinet(key), gripper_empty]
    effects: [holding_key(key), not key_in_cabinet(key), not gripper_empty]
    tags: [keys]
    invoke: {ros_action: valet/fetch_key}
    phrases: ["fetch the {key}", "get the {key} from the cabinet", "take the {key} out of the cabinet"]

  - name: return_key
    description: Hangs the held key back in the key cabinet at the kiosk.
    parameters:
      key: key
      at: {type: office, planning_only: true}
    preconditions: [robot_at(at), holding_key(key)]
    effects: [key_in_cabinet(key), gripper_empty, not holding_key(key)]
    tags: [keys]
    invoke: {ros_action: valet/return_key}
    phrases: ["return the {key} to the cabinet", "hang the {key} back up", "put the {key} back in the cabinet"]

  - name: hand_over_key
    description: Hands the held key to a customer waiting where the robot is.
    parameters:
      key: key
      customer: customer
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), holding_key(key), "customer_at(customer, at)"]
    effects: ["key_with(key, customer)", gripper_empty, not holding_key(key)]
    tags: [keys]
    invoke: {ros_action: valet/hand_over_key}
    phrases: ["hand the {key} to {customer}", "give the {key} to {customer}", "hand {customer} the {key}"]

  - name: photograph_car
    description: Takes a photo of a parked car at the robot's spot for the damage record.
    parameters:
      car: car
      at: {type: spot, planning_only: true}
    preconditions: [robot_at(at), "car_at(car, at)"]
    effects: [photographed(car)]
    tags: [camera]
    invoke: {ros_service: valet/photograph}
    phrases: ["photograph the {car}", "take a photo of the {car}", "take a picture of the {car}"]

  - name: print_ticket
    description: Prints a claim ticket for a car on the robot's receipt printer.
    parameters:
      car: car
    effects: [ticket_printed(car)]
    tags: [printing]
    invoke: {ros_service: valet/print_ticket}
    phrases: ["print a ticket for the {car}", "print the claim ticket for the {car}"]

  - name: turn_on_beacon
    description: Switches on the robot's amber warning beacon.
    preconditions: [not beacon_lit]
    effects: [beacon_lit]
    tags: [signals]
    invoke: {ros_service: valet/beacon_on}
    phrases: ["turn on the beacon", "switch the beacon on", "flash the beacon"]

  - name: turn_off_beacon
    description: Switches off the robot's amber warning beacon.
    preconditions: [beacon_lit]
    effects: [not beacon_lit]
    tags: [signals]
    invoke: {ros_service: valet/beacon_off}
    phrases: ["turn off the beacon", "switch the beacon off"]

  - name: announce
    description: Announces a message over the robot's loudspeaker.
    parameters:
      message: {type: text, description: the words to announce}
    effects: [announced(message)]
    tags: [speech]
    invoke: {ros_service: valet/announce}
    phrases: ["announce {message}", "say {message}", "call out {message}"]

  - name: wait
    description: Waits where it is for a number of minutes.
    parameters:
      minutes: {type: float, min: 0, exclusive_min: true, max: 120, description: minutes}
    effects: [waited(minutes)]
    tags: [timing]
    invoke: {ros_action: valet/wait}
    phrases: ["wait {minutes} minutes", "hold on for {minutes} minutes"]

world:
  objects:
    drop_off: {type: zone, aliases: [drop-off zone, drop off zone, entrance], description: where customers leave their cars}
    pick_up_zone: {type: zone, aliases: [pick-up zone, pickup zone, pickup, collection point, exit], description: where customers collect their cars}
    kiosk: {type: office, aliases: [key cabinet, cabinet, office], description: the attendant's kiosk with the key cabinet}
    bay_101: bay
    bay_102: bay
    bay_103: bay
    bay_201: bay
    bay_202: bay
    bay_301: bay
    charge_point_1: {type: charging_bay, aliases: [charging point 1, charger 1, ev bay 1]}
    charge_point_2: {type: charging_bay, aliases: [charging point 2, charger 2, ev bay 2]}
    level_1: {type: level, aliases: [ground floor, ground level]}
    level_2: {type: level}
    level_3: {type: level, aliases: [roof, roof level, top deck]}
    red_golf: {type: car, aliases: [golf, volkswagen, vw], attributes: {colour: red, owner: mrs_patel, power: petrol, size: medium}}
    blue_golf: {type: car, aliases: [golf, volkswagen, vw], attributes: {colour: blue, owner: mr_obrien, power: diesel, size: medium}}
    white_tesla: {type: car, aliases: [tesla, model 3], attributes: {colour: white, owner: dana, power: electric, size: medium}}
    grey_leaf: {type: car, aliases: [leaf, nissan, nissan leaf], attributes: {colour: grey, owner: mr_obrien, power: electric, size: medium}}
    black_van: {type: car, aliases: [van, transit, ford transit], attributes: {colour: black, power: diesel, size: large}}
    silver_mini: {type: car, aliases: [mini, mini cooper], attributes: {colour: silver, power: petrol, size: small}}
    yellow_fiat: {type: car, aliases: [fiat, fiat 500], attributes: {colour: yellow, power: petrol, size: small}}
    key_red_golf: {type: key, aliases: [key, fob], attributes: {car: red_golf, owner: mrs_patel}}
    key_blue_golf: {type: key, aliases: [key, fob], attributes: {car: blue_golf, owner: mr_obrien}}
    key_white_tesla: {type: key, aliases: [key, fob, key card], attributes: {car: white_tesla, owner: dana}}
    key_grey_leaf: {type: key, aliases: [key, fob], attributes: {car: grey_leaf, owner: mr_obrien}}
    key_black_van: {type: key, aliases: [key, fob], attributes: {car: black_van}}
    key_silver_mini: {type: key, aliases: [key, fob], attributes: {car: silver_mini}}
    key_yellow_fiat: {type: key, aliases: [key, fob], attributes: {car: yellow_fiat}}
    mrs_patel: {type: customer, aliases: [mrs patel, patel]}
    mr_obrien: {type: customer, aliases: [mr o'brien, o'brien, obrien]}
    dana: {type: customer, aliases: [dana]}
  facts:
    - robot_at(drop_off)
    - lift_raised
    - platform_empty
    - gripper_empty
    - "car_at(red_golf, drop_off)"
    - "car_at(blue_golf, bay_101)"
    - "car_at(grey_leaf, bay_102)"
    - "car_at(white_tesla, charge_point_1)"
    - plugged_in(white_tesla)
    - "car_at(black_van, bay_201)"
    - "car_at(silver_mini, bay_202)"
    - "car_at(yellow_fiat, bay_301)"
    - spot_free(bay_103)
    - spot_free(charge_point_2)
    - spot_free(pick_up_zone)
    - "on_level(drop_off, level_1)"
    - "on_level(pick_up_zone, level_1)"
    - "on_level(kiosk, level_1)"
    - "on_level(bay_101, level_1)"
    - "on_level(bay_102, level_1)"
    - "on_level(bay_103, level_1)"
    - "on_level(charge_point_1, level_1)"
    - "on_level(bay_201, level_2)"
    - "on_level(bay_202, level_2)"
    - "on_level(charge_point_2, level_2)"
    - "on_level(bay_301, level_3)"
    - key_in_cabinet(key_red_golf)
    - key_in_cabinet(key_blue_golf)
    - key_in_cabinet(key_white_tesla)
    - key_in_cabinet(key_grey_leaf)
    - key_in_cabinet(key_black_van)
    - key_in_cabinet(key_silver_mini)
    - key_in_cabinet(key_yellow_fiat)
    - "customer_at(mrs_patel, pick_up_zone)"
    - "customer_at(mr_obrien, pick_up_zone)"
    - "customer_at(dana, kiosk)"
