# An airport baggage and assistance robot: it drives between two terminals, their gates,
# check-in desks and service offices, tows luggage carts, loads, unloads and weighs bags,
# registers lost bags, fetches wheelchairs for passengers, escorts passengers, makes
# announcements and opens and closes the boarding doors.
name: airport
description: An airport robot that tows luggage carts, moves and weighs bags, registers lost luggage, brings wheelchairs to passengers, escorts passengers, makes announcements and opens and closes boarding doors.

types:
  place: {description: somewhere in the airport the robot can drive to}
  terminal: {parent: place, description: the main hall of a terminal}
  gate: {parent: place, description: a departure gate with a boarding door}
  counter: {parent: place, description: a staffed counter}
  checkin_desk: {parent: counter, description: a check-in desk with a luggage scale}
  service_office: {parent: counter, description: "the lost-luggage office or the information desk"}
  luggage: {description: a piece of luggage with a tag}
  suitcase: {parent: luggage}
  backpack: {parent: luggage}
  holdall: {parent: luggage}
  cart: {description: a luggage cart the robot can tow}
  wheelchair: {description: a wheelchair the robot can push}
  passenger: {description: a traveller}
  boarding_door: {description: the door from a gate to the jet bridge}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  located_in: {args: [place, terminal], description: the place is in the terminal}
  bag_at: {args: [luggage, place], description: the bag stands at the place}
  belongs_to: {args: [luggage, passenger], description: the bag belongs to the passenger}
  cart_at: {args: [cart, place], description: the cart stands at the place}
  towing: {args: [cart], description: the robot is towing the cart}
  hitch_free: {description: the robot is neither towing a cart nor pushing a wheelchair}
  on_cart: {args: [luggage, cart], description: the bag is loaded on the cart}
  weighed: {args: [luggage, float], description: "the bag has been weighed against the limit, in kilograms"}
  registered_lost: {args: [luggage], description: the bag is registered at the lost-luggage office}
  wheelchair_at: {args: [wheelchair, place], description: the wheelchair stands at the place}
  pushing: {args: [wheelchair], description: the robot is pushing the empty wheelchair}
  has_wheelchair: {args: [passenger, wheelchair], description: the passenger has been given the wheelchair}
  passenger_at: {args: [passenger, place], description: the passenger is at the place}
  door_at: {args: [boarding_door, gate], description: the door is at the gate}
  door_open: {args: [boarding_door], description: the boarding door is open}
  announced: {args: [text, text], description: "the message has been announced in the language"}

constants:
  lost_luggage: service_office

