# A pottery studio robot: a wheeled base with one gripper arm (a camera on its wrist) and a
# work light. It carries pieces between the wheels, the greenware shelves, the glaze bench, the
# clay bins and two top-loading electric kilns, dips bisqueware in glaze, wedges clay, starts
# kiln firings, photographs pieces for the studio's catalogue and makes announcements.
name: pottery
description: A pottery studio robot that rolls between wheels, shelves, clay bins, a glaze bench and kilns, carries pieces and clay, loads and fires kilns, glazes bisqueware, wedges clay, photographs pieces and speaks.

types:
  station: {parent: object, description: a place in the studio the robot can roll to}
  surface: {parent: station, description: a place where pieces and clay can be set down}
  shelf: {parent: surface, description: a shelf for pieces}
  wheel: {parent: surface, description: a potter's wheel}
  bench: {parent: surface, description: a work table}
  bin: {parent: surface, description: a clay bin}
  kiln: {parent: station, description: a top-loading kiln with a lid}
  dock: {parent: station, description: the robot's charging dock}
  item: {parent: object, description: something the robot can carry}
  piece: {parent: item, description: "a piece of pottery: greenware, bisqueware or glazed ware"}
  clay: {parent: item, description: a block of clay}
  glaze: {parent: object, description: a bucket of glaze}
  potter: {parent: object, description: a member of the studio}

predicates:
  robot_at: {args: [station], description: the robot is at the station}
  item_at: {args: [item, station], description: the item is on or in the station}
  holding: {args: [item], description: the robot's gripper holds the item}
  gripper_empty: {description: the robot's gripper holds nothing}
  arm_raised: {description: the robot's arm is raised (its wrist camera looks down on the work)}
  light_on: {description: the robot's work light is on}
  lid_closed: {args: [station], description: the lid of the kiln is shut}
  dry: {args: [piece], description: the piece is bone dry and safe to fire}
  fired: {args: [piece], description: the piece has been fired in a kiln}
  glazed: {args: [piece, glaze], description: the piece has been dipped in the glaze}
  glaze_at: {args: [glaze, station], description: the glaze bucket stands at the station}
  wedging_surface: {args: [station], description: the station has a canvas top for wedging clay}
  wedged: {args: [clay], description: the clay has been wedged and is ready to throw}
  photographed: {args: [item], description: the robot has taken a photo of the item}
  said: {args: [text], description: the robot has said the message aloud}

capabilities:
  - name: roll_to
    description: Rolls the robot's base to a station. The arm must be lowered while driving.
    parameters:
      destination: station
      from: {type: station, planning_only: true, description: where the robot is before it rolls}
    preconditions: [robot_at(from), not arm_raised, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    tags: [base]
    invoke: {ros_action: pottery/roll_to}
    phrases: ["roll to the {destination}", "go to the {destination}", "drive over to the {destination}"]

  - name: raise_arm
    description: Raises the robot's arm so that its wrist camera looks down on the work.
    effects: [arm_raised]
    tags: [arm]
    invoke: {ros_action: pottery/arm_up}
    phrases: ["raise your arm", "lift your arm", "put your arm up"]

  - name: lower_arm
    description: Lowers the robot's arm into its stowed position for driving.
    effects: [not arm_raised]
    tags: [arm]
    invoke: {ros_action: pottery/arm_down}
    phrases: ["lower your arm", "put your arm down", "stow your arm"]

  - name: pick_up
    description: Picks up a piece or a block of clay at the robot's station with the gripper; a kiln's lid must be open.
    parameters:
      piece: item
      at: {type: station, planning_only: true, description: where the item and the robot are}
    preconditions: [robot_at(at), "item_at(piece, at)", gripper_empty, not lid_closed(at)]
    effects: [holding(piece), not gripper_empty, "not item_at(piece, at)"]
    tags: [arm]
    invoke: {ros_action: pottery/pick}
    phrases: ["pick up the {piece}", "grab the {piece}", "take the {piece}"]

  - name: set_down
    description: Sets the held piece or clay down on or in the station where the robot is; a kiln's lid must be open.
    parameters:
      piece: item
      place: station
    preconditions: [holding(piece), robot_at(place), not lid_closed(place)]
    effects: ["item_at(piece, place)", gripper_empty, not holding(piece)]
    tags: [arm]
    invoke: {ros_action: pottery/place}
    phrases: ["put the {piece} on the {place}", "set the {piece} down on the {place}", "load the {piece} into the {place}"]

  - name: open_lid
    description: Opens the lid of the kiln the robot stands at.
    parameters:
      kiln: kiln
    preconditions: [robot_at(kiln), lid_closed(kiln)]
    effects: [not lid_closed(kiln)]
    tags: [kiln]
    invoke: {ros_action: pottery/open_lid}
    phrases: ["open the {kiln}", "open the lid of the {kiln}"]

  - name: close_lid
    description: Closes the lid of the kiln the robot stands at.
    parameters:
      kiln: kiln
    preconditions: [robot_at(kiln), not lid_closed(kiln)]
    effects: [lid_closed(kiln)]
    tags: [kiln]
    invoke: {ros_action: pottery/close_lid}
    phrases: ["close the {kiln}", "shut the lid of the {kiln}"]

  - name: fire_piece
    description: Starts a firing of a dry piece that sits in a closed kiln, to a peak temperature in degrees Celsius.
    parameters:
      piece: piece
      kiln: kiln
      temperature: {type: int, min: 600, max: 1300, default: 1000, description: peak temperature in degrees Celsius}
    preconditions: [robot_at(kiln), "item_at(piece, kiln)", lid_closed(kiln), dry(piece)]
    effects: [fired(piece)]
    tags: [kiln]
    invoke: {ros_action: pottery/fire}
    phrases: ["fire the {piece}", "fire the {piece} at {temperature} degrees", "bisque the {piece}"]

  - name: glaze_piece
    description: Dips a held bisque-fired piece into a glaze bucket at the robot's station.
    parameters:
      piece: piece
      glaze: glaze
      at: {type: station, planning_only: true, description: where the glaze bucket and the robot are}
    preconditions: [holding(piece), robot_at(at), "glaze_at(glaze, at)", fired(piece)]
    effects: ["glazed(piece, glaze)"]
    tags: [glazing]
    invoke: {ros_action: pottery/dip}
    phrases: ["glaze the {piece} with {glaze}", "dip the {piece} in the {glaze}"]

  - name: wedge_clay
    description: Wedges (kneads) a block of clay lying on a wedging table at the robot's station.
    parameters:
      clay: clay
      at: {type: station, planning_only: true, description: the wedging table}
    preconditions: [robot_at(at), "item_at(clay, at)", wedging_surface(at)]
    effects: [wedged(clay)]
    tags: [clay]
    invoke: {ros_action: pottery/wedge}
    phrases: ["wedge the {clay}", "knead the {clay}"]

  - name: photograph
    description: Takes a photo of an item at the robot's station with the wrist camera; needs the arm raised and the work light on, and a kiln's lid open.
    parameters:
      piece: item
      at: {type: station, planning_only: true, description: where the item and the robot are}
    preconditions: [robot_at(at), "item_at(piece, at)", arm_raised, light_on, not lid_closed(at)]
    effects: [photographed(piece)]
    tags: [camera]
    invoke: {ros_action: pottery/snap}
    phrases: ["photograph the {piece}", "take a photo of the {piece}", "take a picture of the {piece}"]

  - name: switch_light_on
    description: Switches the robot's work light on.
    effects: [light_on]
    tags: [light]
    invoke: {ros_service: pottery/light_on}
    phrases: ["turn on your light", "switch your work light on"]

  - name: switch_light_off
    description: Switches the robot's work light off.
    effects: [not light_on]
    tags: [light]
    invoke: {ros_service: pottery/light_off}
    phrases: ["turn off your light", "switch your work light off"]

  - name: speak
    description: Says a message aloud through the robot's speaker.
    parameters:
      message: {type: text, description: the words to say}
    effects: [said(message)]
    tags: [speech]
    invoke: {ros_service: pottery/speak}
    phrases: ["say {message}", "announce {message}", "tell the class {message}"]

world:
  objects:
    dock: {type: dock, aliases: [charger, charging dock]}
    wheel_1: {type: wheel, aliases: [potter's wheel]}
    wheel_2: {type: wheel, aliases: [potter's wheel]}
    shelf_1: {type: shelf, aliases: [greenware shelf]}
    shelf_2: {type: shelf, aliases: [greenware shelf]}
    pickup_shelf: {type: shelf, aliases: [pickup shelf, collection shelf], description: where finished pieces wait for their owners}
    glaze_bench: {type: bench, aliases: [glaze bench, glazing table]}
    wedging_table: {type: bench, aliases: [wedging table, wedging bench]}
    bin_1: {type: bin, aliases: [clay bin], attributes: {body: stoneware}}
    bin_2: {type: bin, aliases: [clay bin], attributes: {body: porcelain}}
    kiln_1: {type: kiln, aliases: [big kiln], attributes: {size: large, fuel: electric}}
    kiln_2: {type: kiln, aliases: [test kiln], attributes: {size: small, fuel: electric}}
    mia: {type: potter}
    theo: {type: potter}
    jun: {type: potter}
    bowl_1: {type: piece, aliases: [bowl], attributes: {kind: bowl, body: stoneware, size: large, owner: mia}}
    bowl_2: {type: piece, aliases: [bowl], attributes: {kind: bowl, body: porcelain, size: small, owner: theo}}
    bowl_3: {type: piece, aliases: [bowl], attributes: {kind: bowl, body: stoneware, size: small, owner: jun}}
    mug_1: {type: piece, aliases: [mug], attributes: {kind: mug, body: stoneware, owner: mia}}
    mug_2: {type: piece, aliases: [mug], attributes: {kind: mug, body: porcelain, owner: theo}}
    mug_3: {type: piece, aliases: [mug], attributes: {kind: mug, body: stoneware, owner: jun}}
    vase_1: {type: piece, aliases: [vase], attributes: {kind: vase, body: porcelain, size: large, owner: theo}}
    vase_2: {type: piece, aliases: [vase], attributes: {kind: vase, body: stoneware, size: small, owner: theo}}
    teapot: {type: piece, attributes: {kind: teapot, body: stoneware, owner: jun}}
    plate_1: {type: piece, aliases: [plate], attributes: {kind: plate, body: earthenware, owner: mia}}
    plate_2: {type: piece, aliases: [plate], attributes: {kind: plate, body: earthenware, owner: jun}}
    tile_1: {type: piece, aliases: [tile, test tile], attributes: {kind: tile, body: stoneware}}
    tile_2: {type: piece, aliases: [tile, test tile], attributes: {kind: tile, body: porcelain}}
    tile_3: {type: piece, aliases: [tile, test tile], attributes: {kind: tile, body: earthenware}}
    clay_1: {type: clay, aliases: [block of clay], attributes: {body: stoneware}}
    clay_2: {type: clay, aliases: [block of clay], attributes: {body: porcelain}}
    celadon: {type: glaze, attributes: {colour: green}}
    tenmoku: {type: glaze, attributes: {colour: brown}}
    shino: {type: glaze, attributes: {colour: white}}
    ash_glaze: {type: glaze, aliases: [ash glaze], attributes: {colour: grey}}
    cobalt_blue: {type: glaze, aliases: [cobalt], attributes: {colour: blue}}
  facts:
    - robot_at(dock)
    - gripper_empty
    - lid_closed(kiln_1)
    - lid_closed(kiln_2)
    - wedging_surface(wedging_table)
    - "item_at(bowl_1, shelf_1)"
    - "item_at(bowl_2, shelf_1)"
    - "item_at(vase_1, shelf_1)"
    - "item_at(plate_2, shelf_1)"
    - "item_at(bowl_3, shelf_2)"
    - "item_at(mug_1, shelf_2)"
    - "item_at(mug_2, shelf_2)"
    - "item_at(mug_3, glaze_bench)"
    - "item_at(tile_3, glaze_bench)"
    - "item_at(teapot, kiln_1)"
    - "item_at(vase_2, kiln_2)"
    - "item_at(tile_1, kiln_2)"
    - "item_at(tile_2, kiln_2)"
    - "item_at(plate_1, wheel_1)"
    - "item_at(clay_1, bin_1)"
    - "item_at(clay_2, bin_2)"
    - dry(bowl_1)
    - dry(bowl_2)
    - dry(bowl_3)
    - dry(mug_1)
    - dry(mug_2)
    - dry(mug_3)
    - dry(vase_1)
    - dry(vase_2)
    - dry(teapot)
    - dry(plate_2)
    - dry(tile_1)
    - dry(tile_2)
    - dry(tile_3)
    - fired(bowl_3)
    - fired(mug_1)
    - fired(mug_2)
    - fired(mug_3)
    - fired(tile_1)
    - fired(tile_2)
    - fired(tile_3)
    - "glazed(mug_3, celadon)"
    - "glazed(tile_3, shino)"
    - "glaze_at(celadon, glaze_bench)"
    - "glaze_at(tenmoku, glaze_bench)"
    - "glaze_at(shino, glaze_bench)"
    - "glaze_at(ash_glaze, glaze_bench)"
    - "glaze_at(cobalt_blue, glaze_bench)"
