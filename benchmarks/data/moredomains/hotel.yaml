# A room-service and concierge robot in a small hotel: it rides between the lobby, the kitchen
# pass, the laundry, the luggage room, the storeroom and the guest rooms on floors 2 to 4,
# carries luggage, towels, orders and minibar kits, hands things to guests, restocks minibars,
# takes do-not-disturb signs off doors, works the lights and curtains of a room from the panel
# by the door, sets room temperatures, books wake-up calls and phones guests with a message.
name: hotel
description: A hotel room-service and concierge robot that moves between the lobby, the kitchen pass, the laundry, the luggage room, the storeroom and the guest rooms, carries luggage, towels, orders and minibar kits, hands items to guests, restocks minibars, changes towels, removes do-not-disturb signs, works room lights and curtains, sets room temperatures, schedules wake-up calls and phones guests.

types:
  place: {description: somewhere in the hotel the robot can go}
  service_area: {parent: place, description: "a staff area: lobby, kitchen pass, laundry, luggage room, storeroom"}
  guest_room: {parent: place, description: a numbered guest room}
  suite: {parent: guest_room, description: a larger guest room with a living area}
  floor: {description: a floor of the hotel}
  item: {description: something the robot can carry}
  luggage: {parent: item, description: a guest's suitcase or bag}
  linen: {parent: item, description: towels or a bathrobe from the laundry}
  meal_order: {parent: item, description: a room-service order on a tray}
  minibar_kit: {parent: item, description: a box of drinks and snacks for refilling a minibar}
  guest: {description: a person staying at the hotel}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  item_at: {args: [item, place], description: the item is at the place}
  carrying: {args: [item], description: the robot carries the item}
  guest_in: {args: [guest, place], description: the guest is at the place}
  has: {args: [guest, item], description: the guest has been handed the item}
  on_floor: {args: [guest_room, floor], description: the room is on the floor}
  ordered_by: {args: [meal_order, guest], description: the guest placed the order}
  minibar_stocked: {args: [guest_room], description: the minibar of the room has been restocked}
  dnd: {args: [guest_room], description: a do-not-disturb sign hangs on the door of the room}
  fresh_towels: {args: [guest_room], description: the room has had its towels changed}
  lights_on: {args: [guest_room], description: the lights of the room are on}
  light_scene: {args: [guest_room, text], description: the lights of the room are set to the scene}
  curtains_open: {args: [guest_room], description: the curtains of the room are open}
  wake_up_call: {args: [guest_room, int, int], description: "a wake-up call is booked for the room at hour, minute"}
  temperature: {args: [guest_room, float], description: the thermostat of the room is set to that many degrees Celsius}
  told: {args: [guest, text], description: the robot has phoned the guest with the message}

capabilities:
  - name: go_to
    description: Moves to a place, taking the lift between floors when needed.
    parameters:
      destination: place
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    tags: [locomotion]
    invoke: {ros_action: hotel/go_to}
    phrases: ["go to {destination}", "head to {destination}", "ride up to {destination}"]

  - name: pick_up
    description: Loads an item at the robot's place into its storage bin.
    parameters:
      item: item
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_at(item, at)"]
    effects: [carrying(item), "not item_at(item, at)"]
    tags: [delivery]
    invoke: {ros_action: hotel/pick_up}
    phrases: ["pick up the {item}", "collect the {item}", "fetch the {item}"]

  - name: drop_off
    description: Leaves a carried item at the robot's place.
    parameters:
      item: item
      at: {type: place, planning_only: true}
    preconditions: [carrying(item), robot_at(at)]
    effects: ["item_at(item, at)", not carrying(item)]
    tags: [delivery]
    invoke: {ros_action: hotel/drop_off}
    phrases: ["drop off the {item}", "leave the {item}", "put down the {item}"]

  - name: hand_over
    description: Hands a carried item to a guest at the robot's place.
    parameters:
      item: item
      guest: guest
      at: {type: place, planning_only: true}
    preconditions: [carrying(item), robot_at(at), "guest_in(guest, at)"]
    effects: ["has(guest, item)", not carrying(item)]
    tags: [delivery, service]
    invoke: {ros_action: hotel/hand_over}
    phrases: ["give the {item} to {guest}", "hand {guest} the {item}", "deliver the {item} to {guest}"]

  - name: restock_minibar
    description: Refills the minibar of the guest room the robot is in from a carried minibar kit, which is used up.
    parameters:
      room: guest_room
      kit: minibar_kit
    preconditions: [robot_at(room), carrying(kit)]
    effects: [minibar_stocked(room), not carrying(kit)]
    tags: [housekeeping]
    invoke: {ros_action: hotel/restock_minibar}

  - name: remove_dnd_sign
    description: Takes the do-not-disturb sign off the door of the room the robot is at.
    parameters:
      room: guest_room
    preconditions: [robot_at(room), dnd(room)]
    effects: [not dnd(room)]
    tags: [housekeeping]
    invoke: {ros_action: hotel/remove_dnd_sign}
    phrases: ["remove the do not disturb sign from {room}", "take down the do not disturb sign on {room}"]

  - name: refresh_towels
    description: Replaces the towels of a guest room with carried fresh linen; not while a do-not-disturb sign hangs on the door.
    parameters:
      room: guest_room
      towels: linen
    preconditions: [robot_at(room), carrying(towels), not dnd(room)]
    effects: [fresh_towels(room), "item_at(towels, room)", not carrying(towels)]
    tags: [housekeeping]
    invoke: {ros_action: hotel/refresh_towels}
    phrases: ["change the towels in {room}", "put fresh {towels} in {room}"]

  - name: set_lights
    description: Switches on the lights of the room the robot is in, with a lighting scene.
    parameters:
      room: guest_room
      scene: {type: text, choices: [bright, reading, dim, night], description: the lighting scene}
    preconditions: [robot_at(room)]
    effects: [lights_on(room), "light_scene(room, scene)"]
    tags: [room_control]
    invoke: {ros_service: hotel/set_lights}
    phrases: ["set the lights in {room} to {scene}", "switch the lights in {room} to {scene}"]

  - name: turn_off_lights
    description: Switches off the lights of the room the robot is in.
    parameters:
      room: guest_room
    preconditions: [robot_at(room), lights_on(room)]
    effects: [not lights_on(room)]
    tags: [room_control]
    invoke: {ros_service: hotel/turn_off_lights}
    phrases: ["turn off the lights in {room}", "switch off the lights in {room}"]

  - name: open_curtains
    description: Opens the curtains of the room the robot is in.
    parameters:
      room: guest_room
    preconditions: [robot_at(room), not curtains_open(room)]
    effects: [curtains_open(room)]
    tags: [room_control]
    invoke: {ros_service: hotel/open_curtains}

  - name: close_curtains
    description: Closes the curtains of the room the robot is in.
    parameters:
      room: guest_room
    preconditions: [robot_at(room), curtains_open(room)]
    effects: [not curtains_open(room)]
    tags: [room_control]
    invoke: {ros_service: hotel/close_curtains}
    phrases: ["close the curtains in {room}", "draw the curtains in {room}"]

  - name: schedule_wake_up_call
    description: Books a wake-up call for a guest room at an hour and minute of the 24-hour clock.
    parameters:
      room: guest_room
      hour: {type: int, min: 0, max: 23, description: hour of the day on the 24-hour clock}
      minute: {type: int, min: 0, max: 59, default: 0, description: minutes past the hour}
    effects: ["wake_up_call(room, hour, minute)"]
    tags: [concierge]
    invoke: {ros_service: hotel/schedule_wake_up_call}

  - name: set_temperature
    description: Sets the thermostat of a guest room through the building system.
    parameters:
      room: guest_room
      celsius: {type: float, min: 16, max: 28, description: target temperature in degrees Celsius}
    effects: ["temperature(room, celsius)"]
    tags: [room_control]
    invoke: {ros_service: hotel/set_temperature}
    phrases: ["set the temperature in {room} to {celsius} degrees", "set {room} to {celsius} degrees"]

  - name: call_guest
    description: Phones a guest's room and speaks a message.
    parameters:
      guest: guest
      message: {type: text, description: what to tell the guest}
    effects: ["told(guest, message)"]
    tags: [concierge]
    invoke: {ros_service: hotel/call_guest}
    phrases: ["call {guest} and say {message}", "tell {guest} {message}"]

world:
  objects:
    lobby: {type: service_area, aliases: [front desk, reception]}
    kitchen_pass: {type: service_area, aliases: [kitchen, pass, kitchen pass]}
    laundry: {type: service_area, aliases: [linen room]}
    luggage_room: {type: service_area, aliases: [luggage room, left luggage]}
    storeroom: {type: service_area, aliases: [store room, supply room]}
    floor_2: {type: floor, aliases: [second floor]}
    floor_3: {type: floor, aliases: [third floor]}
    floor_4: {type: floor, aliases: [fourth floor, top floor]}
    room_204: {type: guest_room, attributes: {view: garden, beds: double}}
    room_205: {type: guest_room, attributes: {view: garden, beds: twin}}
    room_305: {type: guest_room, attributes: {view: street, beds: double}}
    room_312: {type: guest_room, attributes: {view: street, beds: single}}
    suite_401: {type: suite, aliases: [suite, penthouse], attributes: {view: sea}}
    mrs_kim: {type: guest, aliases: [Mrs. Kim, Kim]}
    mr_okafor: {type: guest, aliases: [Mr. Okafor, Okafor]}
    dr_silva: {type: guest, aliases: [Dr. Silva, Silva]}
    ms_novak: {type: guest, aliases: [Ms. Novak, Novak]}
    suitcase_1: {type: luggage, aliases: [suitcase, luggage], attributes: {colour: black, size: large, owner: ms_novak}}
    suitcase_2: {type: luggage, aliases: [suitcase, luggage], attributes: {colour: red, size: small, owner: mr_okafor}}
    golf_bag: {type: luggage, aliases: [golf clubs, luggage], attributes: {colour: green, owner: dr_silva}}
    towel_set_1: {type: linen, aliases: [towels, bath towels], attributes: {size: large}}
    towel_set_2: {type: linen, aliases: [towels, hand towels], attributes: {size: small}}
    bathrobe: {type: linen, aliases: [robe, dressing gown], attributes: {colour: white}}
    order_12: {type: meal_order, aliases: [order, breakfast], attributes: {dish: pancakes}}
    order_15: {type: meal_order, aliases: [order, club sandwich, sandwich], attributes: {dish: club sandwich}}
    minibar_kit_1: {type: minibar_kit, aliases: [minibar kit, kit]}
    minibar_kit_2: {type: minibar_kit, aliases: [minibar kit, kit]}
  facts:
    - robot_at(lobby)
    - "on_floor(room_204, floor_2)"
    - "on_floor(room_205, floor_2)"
    - "on_floor(room_305, floor_3)"
    - "on_floor(room_312, floor_3)"
    - "on_floor(suite_401, floor_4)"
    - "guest_in(mrs_kim, room_204)"
    - "guest_in(mr_okafor, room_305)"
    - "guest_in(dr_silva, suite_401)"
    - "guest_in(ms_novak, lobby)"
    - "item_at(suitcase_1, luggage_room)"
    - "item_at(suitcase_2, lobby)"
    - "item_at(golf_bag, luggage_room)"
    - "item_at(towel_set_1, laundry)"
    - "item_at(towel_set_2, laundry)"
    - "item_at(bathrobe, laundry)"
    - "item_at(order_12, kitchen_pass)"
    - "item_at(order_15, kitchen_pass)"
    - "item_at(minibar_kit_1, storeroom)"
    - "item_at(minibar_kit_2, storeroom)"
    - "ordered_by(order_12, mrs_kim)"
    - "ordered_by(order_15, mr_okafor)"
    - dnd(room_305)
    - lights_on(room_305)
    - lights_on(room_312)
    - lights_on(suite_401)
    - curtains_open(room_205)
    - curtains_open(room_312)
    - curtains_open(suite_401)