capabilities:
  - name: go_to
    description: Drives to a terminal, gate, desk or office.
    parameters:
      destination: place
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    tags: [locomotion]
    invoke: {ros_action: airport/go_to}
    phrases: ["go to {destination}", "drive to {destination}", "head to {destination}"]

  - name: hitch_cart
    description: Hitches a luggage cart at the robot's place to tow it.
    parameters:
      cart: cart
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "cart_at(cart, at)", hitch_free]
    effects: [towing(cart), not hitch_free, "not cart_at(cart, at)"]
    tags: [carts]
    invoke: {ros_action: airport/hitch_cart}
    phrases: ["hitch {cart}", "take {cart}"]

  - name: unhitch_cart
    description: Unhitches the towed cart and leaves it at the robot's place.
    parameters:
      cart: cart
      at: {type: place, planning_only: true}
    preconditions: [towing(cart), robot_at(at)]
    effects: ["cart_at(cart, at)", hitch_free, not towing(cart)]
    tags: [carts]
    invoke: {ros_action: airport/unhitch_cart}

  - name: load_bag
    description: Lifts a bag at the robot's place onto the towed cart.
    parameters:
      bag: luggage
      cart: cart
      at: {type: place, planning_only: true}
    preconditions: [towing(cart), robot_at(at), "bag_at(bag, at)"]
    effects: ["on_cart(bag, cart)", "not bag_at(bag, at)"]
    tags: [baggage]
    invoke: {ros_action: airport/load_bag}
    phrases: ["load {bag} onto {cart}", "put {bag} on {cart}"]

  - name: unload_bag
    description: Lifts a bag off the towed cart and sets it down at the robot's place.
    parameters:
      bag: luggage
      location: place
      cart: {type: cart, planning_only: true}
    preconditions: ["on_cart(bag, cart)", towing(cart), robot_at(location)]
    effects: ["bag_at(bag, location)", "not on_cart(bag, cart)"]
    tags: [baggage]
    invoke: {ros_action: airport/unload_bag}
    phrases: ["unload {bag} at {location}", "drop {bag} off at {location}"]

  - name: weigh_bag
    description: Weighs a bag on the scale of the check-in desk the robot is at and checks it against a weight limit.
    parameters:
      bag: luggage
      limit: {type: float, min: 1, max: 32, default: 23, description: weight limit in kilograms}
      at: {type: checkin_desk, planning_only: true}
    preconditions: [robot_at(at), "bag_at(bag, at)"]
    effects: ["weighed(bag, limit)"]
    tags: [baggage]
    invoke: {ros_service: airport/weigh_bag}
    phrases: ["weigh {bag} with a limit of {limit} kg", "weigh {bag}"]

  - name: register_lost_bag
    description: Registers a bag standing at the lost-luggage office as lost property.
    parameters:
      bag: luggage
    preconditions: [robot_at(lost_luggage), "bag_at(bag, lost_luggage)"]
    effects: [registered_lost(bag)]
    tags: [baggage]
    invoke: {ros_service: airport/register_lost_bag}

  - name: fetch_wheelchair
    description: Takes an empty wheelchair at the robot's place to push it.
    parameters:
      wheelchair: wheelchair
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "wheelchair_at(wheelchair, at)", hitch_free]
    effects: [pushing(wheelchair), not hitch_free, "not wheelchair_at(wheelchair, at)"]
    tags: [assistance]
    invoke: {ros_action: airport/fetch_wheelchair}
    phrases: ["fetch {wheelchair}", "get {wheelchair}"]

  - name: deliver_wheelchair
    description: Gives the pushed wheelchair to a passenger at the robot's place.
    parameters:
      wheelchair: wheelchair
      passenger: passenger
      at: {type: place, planning_only: true}
    preconditions: [pushing(wheelchair), robot_at(at), "passenger_at(passenger, at)"]
    effects: ["has_wheelchair(passenger, wheelchair)", hitch_free, not pushing(wheelchair)]
    tags: [assistance]
    invoke: {ros_action: airport/deliver_wheelchair}
    phrases: ["bring {wheelchair} to {passenger}", "give {wheelchair} to {passenger}"]

  - name: escort_passenger
    description: Walks a passenger from the robot's place to a destination; the robot ends there too.
    parameters:
      passenger: passenger
      destination: place
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), "passenger_at(passenger, from)", from != destination]
    effects: ["passenger_at(passenger, destination)", "not passenger_at(passenger, from)", robot_at(destination), not robot_at(from)]
    tags: [assistance, locomotion]
    invoke: {ros_action: airport/escort_passenger}
    phrases: ["escort {passenger} to {destination}", "guide {passenger} to {destination}"]

  - name: announce
    description: Makes an announcement over the public address system.
    parameters:
      message: {type: text, description: the words to announce}
      language: {type: text, choices: [english, spanish, french], default: english}
    effects: ["announced(message, language)"]
    tags: [speech]
    invoke: {ros_service: airport/announce}
    phrases: ["announce {message}", "announce in {language} {message}"]

  - name: open_door
    description: Opens the boarding door of the gate the robot is at.
    parameters:
      door: boarding_door
      at: {type: gate, planning_only: true}
    preconditions: [robot_at(at), "door_at(door, at)", not door_open(door)]
    effects: [door_open(door)]
    tags: [gates]
    invoke: {ros_service: airport/open_door}
    phrases: ["open {door}"]

  - name: close_door
    description: Closes the boarding door of the gate the robot is at.
    parameters:
      door: boarding_door
      at: {type: gate, planning_only: true}
    preconditions: [robot_at(at), "door_at(door, at)", door_open(door)]
    effects: [not door_open(door)]
    tags: [gates]
    invoke: {ros_service: airport/close_door}
    phrases: ["close {door}"]

