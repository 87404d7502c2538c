# A care-home assistant robot: it drives between the residents' rooms, the lounge, the dining
# room and the service areas, carries walking frames and medication cups, gives residents
# their medication, makes and serves drinks, works the televisions, lights and blinds, resets
# call bells and sets reminders.
name: carehome
description: A care-home assistant robot that brings residents their walking frames and medication, makes and serves tea, coffee or water, switches televisions, lights and blinds, resets call bells and sets reminders.

types:
  place: {description: somewhere in the home the robot can drive to}
  room: {parent: place, description: a room with lights and blinds}
  bedroom: {parent: room, description: a resident's own room}
  common_room: {parent: room, description: "the lounge or the dining room"}
  service_area: {parent: place, description: "the kitchen, the nurses' station or the storeroom"}
  resident: {description: a person living in the home}
  item: {description: something the robot can carry}
  walking_frame: {parent: item, description: a walking frame}
  med_cup: {parent: item, description: a cup with one resident's medication}
  tv: {description: a television}
  call_bell: {description: a call bell by a resident's bed}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  resident_in: {args: [resident, place], description: the resident is in the place}
  item_at: {args: [item, place], description: the item is at the place}
  holding: {args: [item], description: the robot holds the item}
  has: {args: [resident, item], description: the item has been handed to the resident}
  belongs_to: {args: [item, resident], description: the item belongs to the resident}
  medicated: {args: [resident], description: the resident has taken their medication}
  drink_ready: {args: [text, int], description: "the robot carries a drink of that kind with that many sugars"}
  served: {args: [resident, text, int], description: "the resident has been served the drink with that many sugars"}
  tv_in: {args: [tv, room], description: the television is in the room}
  tv_on: {args: [tv], description: the television is on}
  tv_channel: {args: [tv, int], description: the television shows that channel}
  lights_set: {args: [room, text], description: "the lights of the room have been switched on or off"}
  blinds_open: {args: [room], description: the blinds of the room are open}
  bell_in: {args: [call_bell, room], description: the call bell is in the room}
  bell_ringing: {args: [call_bell], description: the call bell is ringing}
  reminder_set: {args: [resident, text, int], description: "a reminder with the message is set for the resident at the hour"}

constants:
  kitchen: service_area

capabilities:
  - name: go_to
    description: Drives to a room or service area.
    parameters:
      destination: place
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    tags: [locomotion]
    invoke: {ros_action: carehome/go_to}
    phrases: ["go to {destination}", "drive to {destination}"]

  - name: pick_up
    description: Picks up an item at the robot's place.
    parameters:
      item: item
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_at(item, at)"]
    effects: [holding(item), "not item_at(item, at)"]
    tags: [manipulation]
    invoke: {ros_action: carehome/pick_up}
    phrases: ["pick up {item}", "fetch {item}"]

  - name: hand_over
    description: Hands a held item to a resident in the robot's room.
    parameters:
      item: item
      resident: resident
      at: {type: place, planning_only: true}
    preconditions: [holding(item), robot_at(at), "resident_in(resident, at)"]
    effects: ["has(resident, item)", not holding(item)]
    tags: [manipulation]
    invoke: {ros_action: carehome/hand_over}
    phrases: ["give {item} to {resident}", "hand {item} to {resident}", "bring {resident} {item}"]

  - name: put_down
    description: Sets a held item down at the robot's place.
    parameters:
      item: item
      location: place
    preconditions: [holding(item), robot_at(location)]
    effects: ["item_at(item, location)", not holding(item)]
    tags: [manipulation]
    invoke: {ros_action: carehome/put_down}

  - name: give_medication
    description: Gives a resident in the robot's room the medication cup that belongs to them and watches them take it.
    parameters:
      cup: med_cup
      resident: resident
      at: {type: place, planning_only: true}
    preconditions: [holding(cup), robot_at(at), "resident_in(resident, at)", "belongs_to(cup, resident)"]
    effects: [medicated(resident), not holding(cup)]
    tags: [care]
    invoke: {ros_action: carehome/give_medication}
    phrases: ["give {resident} their medication", "give {resident} {cup}"]

  - name: make_drink
    description: Makes a drink in the kitchen and puts it on the robot's tray.
    parameters:
      drink: {type: text, choices: [tea, coffee, water]}
      sugars: {type: int, min: 0, max: 3, default: 0, description: teaspoons of sugar}
    preconditions: [robot_at(kitchen)]
    effects: ["drink_ready(drink, sugars)"]
    tags: [kitchen]
    invoke: {ros_action: carehome/make_drink}
    phrases: ["make a {drink} with {sugars} sugars", "make a {drink}"]

  - name: serve_drink
    description: Serves a drink made earlier to a resident in the robot's room.
    parameters:
      resident: resident
      drink: {type: text, choices: [tea, coffee, water]}
      sugars: {type: int, min: 0, max: 3, description: teaspoons of sugar}
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "resident_in(resident, at)", "drink_ready(drink, sugars)"]
    effects: ["served(resident, drink, sugars)", "not drink_ready(drink, sugars)"]
    tags: [kitchen]
    invoke: {ros_action: carehome/serve_drink}

  - name: switch_on_tv
    description: Switches on a television in the robot's room.
    parameters:
      tv: tv
      at: {type: room, planning_only: true}
    preconditions: [robot_at(at), "tv_in(tv, at)", not tv_on(tv)]
    effects: [tv_on(tv)]
    tags: [entertainment]
    invoke: {ros_service: carehome/switch_on_tv}
    phrases: ["switch on {tv}", "turn on {tv}"]

  - name: set_channel
    description: Sets a television that is on to a channel number.
    parameters:
      tv: tv
      channel: {type: int, min: 1, max: 99, description: channel number}
      at: {type: room, planning_only: true}
    preconditions: [robot_at(at), "tv_in(tv, at)", tv_on(tv)]
    effects: ["tv_channel(tv, channel)"]
    tags: [entertainment]
    invoke: {ros_service: carehome/set_channel}

  - name: switch_lights
    description: Switches the lights of the room the robot is in on or off.
    parameters:
      room: room
      state: {type: text, choices: ["on", "off"]}
    preconditions: [robot_at(room)]
    effects: ["lights_set(room, state)"]
    tags: [comfort]
    invoke: {ros_service: carehome/switch_lights}
    phrases: ["switch the lights {state} in {room}", "turn the lights {state} in {room}"]

  - name: open_blinds
    description: Opens the blinds of the room the robot is in.
    parameters:
      room: room
    preconditions: [robot_at(room), not blinds_open(room)]
    effects: [blinds_open(room)]
    tags: [comfort]
    invoke: {ros_service: carehome/open_blinds}
    phrases: ["open the blinds in {room}", "raise the blinds in {room}"]

  - name: close_blinds
    description: Closes the blinds of the room the robot is in.
    parameters:
      room: room
    preconditions: [robot_at(room), blinds_open(room)]
    effects: [not blinds_open(room)]
    tags: [comfort]
    invoke: {ros_service: carehome/close_blinds}
    phrases: ["close the blinds in {room}", "lower the blinds in {room}"]

  - name: reset_call_bell
    description: Resets a ringing call bell in the robot's room.
    parameters:
      bell: call_bell
      at: {type: room, planning_only: true}
    preconditions: [robot_at(at), "bell_in(bell, at)", bell_ringing(bell)]
    effects: [not bell_ringing(bell)]
    tags: [care]
    invoke: {ros_service: carehome/reset_call_bell}
    phrases: ["reset {bell}", "answer {bell}"]

  - name: set_reminder
    description: Sets a spoken reminder for a resident at an hour of the day.
    parameters:
      resident: resident
      message: {type: text, description: what to remind them of}
      hour: {type: int, min: 0, max: 23, description: "hour of the day, 24-hour clock"}
    effects: ["reminder_set(resident, message, hour)"]
    tags: [speech]
    invoke: {ros_service: carehome/set_reminder}
    phrases: ["remind {resident} at {hour} to {message}", "set a reminder for {resident} at {hour}: {message}"]

world:
  objects:
    lounge: {type: common_room, aliases: [sitting room, day room]}
    dining_room: {type: common_room, aliases: [dining hall, canteen]}
    kitchen: {type: service_area, aliases: [kitchenette]}
    nurses_station: {type: service_area, aliases: [nurse station, nurses station, medication room]}
    storeroom: {type: service_area, aliases: [store room, cupboard]}
    room_3: {type: bedroom, aliases: [bedroom], attributes: {occupant: ward}}
    room_5: {type: bedroom, aliases: [bedroom], attributes: {occupant: okoro}}
    room_7: {type: bedroom, aliases: [bedroom], attributes: {occupant: hughes}}
    room_8: {type: bedroom, aliases: [bedroom], attributes: {occupant: the browns}}
    ward: {type: resident, aliases: [edith ward, edith], attributes: {title: mrs}}
    okoro: {type: resident, aliases: [samuel okoro, samuel], attributes: {title: mr}}
    hughes: {type: resident, aliases: [david hughes, david], attributes: {title: mr}}
    brown_a: {type: resident, aliases: [mrs. brown, alice brown, alice], attributes: {title: mrs}}
    brown_g: {type: resident, aliases: [mr. brown, george brown, george], attributes: {title: mr}}
    frame_1: {type: walking_frame, aliases: [walking frame, frame, walker, zimmer frame], attributes: {owner: ward, colour: blue}}
    frame_2: {type: walking_frame, aliases: [walking frame, frame, walker, zimmer frame], attributes: {owner: okoro, colour: red}}
    frame_3: {type: walking_frame, aliases: [walking frame, frame, walker, zimmer frame, spare frame], attributes: {colour: grey, status: spare}}
    med_cup_1: {type: med_cup, aliases: [medication cup, med cup, pill cup, medication], attributes: {owner: ward}}
    med_cup_2: {type: med_cup, aliases: [medication cup, med cup, pill cup, medication], attributes: {owner: okoro}}
    med_cup_3: {type: med_cup, aliases: [medication cup, med cup, pill cup, medication], attributes: {owner: hughes}}
    med_cup_4: {type: med_cup, aliases: [medication cup, med cup, pill cup, medication], attributes: {owner: brown_a}}
    tv_1: {type: tv, aliases: [tv, television], attributes: {size: large}}
    tv_3: {type: tv, aliases: [tv, television], attributes: {owner: ward, size: small}}
    bell_3: {type: call_bell, aliases: [call bell, bell, buzzer]}
    bell_5: {type: call_bell, aliases: [call bell, bell, buzzer]}
    bell_7: {type: call_bell, aliases: [call bell, bell, buzzer]}
  facts:
    - robot_at(nurses_station)
    - "resident_in(ward, room_3)"
    - "resident_in(okoro, lounge)"
    - "resident_in(hughes, room_7)"
    - "resident_in(brown_a, room_8)"
    - "resident_in(brown_g, room_8)"
    - "item_at(frame_1, dining_room)"
    - "item_at(frame_2, lounge)"
    - "item_at(frame_3, storeroom)"
    - "item_at(med_cup_1, nurses_station)"
    - "item_at(med_cup_2, nurses_station)"
    - "item_at(med_cup_3, nurses_station)"
    - "item_at(med_cup_4, nurses_station)"
    - "belongs_to(frame_1, ward)"
    - "belongs_to(frame_2, okoro)"
    - "belongs_to(med_cup_1, ward)"
    - "belongs_to(med_cup_2, okoro)"
    - "belongs_to(med_cup_3, hughes)"
    - "belongs_to(med_cup_4, brown_a)"
    - "tv_in(tv_1, lounge)"
    - "tv_in(tv_3, room_3)"
    - "bell_in(bell_3, room_3)"
    - "bell_in(bell_5, room_5)"
    - "bell_in(bell_7, room_7)"
    - bell_ringing(bell_5)
    - bell_ringing(bell_7)
    - blinds_open(lounge)
    - blinds_open(dining_room)
    - blinds_open(room_3)
