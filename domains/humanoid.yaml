# SPDX-License-Identifier: MIT
# The mock humanoid robot of the ROS 2 predecessor (ros2_lingua_mock), lifted to typed predicates.
# Capability and parameter names are the predecessor's, so its users recognise them.
# `invoke` says how a ROS 2 robot runs each capability: the action or service name (relative to
# the robot's namespace), its type, which goal/request fields carry the arguments (object names
# as enum codes where the field is an integer) and which result fields carry success and the
# observed facts (a JSON list). The mock robot (`lingua-plan ros mock-robot`) serves test_msgs
# types because they are the ones that install from PyPI (their action goals have no string
# field, hence the codes); a real robot names its own (nav2_msgs/action/NavigateToPose, ...).
name: humanoid
description: A humanoid robot that balances, walks between named locations, picks and places items, waves and speaks.

types:
  location: {parent: object, description: a named place the robot can walk to}
  item: {parent: object, description: a thing the robot can carry}

predicates:
  robot_is_balanced: {description: the balance controller is active}
  robot_at: {args: [location], description: the robot stands at the location}
  arm_is_free: {description: the robot holds nothing}
  holding: {args: [item], description: the robot holds the item}
  item_at: {args: [item, location], description: the item lies at the location}
  waved: {description: the robot has waved}
  said: {args: [text], description: the robot has said the message}

constants:
  home: location

# Enum codes of the objects, for the integer goal fields of the mock robot's actions.
codes:
  locations: &locations {table: 1, door: 2, shelf: 3, charging_dock: 4, home: 5, kitchen: 6, window: 7}
  items: &items {bottle: 1, cup: 2, book: 3, box: 4, tool: 5, phone: 6}

capabilities:
  - name: stabilize_robot
    description: Activates the balance controller and stabilizes the robot. Must be called before any locomotion or manipulation.
    effects: [robot_is_balanced]
    tags: [balance]
    invoke:
      ros_action: humanoid/stabilize
      interface: test_msgs/action/NestedMessage
      result: {success: nested_field.bool_value}
      feedback: nested_field.float32_value
    phrases: ["stabilize", "balance yourself", "stand up straight"]

  - name: navigate_to_location
    description: Moves the robot to a named location in the environment. The robot must be balanced.
    parameters:
      location_name: location
      speed: {type: float, min: 0.1, max: 1.0, default: 0.5, description: speed as a fraction of the maximum}
      from: {type: location, planning_only: true, description: where the robot is before it moves}
    preconditions: [robot_is_balanced, robot_at(from)]
    effects: [robot_at(location_name), not robot_at(from)]
    tags: [locomotion, navigation]
    invoke:
      ros_action: humanoid/navigate
      interface: test_msgs/action/NestedMessage
      goal: {location_name: {field: nested_field.uint8_value, codes: *locations}, speed: nested_field.float64_value}
      result: {success: nested_field.bool_value}
      feedback: nested_field.float32_value
    phrases: ["go to the {location_name}", "walk to the {location_name}", "navigate to the {location_name}"]

  - name: return_to_home
    description: Returns the robot to its home position.
    parameters:
      from: {type: location, planning_only: true}
    preconditions: [robot_is_balanced, robot_at(from)]
    effects: [robot_at(home), not robot_at(from)]
    tags: [locomotion, navigation]
    invoke:
      ros_action: humanoid/return_home
      interface: test_msgs/action/NestedMessage
      result: {success: nested_field.bool_value}
      feedback: nested_field.float32_value
    phrases: ["go home", "return home", "come back home"]

  - name: pick_up_object
    description: Picks up a named object with the robot's arm. The robot must be at the object's location with a free arm.
    parameters:
      object_name: item
      arm: {type: text, choices: [left, right, auto], default: auto, description: which arm to use}
      at: {type: location, planning_only: true, description: where the item and the robot are}
    preconditions: [robot_at(at), "item_at(object_name, at)", arm_is_free]
    effects: [holding(object_name), not arm_is_free, "not item_at(object_name, at)"]
    tags: [manipulation]
    invoke:
      ros_action: humanoid/pick_object
      interface: test_msgs/action/NestedMessage
      goal: {object_name: {field: nested_field.uint8_value, codes: *items}, arm: {field: nested_field.int8_value, codes: {auto: 0, left: 1, right: 2}}}
      result: {success: nested_field.bool_value}
      feedback: nested_field.float32_value
    phrases: ["pick up the {object_name}", "grab the {object_name}", "take the {object_name}"]

  - name: place_object
    description: Places the held object on a named surface. The robot must hold something and be at the surface.
    parameters:
      surface_name: location
      object: {type: item, planning_only: true, description: the item the robot holds}
    preconditions: [holding(object), robot_at(surface_name)]
    effects: ["item_at(object, surface_name)", arm_is_free, not holding(object)]
    tags: [manipulation]
    invoke:
      ros_action: humanoid/place_object
      interface: test_msgs/action/NestedMessage
      goal: {surface_name: {field: nested_field.uint8_value, codes: *locations}}
      result: {success: nested_field.bool_value}
      feedback: nested_field.float32_value
    phrases: ["put it on the {surface_name}", "place it on the {surface_name}"]

  - name: wave_hand
    description: Waves at a person as a greeting gesture.
    parameters:
      hand: {type: text, choices: [left, right], default: right}
    preconditions: [robot_is_balanced, arm_is_free]
    effects: [waved]
    tags: [manipulation, social]
    invoke:
      ros_action: humanoid/wave
      interface: test_msgs/action/NestedMessage
      goal: {hand: {field: nested_field.int8_value, codes: {left: 1, right: 2}}}
      result: {success: nested_field.bool_value}
      feedback: nested_field.float32_value
    phrases: ["wave", "wave hello", "wave your hand"]

  - name: say
    description: Speaks a message aloud with text-to-speech.
    parameters:
      message: {type: text, description: the message to speak}
    effects: [said(message)]
    tags: [speech, social]
    invoke:
      ros_service: humanoid/tts
      interface: test_msgs/srv/BasicTypes
      request: {message: string_value}
      response: {success: bool_value, facts: string_value}
    phrases: ["say {message}", "tell them {message}", "announce {message}"]

world:
  objects:
    table: {type: location}
    door: {type: location}
    shelf: {type: location}
    charging_dock: {type: location, aliases: [dock, charger, charging station]}
    home: {type: location}
    kitchen: {type: location}
    window: {type: location}
    bottle: {type: item}
    cup: {type: item}
    book: {type: item}
    box: {type: item}
    tool: {type: item}
    phone: {type: item}
  facts:
    - robot_at(charging_dock)
    - arm_is_free
    - "item_at(bottle, table)"
    - "item_at(cup, table)"
    - "item_at(book, shelf)"
    - "item_at(box, door)"
    - "item_at(tool, kitchen)"
    - "item_at(phone, window)"