world:
  objects:
    terminal_1: {type: terminal, aliases: [t1, terminal one]}
    terminal_2: {type: terminal, aliases: [t2, terminal two]}
    gate_12: {type: gate}
    gate_14: {type: gate}
    gate_21: {type: gate}
    desk_3: {type: checkin_desk, aliases: [check-in desk, check-in], attributes: {airline: SkyJet}}
    desk_7: {type: checkin_desk, aliases: [check-in desk, check-in], attributes: {airline: Nordair}}
    lost_luggage: {type: service_office, aliases: [lost luggage office, lost and found, lost property office]}
    info_desk: {type: service_office, aliases: [information desk, help desk, info point]}
    taxi_rank: {type: place, aliases: [taxi stand, taxis]}
    cart_1: {type: cart, aliases: [cart, trolley, luggage cart], attributes: {size: large}}
    cart_2: {type: cart, aliases: [cart, trolley, luggage cart], attributes: {size: small}}
    wheelchair_1: {type: wheelchair, aliases: [wheelchair, chair], attributes: {kind: manual, colour: blue}}
    wheelchair_2: {type: wheelchair, aliases: [wheelchair, chair], attributes: {kind: electric, colour: black}}
    bag_1: {type: suitcase, aliases: [bag, suitcase], attributes: {colour: red, owner: garcia, tag: SJ4821}}
    bag_2: {type: suitcase, aliases: [bag, suitcase], attributes: {colour: blue, owner: chen, tag: NA1193}}
    bag_3: {type: backpack, aliases: [bag, backpack, rucksack], attributes: {colour: black, owner: chen, tag: NA1194}}
    bag_4: {type: suitcase, aliases: [bag, suitcase], attributes: {colour: green, tag: SJ5067, status: unattended}}
    bag_5: {type: holdall, aliases: [bag, duffel bag, holdall], attributes: {colour: grey, tag: SJ7730, status: unattended}}
    garcia: {type: passenger, aliases: [luis garcia], attributes: {airline: SkyJet}}
    chen: {type: passenger, aliases: [mei chen], attributes: {airline: Nordair}}
    okafor: {type: passenger, aliases: [grace okafor], attributes: {needs: wheelchair}}
    door_12: {type: boarding_door, aliases: [boarding door, door, jet bridge door]}
    door_14: {type: boarding_door, aliases: [boarding door, door, jet bridge door]}
    door_21: {type: boarding_door, aliases: [boarding door, door, jet bridge door]}
  facts:
    - robot_at(info_desk)
    - hitch_free
    - "located_in(gate_12, terminal_1)"
    - "located_in(gate_14, terminal_1)"
    - "located_in(desk_3, terminal_1)"
    - "located_in(lost_luggage, terminal_1)"
    - "located_in(taxi_rank, terminal_1)"
    - "located_in(gate_21, terminal_2)"
    - "located_in(desk_7, terminal_2)"
    - "located_in(info_desk, terminal_2)"
    - "cart_at(cart_1, desk_3)"
    - "cart_at(cart_2, gate_21)"
    - "wheelchair_at(wheelchair_1, info_desk)"
    - "wheelchair_at(wheelchair_2, gate_14)"
    - "bag_at(bag_1, desk_3)"
    - "bag_at(bag_2, desk_7)"
    - "bag_at(bag_3, gate_21)"
    - "bag_at(bag_4, gate_12)"
    - "bag_at(bag_5, gate_12)"
    - "belongs_to(bag_1, garcia)"
    - "belongs_to(bag_2, chen)"
    - "belongs_to(bag_3, chen)"
    - "passenger_at(garcia, desk_3)"
    - "passenger_at(chen, desk_7)"
    - "passenger_at(okafor, gate_14)"
    - "door_at(door_12, gate_12)"
    - "door_at(door_14, gate_14)"
    - "door_at(door_21, gate_21)"
    - door_open(door_12)
    - door_open(door_14)
