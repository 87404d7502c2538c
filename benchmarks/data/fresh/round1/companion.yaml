# A home companion robot for an older person who lives alone (Margaret, 84).
# A small wheeled robot with one folding arm and a gripper, a screen on its chest and a head
# with a camera that tilts. It drives between the rooms of her flat, fetches and carries small
# things, reminds her about her medicine, phones and messages her family and her doctor, sends
# photos and voice notes, and sets the thermostat.
name: companion
description: A home companion robot that drives between the rooms of a flat, fetches small things with its folding arm, reminds the resident about her medicine, makes calls, sends messages, photos and voice notes, and has a screen and a tilting head.

types:
  room: {description: a room of the flat}
  item: {description: a small thing the robot can carry in its gripper}
  person: {description: someone the robot deals with}
  resident: {parent: person, description: the person who lives in the flat}
  contact: {parent: person, description: a relative or friend or doctor the robot can phone or message}
  medicine: {description: a medicine the resident takes}

predicates:
  robot_at: {args: [room], description: the robot is in the room}
  item_at: {args: [item, room], description: the item is in the room}
  resident_in: {args: [resident, room], description: the resident is in the room}
  holding: {args: [item], description: the robot holds the item in its gripper}
  gripper_empty: {description: the robot's gripper holds nothing}
  arm_folded: {description: the robot's arm is folded against its body (it must be folded to drive)}
  has_item: {args: [resident, item], description: the item has been handed to the resident}
  reminded: {args: [medicine], description: the resident has been reminded to take the medicine}
  called: {args: [contact], description: the robot has phoned the contact for the resident}
  message_sent: {args: [contact, text], description: a text message with these words has been sent to the contact}
  said: {args: [text], description: the robot has said the words aloud}
  screen_on: {description: the robot's screen is switched on}
  head_lowered: {description: the robot's head is tilted down towards the floor}
  photo_taken: {args: [room], description: the robot has taken a photo of the room}
  photo_sent: {args: [room, contact], description: the photo of the room has been sent to the contact}
  voice_note_sent: {args: [contact], description: a voice note recorded from the resident has been sent to the contact}
  heating_set: {args: [float], description: the thermostat is set to this temperature in degrees Celsius}

capabilities:
  - name: go_to
    description: Drives the robot to a room of the flat. The arm must be folded while driving.
    parameters:
      room: room
      speed: {type: float, min: 0.1, max: 0.8, default: 0.4, description: metres per second}
      from: {type: room, planning_only: true, description: the room the robot leaves}
    preconditions: [robot_at(from), arm_folded, from != room]
    effects: [robot_at(room), not robot_at(from)]
    cost: 2
    tags: [locomotion]
    invoke: {ros_action: companion/navigate}
    phrases: ["go to the {room}", "drive to the {room}", "come to the {room}"]

  - name: fold_arm
    description: Folds the robot's arm against its body so that it can drive safely.
    effects: [arm_folded]
    tags: [manipulation]
    invoke: {ros_action: companion/fold_arm}
    phrases: ["fold your arm", "tuck your arm in"]

  - name: unfold_arm
    description: Unfolds the robot's arm so that it can pick up or hand over things.
    effects: [not arm_folded]
    tags: [manipulation]
    invoke: {ros_action: companion/unfold_arm}
    phrases: ["unfold your arm", "extend your arm"]

  - name: pick_up
    description: Picks up a small item in the robot's room with the gripper. The arm must be unfolded and the gripper empty.
    parameters:
      item: item
      room: {type: room, planning_only: true, description: where the item and the robot are}
    preconditions: [robot_at(room), "item_at(item, room)", gripper_empty, not arm_folded]
    effects: [holding(item), not gripper_empty, "not item_at(item, room)"]
    tags: [manipulation]
    invoke: {ros_action: companion/pick}
    phrases: ["pick up the {item}", "grab the {item}"]

  - name: put_down
    description: Puts the held item down in the room the robot is in.
    parameters:
      item: item
      room: {type: room, description: the room the robot is in}
    preconditions: [holding(item), robot_at(room), not arm_folded]
    effects: ["item_at(item, room)", gripper_empty, not holding(item)]
    tags: [manipulation]
    invoke: {ros_action: companion/place}
    phrases: ["put down the {item}", "put the {item} down", "leave the {item} in the {room}"]

  - name: hand_over
    description: Hands the held item to the resident, who must be in the same room.
    parameters:
      item: item
      person: resident
      room: {type: room, planning_only: true}
    preconditions: [holding(item), robot_at(room), "resident_in(person, room)", not arm_folded]
    effects: ["has_item(person, item)", gripper_empty, not holding(item)]
    tags: [manipulation, care]
    invoke: {ros_action: companion/hand_over}
    phrases: ["give the {item} to {person}", "hand {person} the {item}", "bring {person} the {item}"]

  - name: remind_medicine
    description: Reminds the resident face to face to take a medicine and shows its picture.
    parameters:
      medicine: medicine
      person: resident
      room: {type: room, planning_only: true}
    preconditions: [robot_at(room), "resident_in(person, room)"]
    effects: [reminded(medicine)]
    tags: [care]
    invoke: {ros_service: companion/remind}
    phrases: ["remind {person} to take the {medicine}", "remind {person} about the {medicine}"]

  - name: call_contact
    description: Phones a contact for the resident through the robot's screen and speaker. The robot must be with the resident and its screen on.
    parameters:
      contact: contact
      mode: {type: text, choices: [voice, video], default: voice, description: a voice call or a video call}
      person: {type: resident, planning_only: true}
      room: {type: room, planning_only: true}
    preconditions: [screen_on, robot_at(room), "resident_in(person, room)"]
    effects: [called(contact)]
    tags: [communication]
    invoke: {ros_action: companion/call}
    phrases: ["call {contact}", "phone {contact}", "video call {contact}"]

  - name: send_message
    description: Sends a text message to a contact.
    parameters:
      contact: contact
      text: {type: text, description: the words of the message}
    effects: ["message_sent(contact, text)"]
    tags: [communication]
    invoke: {ros_service: companion/send_sms}
    phrases: ["send a message to {contact} saying {text}", "text {contact} {text}"]

  - name: say
    description: Says the words aloud through the robot's speaker.
    parameters:
      text: {type: text, description: the words to say}
    effects: [said(text)]
    tags: [speech]
    invoke: {ros_service: companion/tts}
    phrases: ["say {text}", "announce {text}"]

  - name: turn_on_screen
    description: Switches the robot's screen on.
    effects: [screen_on]
    tags: [display]
    invoke: {ros_service: companion/screen_on}
    phrases: ["turn on your screen", "switch the screen on"]

  - name: turn_off_screen
    description: Switches the robot's screen off.
    effects: [not screen_on]
    tags: [display]
    invoke: {ros_service: companion/screen_off}
    phrases: ["turn off your screen", "switch the screen off"]

  - name: lower_head
    description: Tilts the robot's head down towards the floor.
    effects: [head_lowered]
    tags: [head]
    invoke: {ros_action: companion/head_tilt_down}
    phrases: ["lower your head", "look down"]

  - name: raise_head
    description: Raises the robot's head back to level.
    effects: [not head_lowered]
    tags: [head]
    invoke: {ros_action: companion/head_level}
    phrases: ["raise your head", "look up"]

  - name: take_photo
    description: Takes a photo of the room the robot is in with the camera in its head.
    parameters:
      room: room
    preconditions: [robot_at(room)]
    effects: [photo_taken(room)]
    tags: [camera]
    invoke: {ros_service: companion/take_photo}
    phrases: ["take a photo of the {room}", "take a picture of the {room}"]

  - name: send_photo
    description: Sends the photo of a room to a contact.
    parameters:
      room: room
      contact: contact
    preconditions: [photo_taken(room)]
    effects: ["photo_sent(room, contact)"]
    tags: [camera, communication]
    invoke: {ros_service: companion/send_photo}
    phrases: ["send the photo of the {room} to {contact}", "send {contact} the photo of the {room}"]

  - name: record_voice_note
    description: Records a spoken message from the resident and sends it to a contact as a voice note. The robot must be with the resident.
    parameters:
      contact: contact
      person: {type: resident, planning_only: true}
      room: {type: room, planning_only: true}
    preconditions: [robot_at(room), "resident_in(person, room)"]
    effects: [voice_note_sent(contact)]
    tags: [communication]
    invoke: {ros_action: companion/voice_note}
    phrases: ["record a voice note for {contact}", "send {contact} a voice message"]

  - name: set_heating
    description: Sets the flat's thermostat to a temperature.
    parameters:
      temperature: {type: float, min: 15, max: 26, description: degrees Celsius}
    effects: [heating_set(temperature)]
    tags: [home]
    invoke: {ros_service: companion/thermostat}
    phrases: ["set the heating to {temperature}", "set the thermostat to {temperature} degrees"]

world:
  objects:
    hallway: {type: room, aliases: [hall]}
    kitchen: {type: room}
    living_room: {type: room, aliases: [lounge, sitting room]}
    bedroom: {type: room}
    bathroom: {type: room}
    margaret: {type: resident, aliases: [me, mum], description: the resident of the flat}
    sarah: {type: contact, aliases: [daughter], attributes: {relation: daughter}}
    tom_ellis: {type: contact, aliases: [tom, son], attributes: {relation: son}}
    tom_baker: {type: contact, aliases: [tom], attributes: {relation: neighbour}}
    dr_okafor: {type: contact, aliases: [doctor, GP], attributes: {relation: doctor}}
    amlodipine: {type: medicine, aliases: [blood pressure tablets], attributes: {kind: tablet, owner: margaret}}
    metformin: {type: medicine, aliases: [diabetes tablets], attributes: {kind: tablet, owner: margaret}}
    eye_drops: {type: medicine, aliases: [drops], attributes: {kind: drops, owner: margaret}}
    vitamin_d: {type: medicine, aliases: [vitamins], attributes: {kind: capsule, owner: margaret}}
    reading_glasses: {type: item, aliases: [glasses, specs], attributes: {colour: red, owner: margaret}}
    distance_glasses: {type: item, aliases: [glasses], attributes: {colour: brown, owner: margaret}}
    tv_remote: {type: item, aliases: [remote, remote control]}
    phone: {type: item, aliases: [mobile, mobile phone], attributes: {colour: black, owner: margaret}}
    blue_mug: {type: item, aliases: [mug], attributes: {colour: blue}}
    yellow_mug: {type: item, aliases: [mug], attributes: {colour: yellow}}
    house_keys: {type: item, aliases: [keys], attributes: {owner: margaret}}
    pill_organiser: {type: item, aliases: [pill box, pillbox], attributes: {owner: margaret}}
    library_book: {type: item, aliases: [book]}
    tissues: {type: item, aliases: [box of tissues, tissue box]}
    newspaper: {type: item, aliases: [paper]}
    small_torch: {type: item, aliases: [torch, flashlight], attributes: {size: small, colour: black}}
    large_torch: {type: item, aliases: [torch, flashlight], attributes: {size: large, colour: yellow}}
  facts:
    - robot_at(hallway)
    - arm_folded
    - gripper_empty
    - "resident_in(margaret, living_room)"
    - "item_at(reading_glasses, bedroom)"
    - "item_at(distance_glasses, kitchen)"
    - "item_at(tv_remote, bedroom)"
    - "item_at(phone, kitchen)"
    - "item_at(blue_mug, kitchen)"
    - "item_at(yellow_mug, living_room)"
    - "item_at(house_keys, hallway)"
    - "item_at(pill_organiser, bathroom)"
    - "item_at(library_book, bedroom)"
    - "item_at(tissues, bedroom)"
    - "item_at(newspaper, hallway)"
    - "item_at(small_torch, hallway)"
    - "item_at(large_torch, kitchen)"
