# A restaurant kitchen robot with one arm: it moves between the prep counters, the stove, the
# two ovens, the fridge and freezer, the sink, the pass and the dining tables; it opens and
# closes appliance doors, picks things up and puts them down, washes dishes, pots and
# vegetables at the sink, chops vegetables on the cutting board, lights and turns off the
# burners, preheats and switches off the ovens, simmers pots, sets kitchen timers, serves plated
# dishes to guests and calls out to the cooks.
name: kitchen
description: A restaurant kitchen robot that moves between counters, stove, ovens, fridge, freezer, sink, pass and tables, opens and closes doors, takes and puts down ingredients, cookware and dishes, washes, chops, lights burners, preheats ovens, simmers pots, sets timers, serves guests and calls out messages.

types:
  place: {description: somewhere in the kitchen or dining room the robot can move to}
  workstation: {parent: place, description: a place in the kitchen where the robot works}
  counter: {parent: workstation, description: a prep counter}
  stove: {parent: workstation, description: a gas range with burners}
  oven: {parent: workstation, description: an oven with a door}
  cold_store: {parent: workstation, description: a fridge or freezer with a door}
  sink: {parent: workstation, description: a washing-up sink}
  table: {parent: place, description: a dining table where guests sit}
  burner: {description: a gas burner of a stove}
  thing: {description: something the robot can pick up}
  ingredient: {parent: thing, description: food to be prepared}
  vegetable: {parent: ingredient, description: a vegetable}
  meat: {parent: ingredient, description: meat or poultry}
  cookware: {parent: thing, description: a pot or pan}
  pot: {parent: cookware, description: a pot for the stove}
  pan: {parent: cookware, description: a frying pan}
  dish: {parent: thing, description: a plate or bowl}
  guest: {description: a guest of the restaurant}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  item_at: {args: [thing, place], description: the thing is at or in the place}
  holding: {args: [thing], description: the robot holds the thing}
  hand_free: {description: the robot holds nothing}
  has_door: {args: [place], description: the workstation has a door}
  closed: {args: [place], description: the door of the workstation is closed}
  dirty: {args: [thing], description: the thing is dirty}
  washed: {args: [thing], description: the thing has been washed}
  has_board: {args: [counter], description: a cutting board lies on the counter}
  chopped: {args: [vegetable, text], description: "the vegetable has been cut in that style (diced, sliced or minced)"}
  burner_of: {args: [burner, stove], description: the burner belongs to the stove}
  lit: {args: [burner], description: the burner is on}
  heat_level: {args: [burner, text], description: the burner was lit at that level}
  heating: {args: [oven], description: the oven is switched on}
  oven_temp: {args: [oven, int], description: the oven is set to that many degrees Celsius}
  simmered: {args: [pot, int], description: the pot has simmered for that many minutes}
  has_food: {args: [dish], description: the dish holds a plated meal ready to serve}
  seated_at: {args: [guest, table], description: the guest sits at the table}
  served: {args: [dish, guest], description: the dish has been served to the guest}
  timer_set: {args: [int], description: a kitchen timer has been set for that many minutes}
  called_out: {args: [text], description: the robot has called out the message to the kitchen}

