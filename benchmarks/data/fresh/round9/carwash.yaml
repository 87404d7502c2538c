# A valeting robot in a hand car wash: it drives on rails between the wash bays, the valet bays,
# the parking spaces and the supply room, tows customers' vehicles between bays, washes them
# with its spray arm (the amber beacon must be lit while it sprays), vacuums interiors, fetches
# and applies products, sets tyre pressures, prints receipts and messages customers.
name: carwash
description: A car wash and valeting robot that moves between bays, tows vehicles, washes and vacuums them, applies valeting products, inflates tyres, prints receipts and messages customers.

types:
  location: {parent: object, description: a place on the site the robot can drive to}
  bay: {parent: location, description: a marked bay that holds one vehicle}
  wash_bay: {parent: bay, description: a bay with the high-pressure wash gantry}
  valet_bay: {parent: bay, description: a bay with a vacuum point for interior valeting}
  parking_space: {parent: bay, description: a space where vehicles wait before or after their service}
  storeroom: {parent: location, description: the room where products are kept}
  kiosk: {parent: location, description: the payment kiosk with the receipt printer}
  charger: {parent: location, description: the robot's charging point}
  vehicle: {parent: object, description: a customer's vehicle}
  product: {parent: object, description: a bottle or tin of valeting product the robot can carry}
  customer: {parent: object, description: a person whose vehicle is being serviced}

predicates:
  robot_at: {args: [location], description: the robot is at the location}
  vehicle_in: {args: [vehicle, bay], description: the vehicle stands in the bay}
  bay_free: {args: [bay], description: no vehicle stands in the bay}
  stocked_at: {args: [product, location], description: the product stands at the location}
  holding: {args: [product], description: the robot holds the product in its gripper}
  gripper_empty: {description: the robot's gripper holds nothing}
  arm_raised: {description: the robot's spray arm is raised into the working position}
  beacon_lit: {description: the robot's amber warning beacon is on}
  washed: {args: [vehicle], description: the vehicle's exterior has been washed}
  vacuumed: {args: [vehicle], description: the vehicle's interior has been vacuumed}
  treated_with: {args: [vehicle, product], description: the product has been applied to the vehicle}
  tyre_pressure: {args: [vehicle, int], description: the vehicle's tyres have been set to this pressure in psi}
  receipt_printed: {args: [vehicle], description: a receipt for the vehicle's service has been printed}
  messaged: {args: [customer, text], description: the customer has been sent the message}

capabilities:
  - name: drive_to
    description: Drives the robot along its rail to a location. The spray arm must be lowered first.
    parameters:
      destination: location
      from: {type: location, planning_only: true}
    preconditions: [robot_at(from), not arm_raised, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [locomotion]
    invoke: {ros_action: carwash/drive_to}
    phrases: ["drive to {destination}", "go to {destination}", "move over to {destination}"]

  - name: raise_arm
    description: Raises the spray arm into the working position.
    preconditions: [not arm_raised]
    effects: [arm_raised]
    tags: [arm]
    invoke: {ros_action: carwash/arm_up}
    phrases: ["raise your arm", "raise the spray arm", "put your arm up"]

  - name: lower_arm
    description: Lowers and stows the spray arm so the robot can drive.
    preconditions: [arm_raised]
    effects: [not arm_raised]
    tags: [arm]
    invoke: {ros_action: carwash/arm_down}
    phrases: ["lower your arm", "lower the spray arm", "stow the arm"]

  - name: beacon_on
    description: Switches on the amber warning beacon.
    preconditions: [not beacon_lit]
    effects: [beacon_lit]
    tags: [safety]
    invoke: {ros_service: carwash/beacon_on}
    phrases: ["switch on the beacon", "turn on the warning light", "turn the beacon on"]

  - name: beacon_off
    description: Switches off the amber warning beacon.
    preconditions: [beacon_lit]
    effects: [not beacon_lit]
    tags: [safety]
    invoke: {ros_service: carwash/beacon_off}
    phrases: ["switch off the beacon", "turn off the warning light", "turn the beacon off"]

  - name: tow_vehicle
    description: Hooks onto a vehicle and tows it into a free bay, going along with it.
    parameters:
      vehicle: vehicle
      destination: bay
      from: {type: bay, planning_only: true}
    preconditions: [robot_at(from), "vehicle_in(vehicle, from)", bay_free(destination), not arm_raised]
    effects: ["vehicle_in(vehicle, destination)", "not vehicle_in(vehicle, from)", bay_free(from), not bay_free(destination), robot_at(destination), not robot_at(from)]
    cost: 3
    tags: [towing]
    invoke: {ros_action: carwash/tow}
    phrases: ["tow the {vehicle} to {destination}", "tow the {vehicle} into {destination}", "pull the {vehicle} into {destination}", "move the {vehicle} to {destination}"]

  - name: wash_vehicle
    description: Washes a vehicle's exterior in a wash bay with the spray arm raised and the beacon lit.
    parameters:
      vehicle: vehicle
      programme: {type: text, choices: [standard, foam, deluxe], default: standard, description: the wash programme}
      at: {type: wash_bay, planning_only: true}
    preconditions: [robot_at(at), "vehicle_in(vehicle, at)", arm_raised, beacon_lit]
    effects: [washed(vehicle)]
    cost: 2
    tags: [washing]
    invoke: {ros_action: carwash/wash}
    phrases: ["wash the {vehicle}", "jet wash the {vehicle}", "clean the outside of the {vehicle}"]

  - name: vacuum_interior
    description: Vacuums the interior of a vehicle standing in a valet bay.
    parameters:
      vehicle: vehicle
      suction: {type: text, choices: [low, normal, max], default: normal, description: the suction level}
      at: {type: valet_bay, planning_only: true}
    preconditions: [robot_at(at), "vehicle_in(vehicle, at)"]
    effects: [vacuumed(vehicle)]
    cost: 2
    tags: [valeting]
    invoke: {ros_action: carwash/vacuum}
    phrases: ["vacuum the {vehicle}", "hoover the {vehicle}", "vacuum the inside of the {vehicle}"]

  - name: pick_up_product
    description: Picks up a product where it stands, with an empty gripper.
    parameters:
      product: product
      at: {type: location, planning_only: true}
    preconditions: [robot_at(at), "stocked_at(product, at)", gripper_empty]
    effects: [holding(product), not gripper_empty, "not stocked_at(product, at)"]
    tags: [handling]
    invoke: {ros_action: carwash/pick}
    phrases: ["pick up the {product}", "grab the {product}", "fetch the {product}"]

  - name: put_down_product
    description: Puts the held product down at the robot's location.
    parameters:
      product: product
      place: location
    preconditions: [holding(product), robot_at(place)]
    effects: ["stocked_at(product, place)", gripper_empty, not holding(product)]
    tags: [handling]
    invoke: {ros_action: carwash/place}
    phrases: ["put the {product} down in {place}", "leave the {product} in {place}", "put the {product} back in {place}"]

  - name: apply_product
    description: Applies the held product to a vehicle in the robot's bay.
    parameters:
      product: product
      vehicle: vehicle
      at: {type: bay, planning_only: true}
    preconditions: [holding(product), robot_at(at), "vehicle_in(vehicle, at)"]
    effects: ["treated_with(vehicle, product)"]
    cost: 2
    tags: [valeting]
    invoke: {ros_action: carwash/apply}
    phrases: ["apply the {product} to the {vehicle}", "use the {product} on the {vehicle}", "treat the {vehicle} with the {product}"]

  - name: inflate_tyres
    description: Inflates a vehicle's tyres to a pressure, with the robot in the vehicle's bay.
    parameters:
      vehicle: vehicle
      pressure: {type: int, min: 20, max: 50, default: 32, description: psi}
      at: {type: bay, planning_only: true}
    preconditions: [robot_at(at), "vehicle_in(vehicle, at)"]
    effects: ["tyre_pressure(vehicle, pressure)"]
    tags: [valeting]
    invoke: {ros_action: carwash/inflate}
    phrases: ["inflate the tyres of the {vehicle} to {pressure} psi", "pump up the tyres on the {vehicle} to {pressure} psi", "set the tyre pressure of the {vehicle} to {pressure} psi"]

  - name: print_receipt
    description: Prints a receipt for a vehicle's service at the payment kiosk.
    parameters:
      vehicle: vehicle
      at: {type: kiosk, planning_only: true}
    preconditions: [robot_at(at)]
    effects: [receipt_printed(vehicle)]
    tags: [service]
    invoke: {ros_service: carwash/print_receipt}
    phrases: ["print a receipt for the {vehicle}", "print the receipt for the {vehicle}"]

  - name: message_customer
    description: Sends a text message to a customer's phone.
    parameters:
      customer: customer
      message: {type: text, description: the words of the message}
    effects: ["messaged(customer, message)"]
    tags: [service]
    invoke: {ros_service: carwash/sms}
    phrases: ["text {customer} {message}", "message {customer} {message}", "tell {customer} {message}"]

world:
  objects:
    wash_bay_1: {type: wash_bay}
    wash_bay_2: {type: wash_bay}
    valet_bay_1: {type: valet_bay}
    valet_bay_2: {type: valet_bay}
    valet_bay_3: {type: valet_bay}
    parking_space_1: {type: parking_space}
    parking_space_2: {type: parking_space}
    parking_space_3: {type: parking_space}
    supply_room: {type: storeroom, aliases: [store room, stockroom]}
    pay_kiosk: {type: kiosk, aliases: [kiosk, till]}
    charging_point: {type: charger, aliases: [charger, dock]}
    blue_van: {type: vehicle, aliases: [van], attributes: {colour: blue, make: Ford, kind: van, size: large, owner: dave}}
    white_saloon: {type: vehicle, aliases: [car, saloon], attributes: {colour: white, make: BMW, kind: saloon, size: medium, owner: gemma}}
    grey_suv: {type: vehicle, aliases: [car, suv, 4x4], attributes: {colour: grey, make: Volvo, kind: suv, size: large, owner: omar}}
    red_hatchback: {type: vehicle, aliases: [car, hatchback], attributes: {colour: red, make: Fiat, kind: hatchback, size: small, owner: priya}}
    red_suv: {type: vehicle, aliases: [car, suv, 4x4], attributes: {colour: red, make: Kia, kind: suv, size: large, owner: tom}}
    black_estate: {type: vehicle, aliases: [car, estate], attributes: {colour: black, make: Audi, kind: estate, size: medium, owner: tom}}
    dave: {type: customer}
    gemma: {type: customer}
    omar: {type: customer}
    priya: {type: customer}
    tom: {type: customer}
    paste_wax: {type: product, aliases: [wax, carnauba wax], attributes: {kind: wax, form: paste}}
    spray_wax: {type: product, aliases: [wax], attributes: {kind: wax, form: spray}}
    tyre_shine: {type: product, aliases: [tyre gel, tire shine]}
    glass_cleaner: {type: product, aliases: [window cleaner]}
    pine_freshener: {type: product, aliases: [air freshener, freshener], attributes: {kind: air freshener, scent: pine}}
    vanilla_freshener: {type: product, aliases: [air freshener, freshener], attributes: {kind: air freshener, scent: vanilla}}
    leather_conditioner: {type: product, aliases: [leather cream]}
    dash_polish: {type: product, aliases: [dashboard polish, interior polish]}
  facts:
    - robot_at(charging_point)
    - gripper_empty
    - "vehicle_in(blue_van, wash_bay_1)"
    - "vehicle_in(grey_suv, valet_bay_1)"
    - "vehicle_in(white_saloon, valet_bay_2)"
    - "vehicle_in(red_hatchback, parking_space_1)"
    - "vehicle_in(red_suv, parking_space_2)"
    - "vehicle_in(black_estate, parking_space_3)"
    - bay_free(wash_bay_2)
    - bay_free(valet_bay_3)
    - washed(grey_suv)
    - washed(white_saloon)
    - "stocked_at(paste_wax, supply_room)"
    - "stocked_at(spray_wax, valet_bay_1)"
    - "stocked_at(tyre_shine, supply_room)"
    - "stocked_at(glass_cleaner, valet_bay_2)"
    - "stocked_at(pine_freshener, supply_room)"
    - "stocked_at(vanilla_freshener, supply_room)"
    - "stocked_at(leather_conditioner, supply_room)"
    - "stocked_at(dash_polish, supply_room)"
