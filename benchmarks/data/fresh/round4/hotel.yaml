# A hotel room-service robot: a tall cabinet on wheels with a locking lid over two heated and
# cooled compartments, a small arm that presses lift buttons, knocks and rings doorbells, a touch
# screen and a speaker. It rides the lifts between floors, fetches orders from the kitchen, the
# laundry and the front desk, delivers them to guest rooms, collects dirty dishes, keeps a
# do-not-disturb list and charges in its dock.
name: hotel
description: A room-service robot that rides the lifts, carries orders in two heated and cooled compartments under a locking lid, knocks or rings at guest rooms, shows and says messages and charges in its dock.

types:
  place: {description: a place in the hotel the robot can drive to}
  room: {parent: place, description: a guest room}
  service_point: {parent: place, description: "the kitchen, the laundry or the front desk, where orders are picked up"}
  lift_lobby: {parent: place, description: the landing in front of the lifts on one floor}
  dock: {parent: place, description: the robot's charging dock}
  floor: {description: a floor of the hotel}
  item: {description: something the robot carries in a compartment}
  tray: {parent: item, description: a room-service order from the kitchen}
  linen: {parent: item, description: towels or bedding from the laundry}
  parcel: {parent: item, description: a parcel or letter left at the front desk for a guest}
  dishes: {parent: item, description: dirty dishes a guest has left outside the room}
  compartment: {description: one of the two heated and cooled compartments under the lid}
  guest: {description: a guest staying at the hotel}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  robot_on_floor: {args: [floor], description: the robot is on the floor}
  on_floor: {args: [place, floor], description: the place is on the floor}
  item_at: {args: [item, place], description: the item has been left at the place}
  on_board: {args: [item], description: the item is inside the robot}
  in_compartment: {args: [item, compartment], description: the item is in the compartment}
  compartment_empty: {args: [compartment], description: nothing is in the compartment}
  temperature_set: {args: [compartment, float], description: the compartment is held at this temperature in degrees Celsius}
  lid_open: {description: the robot's lid is open}
  lid_locked: {description: the robot's lid is locked}
  arm_folded: {description: the robot's arm is folded against the cabinet}
  charging: {description: the robot is plugged into its dock and charging}
  lift_waiting: {args: [lift_lobby], description: a lift has been called and is waiting at the lobby}
  knocked: {args: [room], description: the robot has knocked on the door of the room}
  bell_rung: {args: [room], description: the robot has rung the doorbell of the room}
  do_not_disturb: {args: [room], description: "the room is on the do-not-disturb list, so the robot may not knock or ring there"}
  staying_in: {args: [guest, room], description: the guest is staying in the room}
  screen_shows: {args: [text], description: the touch screen shows the message}
  said: {args: [text], description: the robot has said the message through its speaker}
  waited: {args: [float], description: the robot has waited that many minutes}

capabilities:
  - name: drive_to
    description: Drives to a place on the floor the robot is on. The arm must be folded and the lid closed.
    parameters:
      destination: place
      speed: {type: float, min: 0.2, max: 1.2, default: 0.8, description: metres per second}
      from: {type: place, planning_only: true}
      floor: {type: floor, planning_only: true}
    preconditions: [robot_at(from), robot_on_floor(floor), "on_floor(destination, floor)", from != destination, arm_folded, not lid_open]
    effects: [robot_at(destination), not robot_at(from), not charging]
    cost: 2
    tags: [locomotion]
    invoke: {ros_action: hotel/drive_to, interface: nav2_msgs/action/NavigateToPose}
    phrases: ["drive to the {destination}", "go to the {destination}"]

  - name: call_lift
    description: Presses the lift button with the arm at the lift lobby and waits for a lift.
    parameters:
      at: {type: lift_lobby, planning_only: true}
    preconditions: [robot_at(at), not lift_waiting(at)]
    effects: [lift_waiting(at), not arm_folded]
    tags: [lift]
    invoke: {ros_action: hotel/call_lift}
    phrases: ["call the lift", "press the lift button"]

  - name: ride_lift
    description: Rides a waiting lift to another floor and gets out at that floor's lift lobby. The lid must be closed.
    parameters:
      floor: floor
      from: {type: lift_lobby, planning_only: true}
      to: {type: lift_lobby, planning_only: true}
      current: {type: floor, planning_only: true}
    preconditions: [robot_at(from), lift_waiting(from), robot_on_floor(current), "on_floor(to, floor)", current != floor, not lid_open]
    effects: [robot_at(to), not robot_at(from), robot_on_floor(floor), not robot_on_floor(current), not lift_waiting(from)]
    cost: 3
    tags: [lift, locomotion]
    invoke: {ros_action: hotel/ride_lift}
    phrases: ["take the lift to {floor}", "ride the lift to {floor}"]

  - name: fold_arm
    description: Folds the arm flat against the cabinet for driving.
    preconditions: [not arm_folded]
    effects: [arm_folded]
    tags: [arm]
    invoke: {ros_action: hotel/fold_arm}
    phrases: ["fold the arm", "stow the arm"]

  - name: open_lid
    description: Releases the lock and opens the lid over the compartments.
    preconditions: [not lid_open]
    effects: [lid_open, not lid_locked]
    tags: [lid]
    invoke: {ros_service: hotel/open_lid}
    phrases: ["open the lid"]

  - name: close_lid
    description: Closes the lid.
    preconditions: [lid_open]
    effects: [not lid_open]
    tags: [lid]
    invoke: {ros_service: hotel/close_lid}
    phrases: ["close the lid"]

  - name: lock_lid
    description: Locks the closed lid so nobody can open it.
    preconditions: [not lid_open, not lid_locked]
    effects: [lid_locked]
    tags: [lid]
    invoke: {ros_service: hotel/lock_lid}
    phrases: ["lock the lid"]

  - name: load_item
    description: Loads an item at the robot's place into an empty compartment. The lid must be open.
    parameters:
      item: item
      compartment: compartment
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_at(item, at)", lid_open, compartment_empty(compartment)]
    effects: [on_board(item), "in_compartment(item, compartment)", not compartment_empty(compartment), "not item_at(item, at)"]
    tags: [cargo]
    invoke: {ros_action: hotel/load}
    phrases: ["load the {item} into the {compartment}", "pick up the {item}", "collect the {item}"]

  - name: unload_item
    description: Hands over or leaves an item from its compartment at the robot's place. The lid must be open.
    parameters:
      item: item
      destination: place
      compartment: {type: compartment, planning_only: true}
    preconditions: ["in_compartment(item, compartment)", robot_at(destination), lid_open]
    effects: ["item_at(item, destination)", compartment_empty(compartment), "not in_compartment(item, compartment)", not on_board(item)]
    tags: [cargo]
    invoke: {ros_action: hotel/unload}
    phrases: ["deliver the {item} to {destination}", "drop off the {item} at {destination}", "unload the {item}"]

  - name: set_temperature
    description: Heats or cools a compartment to a temperature.
    parameters:
      compartment: compartment
      celsius: {type: float, min: -5, max: 80, description: degrees Celsius}
    effects: ["temperature_set(compartment, celsius)"]
    tags: [climate]
    invoke: {ros_service: hotel/set_temperature}
    phrases: ["set the {compartment} to {celsius} degrees", "heat the {compartment} to {celsius} degrees", "cool the {compartment} to {celsius} degrees"]

  - name: knock
    description: Knocks on the door of a guest room with the arm. Not allowed at rooms on the do-not-disturb list.
    parameters:
      room: room
    preconditions: [robot_at(room), not do_not_disturb(room)]
    effects: [knocked(room), not arm_folded]
    tags: [arm, guests]
    invoke: {ros_action: hotel/knock}
    phrases: ["knock on {room}", "knock at the door of {room}"]

  - name: ring_bell
    description: Presses the doorbell of a guest room with the arm. Not allowed at rooms on the do-not-disturb list.
    parameters:
      room: room
    preconditions: [robot_at(room), not do_not_disturb(room)]
    effects: [bell_rung(room), not arm_folded]
    tags: [arm, guests]
    invoke: {ros_action: hotel/ring_bell}
    phrases: ["ring the doorbell of {room}", "ring the bell at {room}"]

  - name: add_do_not_disturb
    description: Puts a room on the do-not-disturb list.
    parameters:
      room: room
    preconditions: [not do_not_disturb(room)]
    effects: [do_not_disturb(room)]
    tags: [guests]
    invoke: {ros_service: hotel/dnd_add}
    phrases: ["add {room} to the do-not-disturb list", "mark {room} as do not disturb"]

  - name: remove_do_not_disturb
    description: Takes a room off the do-not-disturb list.
    parameters:
      room: room
    preconditions: [do_not_disturb(room)]
    effects: [not do_not_disturb(room)]
    tags: [guests]
    invoke: {ros_service: hotel/dnd_remove}
    phrases: ["remove {room} from the do-not-disturb list"]

  - name: show_message
    description: Shows a message on the touch screen.
    parameters:
      message: {type: text, description: the message to show}
    effects: [screen_shows(message)]
    tags: [screen, guests]
    invoke: {ros_service: hotel/screen}
    phrases: ["show {message} on the screen", "display {message}"]

  - name: say
    description: Says a message through the speaker.
    parameters:
      message: {type: text, description: the message to say}
      volume: {type: int, min: 10, max: 100, default: 60, description: percent}
    effects: [said(message)]
    tags: [speech, guests]
    invoke: {ros_service: hotel/tts}
    phrases: ["say {message}", "announce {message}"]

  - name: wait
    description: Waits where the robot is for a number of minutes.
    parameters:
      minutes: {type: float, min: 0, exclusive_min: true, max: 30, description: minutes}
    effects: [waited(minutes)]
    tags: [timing]
    invoke: {ros_action: hotel/wait}
    phrases: ["wait {minutes} minutes", "wait for {minutes} minutes"]

  - name: charge
    description: Plugs into the dock and charges the battery. The arm must be folded and the lid closed.
    parameters:
      at: {type: dock, planning_only: true}
    preconditions: [robot_at(at), arm_folded, not lid_open, not charging]
    effects: [charging]
    tags: [energy]
    invoke: {ros_service: hotel/charge}
    phrases: ["charge", "recharge the battery"]

world:
  objects:
    floor_1: {type: floor, aliases: [ground floor]}
    floor_2: {type: floor, aliases: [second floor]}
    floor_3: {type: floor, aliases: [third floor, top floor]}
    kitchen: {type: service_point, aliases: [room service kitchen]}
    laundry: {type: service_point, aliases: [housekeeping, linen room]}
    front_desk: {type: service_point, aliases: [reception]}
    dock: {type: dock, aliases: [charging dock, charger]}
    lift_lobby_1: {type: lift_lobby}
    lift_lobby_2: {type: lift_lobby}
    lift_lobby_3: {type: lift_lobby}
    room_201: room
    room_202: room
    room_204: {type: room, attributes: {kind: suite, view: garden}}
    room_301: room
    room_302: room
    room_305: {type: room, attributes: {kind: suite, view: sea}}
    upper_compartment: {type: compartment, aliases: [top compartment], attributes: {position: top, size: small}}
    lower_compartment: {type: compartment, aliases: [bottom compartment], attributes: {position: bottom, size: large}}
    ms_okafor: {type: guest, aliases: [okafor]}
    mr_lindqvist: {type: guest, aliases: [lindqvist]}
    dr_moreau: {type: guest, aliases: [moreau]}
    breakfast_tray: {type: tray, aliases: [breakfast], attributes: {recipient: ms_okafor}}
    soup_tray: {type: tray, aliases: [soup], attributes: {recipient: mr_lindqvist}}
    champagne_bucket: {type: tray, aliases: [champagne, ice bucket], attributes: {recipient: dr_moreau}}
    bath_towels: {type: linen, aliases: [towels], attributes: {colour: white, size: large}}
    hand_towels: {type: linen, aliases: [towels], attributes: {colour: white, size: small}}
    beach_towels: {type: linen, aliases: [towels], attributes: {colour: blue, size: large}}
    pillow: {type: linen, aliases: [spare pillow], attributes: {colour: white}}
    parcel_a: {type: parcel, aliases: [package], attributes: {size: small, recipient: ms_okafor}}
    parcel_b: {type: parcel, aliases: [package], attributes: {size: large, recipient: dr_moreau}}
    parcel_c: {type: parcel, aliases: [package], attributes: {size: medium, recipient: dr_moreau}}
    dishes_204: {type: dishes, aliases: [dirty dishes]}
    dishes_301: {type: dishes, aliases: [dirty dishes]}
  facts:
    - robot_at(dock)
    - robot_on_floor(floor_1)
    - charging
    - arm_folded
    - lid_locked
    - compartment_empty(upper_compartment)
    - compartment_empty(lower_compartment)
    - "on_floor(kitchen, floor_1)"
    - "on_floor(laundry, floor_1)"
    - "on_floor(front_desk, floor_1)"
    - "on_floor(dock, floor_1)"
    - "on_floor(lift_lobby_1, floor_1)"
    - "on_floor(lift_lobby_2, floor_2)"
    - "on_floor(lift_lobby_3, floor_3)"
    - "on_floor(room_201, floor_2)"
    - "on_floor(room_202, floor_2)"
    - "on_floor(room_204, floor_2)"
    - "on_floor(room_301, floor_3)"
    - "on_floor(room_302, floor_3)"
    - "on_floor(room_305, floor_3)"
    - "staying_in(ms_okafor, room_302)"
    - "staying_in(mr_lindqvist, room_204)"
    - "staying_in(dr_moreau, room_201)"
    - do_not_disturb(room_301)
    - "item_at(breakfast_tray, kitchen)"
    - "item_at(soup_tray, kitchen)"
    - "item_at(champagne_bucket, kitchen)"
    - "item_at(bath_towels, laundry)"
    - "item_at(hand_towels, laundry)"
    - "item_at(beach_towels, laundry)"
    - "item_at(pillow, laundry)"
    - "item_at(parcel_a, front_desk)"
    - "item_at(parcel_b, front_desk)"
    - "item_at(parcel_c, front_desk)"
    - "item_at(dishes_204, room_204)"
    - "item_at(dishes_301, room_301)"