capabilities:
  - name: move_to
    description: Moves to a workstation or a table.
    parameters:
      destination: place
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    tags: [navigation]
    invoke: {ros_action: kitchen/move_to}
    phrases: ["go to {destination}", "move to {destination}"]

  - name: open_door
    description: Opens the door of the fridge, the freezer or an oven the robot is at.
    parameters:
      unit: workstation
    preconditions: [robot_at(unit), has_door(unit), closed(unit)]
    effects: [not closed(unit)]
    tags: [manipulation]
    invoke: {ros_action: kitchen/open_door}
    phrases: ["open {unit}", "open the door of {unit}"]

  - name: close_door
    description: Closes the door of the fridge, the freezer or an oven the robot is at.
    parameters:
      unit: workstation
    preconditions: [robot_at(unit), has_door(unit), not closed(unit)]
    effects: [closed(unit)]
    tags: [manipulation]
    invoke: {ros_action: kitchen/close_door}
    phrases: ["close {unit}", "shut {unit}"]

  - name: take
    description: Picks up a thing at the robot's place with the free hand; a fridge, freezer or oven must be open.
    parameters:
      item: thing
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_at(item, at)", hand_free, not closed(at)]
    effects: [holding(item), not hand_free, "not item_at(item, at)"]
    tags: [manipulation]
    invoke: {ros_action: kitchen/take}
    phrases: ["take {item}", "pick up {item}", "get {item}"]

  - name: put_down
    description: Puts the held thing down at the robot's place; a fridge, freezer or oven must be open.
    parameters:
      item: thing
      place: place
    preconditions: [holding(item), robot_at(place), not closed(place)]
    effects: ["item_at(item, place)", hand_free, not holding(item)]
    tags: [manipulation]
    invoke: {ros_action: kitchen/put_down}
    phrases: ["put {item} on {place}", "put {item} in {place}", "place {item} on {place}"]

  - name: wash
    description: Washes the held thing under the tap of the sink.
    parameters:
      item: thing
      at: {type: sink, planning_only: true}
    preconditions: [robot_at(at), holding(item)]
    effects: [washed(item), not dirty(item)]
    tags: [cleaning]
    invoke: {ros_action: kitchen/wash}
    phrases: ["wash {item}", "rinse {item}", "clean {item}"]

  - name: chop
    description: Cuts a washed vegetable that lies on a counter with a cutting board.
    parameters:
      vegetable: vegetable
      style: {type: text, choices: [diced, sliced, minced], default: diced, description: how to cut it}
      at: {type: counter, planning_only: true}
    preconditions: [robot_at(at), "item_at(vegetable, at)", has_board(at), washed(vegetable)]
    effects: ["chopped(vegetable, style)"]
    tags: [cooking]
    invoke: {ros_action: kitchen/chop}
    phrases: ["chop {vegetable}", "cut {vegetable} {style}"]

  - name: light_burner
    description: Lights a burner of the stove the robot is at, at a heat level.
    parameters:
      burner: burner
      level: {type: text, choices: [low, medium, high], default: medium, description: flame height}
      stove: {type: stove, planning_only: true}
    preconditions: [robot_at(stove), "burner_of(burner, stove)"]
    effects: [lit(burner), "heat_level(burner, level)"]
    tags: [cooking]
    invoke: {ros_service: kitchen/light_burner}
    phrases: ["light {burner}", "turn on {burner} to {level}", "light {burner} on {level}"]

  - name: turn_off_burner
    description: Turns off a lit burner of the stove the robot is at.
    parameters:
      burner: burner
      stove: {type: stove, planning_only: true}
    preconditions: [robot_at(stove), "burner_of(burner, stove)", lit(burner)]
    effects: [not lit(burner)]
    tags: [cooking]
    invoke: {ros_service: kitchen/turn_off_burner}

  - name: preheat_oven
    description: Switches on the oven the robot is at and sets its temperature; the door must be closed.
    parameters:
      oven: oven
      temperature: {type: int, min: 80, max: 280, description: degrees Celsius}
    preconditions: [robot_at(oven), closed(oven)]
    effects: [heating(oven), "oven_temp(oven, temperature)"]
    tags: [cooking]
    invoke: {ros_service: kitchen/preheat_oven}
    phrases: ["preheat {oven} to {temperature} degrees", "set {oven} to {temperature} degrees"]

  - name: switch_off_oven
    description: Switches off the oven the robot is at.
    parameters:
      oven: oven
    preconditions: [robot_at(oven), heating(oven)]
    effects: [not heating(oven)]
    tags: [cooking]
    invoke: {ros_service: kitchen/switch_off_oven}

  - name: simmer
    description: Keeps a pot on a lit burner of the stove the robot is at for a number of minutes, stirring it.
    parameters:
      pot: pot
      minutes: {type: int, min: 1, max: 180, description: minutes}
      stove: {type: stove, planning_only: true}
      burner: {type: burner, planning_only: true}
    preconditions: [robot_at(stove), "item_at(pot, stove)", "burner_of(burner, stove)", lit(burner)]
    effects: ["simmered(pot, minutes)"]
    tags: [cooking]
    invoke: {ros_action: kitchen/simmer}
    phrases: ["simmer {pot} for {minutes} minutes", "let {pot} simmer for {minutes} minutes"]

  - name: serve
    description: Sets a held dish with a plated meal down in front of a guest at the table the robot is at.
    parameters:
      dish: dish
      guest: guest
      at: {type: table, planning_only: true}
    preconditions: [robot_at(at), "seated_at(guest, at)", holding(dish), has_food(dish)]
    effects: ["served(dish, guest)", "item_at(dish, at)", hand_free, not holding(dish)]
    tags: [service]
    invoke: {ros_action: kitchen/serve}
    phrases: ["serve {dish} to {guest}", "bring {dish} to {guest}"]

  - name: set_timer
    description: Starts a kitchen timer for a number of minutes.
    parameters:
      minutes: {type: int, min: 1, max: 240, description: minutes}
    effects: [timer_set(minutes)]
    tags: [timing]
    invoke: {ros_service: kitchen/set_timer}

  - name: call_out
    description: Calls a message out loud to the cooks.
    parameters:
      message: {type: text, description: what to call out}
    effects: [called_out(message)]
    tags: [communication]
    invoke: {ros_service: kitchen/call_out}
    phrases: ["call out {message}", "shout {message}"]

