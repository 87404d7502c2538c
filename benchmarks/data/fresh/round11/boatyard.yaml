# A yard robot for a small boatyard and chandlery: it drives around the hard, carries ropes,
# fenders and paint, works the slipway hoist with its lifting arm, refuels boats at the fuel
# dock, paints and photographs hulls, and makes announcements over its loudspeaker.
name: boatyard
description: A boatyard robot that launches and hauls out boats at the slipway, refuels them, paints and photographs hulls, carries chandlery goods to customers and makes announcements.

types:
  place: {description: a spot in the boatyard the robot can drive to}
  cradle: {parent: place, description: a boat cradle on the hard where a boat stands ashore}
  boat: {description: a customer's boat}
  item: {description: something the robot can carry in its gripper}
  rope: {parent: item, description: a mooring line or rope}
  fender: {parent: item, description: a boat fender}
  paint_tin: {parent: item, description: a tin of paint}
  customer: {description: a person the robot serves}

constants:
  slipway: place
  fuel_dock: place

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  item_at: {args: [item, place], description: the item lies at the place}
  holding: {args: [item], description: the robot holds the item in its gripper}
  gripper_empty: {description: the robot's gripper is empty}
  arm_raised: {description: the robot's lifting arm is raised (up) to work the hoist}
  work_light_on: {description: the robot's work light is on}
  boat_on: {args: [boat, cradle], description: the boat stands ashore on the cradle}
  cradle_free: {args: [cradle], description: no boat stands on the cradle}
  afloat: {args: [boat], description: the boat is in the water}
  refuelled: {args: [boat, int], description: the boat has been refuelled with that many litres}
  hull_painted: {args: [boat, paint_tin], description: the boat's hull has been painted with the paint in the tin}
  photographed: {args: [boat], description: the robot has taken a photo of the boat}
  given_to: {args: [item, customer], description: the robot has handed the item to the customer}
  customer_at: {args: [customer, place], description: the customer is waiting at the place}
  announced: {args: [text], description: the robot has announced the message over its loudspeaker}

capabilities:
  - name: go_to
    description: Drives the robot to a place in the yard; the lifting arm must be down.
    parameters:
      destination: place
      speed: {type: float, min: 0.2, max: 1.5, default: 0.8, description: metres per second}
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), not arm_raised, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [driving]
    phrases: ["go to {destination}", "drive to {destination}", "head over to {destination}"]

  - name: pick_up
    description: Picks up an item lying at the robot's place with the gripper.
    parameters:
      item: item
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_at(item, at)", gripper_empty]
    effects: [holding(item), not gripper_empty, "not item_at(item, at)"]
    tags: [handling]
    phrases: ["pick up {item}", "grab {item}", "fetch {item}"]

  - name: put_down
    description: Puts the held item down at the robot's place.
    parameters:
      item: item
      spot: place
    preconditions: [holding(item), robot_at(spot)]
    effects: ["item_at(item, spot)", gripper_empty, not holding(item)]
    tags: [handling]
    phrases: ["put {item} down at {spot}", "drop {item} at {spot}", "leave {item} at {spot}"]

  - name: hand_over
    description: Hands the held item to a customer waiting at the robot's place.
    parameters:
      item: item
      customer: customer
      at: {type: place, planning_only: true}
    preconditions: [holding(item), robot_at(at), "customer_at(customer, at)"]
    effects: ["given_to(item, customer)", gripper_empty, not holding(item)]
    tags: [handling, service]
    phrases: ["give {item} to {customer}", "hand {item} to {customer}", "hand over {item} to {customer}"]

  - name: launch_boat
    description: Lifts a boat off its cradle with the slipway hoist and lowers it into the water; the robot works the hoist from the slipway with its arm raised.
    parameters:
      boat: boat
      cradle: {type: cradle, planning_only: true}
    preconditions: [robot_at(slipway), "boat_on(boat, cradle)", arm_raised]
    effects: [afloat(boat), "not boat_on(boat, cradle)", cradle_free(cradle)]
    cost: 3
    tags: [hoist]
    phrases: ["launch {boat}", "put {boat} in the water"]

  - name: haul_out
    description: Lifts a boat out of the water with the slipway hoist and sets it on a free cradle; the robot works the hoist from the slipway with its arm raised.
    parameters:
      boat: boat
      cradle: cradle
    preconditions: [robot_at(slipway), afloat(boat), cradle_free(cradle), arm_raised]
    effects: ["boat_on(boat, cradle)", not afloat(boat), not cradle_free(cradle)]
    cost: 3
    tags: [hoist]
    phrases: ["haul out {boat}", "haul {boat} out onto {cradle}", "lift {boat} out of the water"]

  - name: refuel_boat
    description: Refuels a boat in the water at the fuel dock with a number of litres of diesel.
    parameters:
      boat: boat
      litres: {type: int, min: 5, max: 400, default: 50, description: litres of diesel}
    preconditions: [robot_at(fuel_dock), afloat(boat)]
    effects: ["refuelled(boat, litres)"]
    tags: [fuel, service]
    phrases: ["refuel {boat} with {litres} litres", "refuel {boat}", "fill up {boat}"]

  - name: paint_hull
    description: Paints the hull of a boat standing on a cradle with the paint in the tin the robot holds.
    parameters:
      boat: boat
      tin: paint_tin
      coats: {type: int, min: 1, max: 3, default: 1, description: coats of paint}
      at: {type: cradle, planning_only: true}
    preconditions: [holding(tin), robot_at(at), "boat_on(boat, at)"]
    effects: ["hull_painted(boat, tin)"]
    cost: 4
    tags: [maintenance]
    phrases: ["paint {boat} with {tin}", "paint the hull of {boat} with {tin}"]

  - name: photograph_boat
    description: Takes a photo of a boat standing on a cradle at the robot's place.
    parameters:
      boat: boat
      at: {type: cradle, planning_only: true}
    preconditions: [robot_at(at), "boat_on(boat, at)"]
    effects: [photographed(boat)]
    tags: [camera]
    phrases: ["photograph {boat}", "take a photo of {boat}"]

  - name: raise_arm
    description: Raises the robot's lifting arm so it can work the hoist.
    preconditions: [not arm_raised]
    effects: [arm_raised]
    tags: [body]
    phrases: ["raise your arm", "lift your arm"]

  - name: lower_arm
    description: Lowers the robot's lifting arm so it can drive.
    preconditions: [arm_raised]
    effects: [not arm_raised]
    tags: [body]
    phrases: ["lower your arm", "put your arm down"]

  - name: switch_on_light
    description: Switches the robot's work light on.
    preconditions: [not work_light_on]
    effects: [work_light_on]
    tags: [body]
    phrases: ["switch on your light", "turn on the work light"]

  - name: switch_off_light
    description: Switches the robot's work light off.
    preconditions: [work_light_on]
    effects: [not work_light_on]
    tags: [body]
    phrases: ["switch off your light", "turn off the work light"]

  - name: announce
    description: Announces a message over the robot's loudspeaker.
    parameters:
      message: {type: text, description: the words to announce}
    effects: [announced(message)]
    tags: [speech]
    phrases: ["announce {message}", "call out {message}", "say {message} over the loudspeaker"]

world:
  objects:
    slipway: {type: place, aliases: [slip, ramp]}
    fuel_dock: {type: place, aliases: [fuel berth, fuel pontoon, pumps]}
    chandlery: {type: place, aliases: [shop, chandler's]}
    paint_shed: {type: place, aliases: [paint store]}
    office: {type: place, aliases: [yard office]}
    cradle_1: cradle
    cradle_2: cradle
    cradle_3: cradle
    cradle_4: cradle
    blue_heron: {type: boat, aliases: [heron], attributes: {colour: blue, size: large, kind: yacht, owner: margaret}}
    little_auk: {type: boat, aliases: [auk], attributes: {colour: grey, size: small, kind: dinghy, owner: margaret}}
    osprey: {type: boat, attributes: {colour: red, size: medium, kind: motor launch, owner: raj}}
    sea_otter: {type: boat, aliases: [otter], attributes: {colour: white, size: small, kind: dinghy, owner: tom}}
    kestrel: {type: boat, attributes: {colour: green, size: large, kind: yacht, owner: raj}}
    rope_1: {type: rope, aliases: [line, mooring line], attributes: {colour: blue, length: 20 metres}}
    rope_2: {type: rope, aliases: [line, mooring line], attributes: {colour: red, length: 15 metres}}
    rope_3: {type: rope, aliases: [line, mooring line], attributes: {colour: white, length: 10 metres}}
    fender_1: {type: fender, attributes: {colour: white, size: large}}
    fender_2: {type: fender, attributes: {colour: white, size: small}}
    fender_3: {type: fender, attributes: {colour: black, size: large}}
    tin_1: {type: paint_tin, aliases: [paint, tin], attributes: {colour: navy, kind: antifouling}}
    tin_2: {type: paint_tin, aliases: [paint, tin], attributes: {colour: red, kind: antifouling}}
    tin_3: {type: paint_tin, aliases: [paint, tin], attributes: {colour: white, kind: topcoat}}
    tin_4: {type: paint_tin, aliases: [paint, tin], attributes: {colour: grey, kind: primer}}
    margaret: customer
    tom: customer
    raj: customer
  facts:
    - robot_at(chandlery)
    - gripper_empty
    - "boat_on(blue_heron, cradle_1)"
    - "boat_on(little_auk, cradle_2)"
    - "boat_on(osprey, cradle_3)"
    - cradle_free(cradle_4)
    - afloat(sea_otter)
    - afloat(kestrel)
    - "item_at(rope_1, chandlery)"
    - "item_at(rope_2, chandlery)"
    - "item_at(rope_3, chandlery)"
    - "item_at(fender_1, chandlery)"
    - "item_at(fender_2, chandlery)"
    - "item_at(fender_3, fuel_dock)"
    - "item_at(tin_1, paint_shed)"
    - "item_at(tin_2, paint_shed)"
    - "item_at(tin_3, paint_shed)"
    - "item_at(tin_4, paint_shed)"
    - "customer_at(margaret, office)"
    - "customer_at(tom, fuel_dock)"
    - "customer_at(raj, chandlery)"
