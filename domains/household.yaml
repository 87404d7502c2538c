# SPDX-License-Identifier: MIT
# The household robot of the textbook chapter on LLM task planning for a humanoid:
# navigate_to(location), pick_up(object), "place(object, location)", look_at(object), speak(text),
# wait(duration).
name: household
description: A household robot that moves between places, looks at, picks up and places items, speaks and waits.

types:
  place: {parent: object, description: "a room, a piece of furniture, or the user"}
  item: {parent: object, description: a thing the robot can carry}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  item_at: {args: [item, place], description: the item is at the place}
  seen: {args: [item], description: the robot has looked at the item}
  holding: {args: [item], description: the robot holds the item}
  hand_empty: {description: the robot's hand is empty}
  spoken: {args: [text], description: the robot has spoken the text}
  waited: {args: [float], description: the robot has waited that many seconds}

capabilities:
  - name: navigate_to
    description: Moves the robot to a place.
    parameters:
      location: place
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from)]
    effects: [robot_at(location), not robot_at(from)]
    tags: [locomotion]
    invoke: {ros_action: household/navigate_to}
    phrases: ["go to the {location}", "move to the {location}", "head to the {location}"]

  - name: look_at
    description: Looks at an item to locate it precisely; needed before picking it up.
    parameters:
      object: item
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_at(object, at)"]
    effects: [seen(object)]
    tags: [perception]
    invoke: {ros_action: household/look_at}
    phrases: ["look at the {object}", "check the {object}", "inspect the {object}"]

  - name: pick_up
    description: Picks up an item the robot has seen, at the robot's place, with an empty hand.
    parameters:
      object: item
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_at(object, at)", seen(object), hand_empty]
    effects: [holding(object), not hand_empty, "not item_at(object, at)"]
    tags: [manipulation]
    invoke: {ros_action: household/pick_up}
    phrases: ["pick up the {object}", "grab the {object}", "get the {object}"]

  - name: place
    description: Places the held item at the robot's place.
    parameters:
      object: item
      location: place
    preconditions: [holding(object), robot_at(location)]
    effects: ["item_at(object, location)", hand_empty, not holding(object)]
    tags: [manipulation]
    invoke: {ros_action: household/place}
    phrases: ["put the {object} on the {location}", "place the {object} on the {location}", "bring me the {object}"]

  - name: speak
    description: Says a text aloud.
    parameters:
      text: text
    effects: [spoken(text)]
    tags: [speech]
    invoke: {ros_service: household/speak}
    phrases: ["say {text}", "tell me {text}"]

  - name: wait
    description: Waits for a number of seconds.
    parameters:
      duration: {type: float, min: 0, exclusive_min: true, max: 3600, description: seconds}
    effects: [waited(duration)]
    tags: [timing]
    invoke: {ros_action: household/wait}
    phrases: ["wait {duration} seconds", "pause for {duration} seconds"]

world:
  objects:
    kitchen: {type: place}
    living_room: {type: place, aliases: [lounge]}
    bedroom: {type: place}
    table: {type: place}
    shelf: {type: place}
    coffee_table: {type: place}
    counter: {type: place}
    user: {type: place, aliases: [me], description: the person giving the instruction}
    red_cup: {type: item, aliases: [cup], attributes: {colour: red, kind: cup}}
    white_cup: {type: item, aliases: [cup], attributes: {colour: white, kind: cup}}
    blue_book: {type: item, aliases: [book], attributes: {colour: blue, kind: book}}
    green_bottle: {type: item, aliases: [bottle], attributes: {colour: green, kind: bottle}}
  facts:
    - robot_at(living_room)
    - hand_empty
    - "item_at(red_cup, coffee_table)"
    - "item_at(white_cup, counter)"
    - "item_at(blue_book, shelf)"
    - "item_at(green_bottle, living_room)"