world:
  objects:
    counter_1: {type: counter, aliases: [counter, prep counter], attributes: {use: prep}}
    counter_2: {type: counter, aliases: [counter, pastry counter], attributes: {use: pastry}}
    stove_1: {type: stove, aliases: [stove, range, hob]}
    oven_1: {type: oven, aliases: [oven, convection oven], attributes: {kind: convection}}
    oven_2: {type: oven, aliases: [oven, pizza oven], attributes: {kind: pizza}}
    fridge_1: {type: cold_store, aliases: [fridge, refrigerator]}
    freezer_1: {type: cold_store, aliases: [freezer]}
    sink_1: {type: sink, aliases: [sink, dish sink]}
    pass: {type: workstation, aliases: [serving hatch, pickup window]}
    table_1: {type: table, aliases: [table], attributes: {area: window, seats: "2"}}
    table_2: {type: table, aliases: [table], attributes: {area: window, seats: "4"}}
    table_3: {type: table, aliases: [table], attributes: {area: terrace, seats: "2"}}
    table_4: {type: table, aliases: [table], attributes: {area: terrace, seats: "6"}}
    burner_1: {type: burner, aliases: [burner, ring], attributes: {position: front left, size: large}}
    burner_2: {type: burner, aliases: [burner, ring], attributes: {position: front right, size: small}}
    burner_3: {type: burner, aliases: [burner, ring], attributes: {position: back left, size: large}}
    burner_4: {type: burner, aliases: [burner, ring], attributes: {position: back right, size: small}}
    pot_1: {type: pot, aliases: [pot, stock pot, big pot], attributes: {size: large}}
    pot_2: {type: pot, aliases: [pot, saucepan], attributes: {size: small}}
    pan_1: {type: pan, aliases: [pan, frying pan, skillet]}
    plate_1: {type: dish, aliases: [plate, steak plate], attributes: {colour: white, size: large, contents: steak}}
    plate_2: {type: dish, aliases: [plate, side plate], attributes: {colour: white, size: small}}
    bowl_1: {type: dish, aliases: [bowl, soup bowl], attributes: {colour: blue, contents: tomato soup}}
    bowl_2: {type: dish, aliases: [bowl], attributes: {colour: blue}}
    onion_1: {type: vegetable, aliases: [onion], attributes: {colour: red}}
    onion_2: {type: vegetable, aliases: [onion], attributes: {colour: white}}
    carrot_1: {type: vegetable, aliases: [carrot]}
    carrot_2: {type: vegetable, aliases: [carrot]}
    tomato_1: {type: vegetable, aliases: [tomato], attributes: {colour: red}}
    peas: {type: vegetable, aliases: [frozen peas, bag of peas]}
    chicken: {type: meat, aliases: [chicken breast]}
    mr_rossi: {type: guest, aliases: [Mr. Rossi]}
    ms_ito: {type: guest, aliases: [Ms. Ito]}
    dr_novak: {type: guest, aliases: [Dr. Novak], attributes: {allergy: nuts}}
    mrs_bauer: {type: guest, aliases: [Mrs. Bauer]}
  facts:
    - robot_at(pass)
    - hand_free
    - has_door(fridge_1)
    - has_door(freezer_1)
    - has_door(oven_1)
    - has_door(oven_2)
    - closed(fridge_1)
    - closed(freezer_1)
    - closed(oven_1)
    - has_board(counter_1)
    - "burner_of(burner_1, stove_1)"
    - "burner_of(burner_2, stove_1)"
    - "burner_of(burner_3, stove_1)"
    - "burner_of(burner_4, stove_1)"
    - lit(burner_3)
    - "heat_level(burner_3, low)"
    - heating(oven_1)
    - "oven_temp(oven_1, 180)"
    - "item_at(plate_1, pass)"
    - "item_at(bowl_1, pass)"
    - has_food(plate_1)
    - has_food(bowl_1)
    - "item_at(bowl_2, table_3)"
    - dirty(bowl_2)
    - "item_at(plate_2, sink_1)"
    - dirty(plate_2)
    - "item_at(pot_1, stove_1)"
    - "item_at(pot_2, sink_1)"
    - dirty(pot_2)
    - "item_at(pan_1, counter_2)"
    - "item_at(onion_1, counter_1)"
    - "item_at(onion_2, counter_1)"
    - "item_at(carrot_1, fridge_1)"
    - "item_at(carrot_2, fridge_1)"
    - "item_at(tomato_1, fridge_1)"
    - "item_at(chicken, fridge_1)"
    - "item_at(peas, freezer_1)"
    - "seated_at(mrs_bauer, table_1)"
    - "seated_at(mr_rossi, table_2)"
    - "seated_at(ms_ito, table_2)"
    - "seated_at(dr_novak, table_4)"
