# A restaurant floor robot: a tray-carrying service robot that seats guests, carries dishes from
# the kitchen pass and drinks from the bar to the tables, clears tables into its dish bin,
# takes orders and payment on its screen, talks, and has its own tray lift, light ring,
# warming drawer and battery.
name: bistro
description: A restaurant floor robot that seats guests, brings dishes and drinks to tables on its tray, clears tables, takes orders and payments, and talks to guests.

types:
  place: {parent: object, description: a spot on the restaurant floor the robot can drive to}
  table: {parent: place, description: a guest table}
  station: {parent: place, description: "a service station (host stand, kitchen pass, bar, dish return)"}
  dock: {parent: place, description: the robot's charging dock}
  party: {parent: object, description: a group of guests}
  item: {parent: object, description: something the robot carries on its tray}
  dish: {parent: item, description: food from the kitchen}
  drink: {parent: item, description: a drink from the bar}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  item_at: {args: [item, place], description: the item stands at the place}
  on_tray: {args: [item], description: the item is on the robot's tray}
  party_at: {args: [party, place], description: the party of guests is at the place}
  occupied: {args: [table], description: guests are sitting at the table}
  dirty: {args: [table], description: the table has dirty plates and glasses on it}
  order_taken: {args: [table], description: the order of the guests at the table has been taken and sent to the kitchen}
  bill_paid: {args: [table], description: the bill of the table has been presented and paid}
  tray_raised: {description: the tray lift is up at table height}
  bin_full: {description: the robot's dish bin is full of dirty dishes}
  lights_on: {description: the robot's LED light ring is on}
  battery_charged: {description: the robot's battery is fully charged}
  said: {args: [text], description: the robot has said the message aloud}
  displayed: {args: [text], description: the robot's head screen shows the message}
  played: {args: [text], description: the robot's speaker has played the tune}
  warmer_at: {args: [int], description: the warming drawer is set to this temperature in degrees Celsius}
  waited: {args: [float], description: the robot has waited that many minutes}

constants:
  dish_return: station

capabilities:
  - name: drive_to
    description: Drives to a place on the floor. The tray must be lowered while driving.
    parameters:
      destination: place
      speed: {type: float, min: 0.1, max: 1.2, default: 0.6, description: metres per second}
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), not tray_raised, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    tags: [navigation]
    phrases: ["go to the {destination}", "drive to {destination}", "head over to {destination}"]

  - name: load_item
    description: Takes an item from the counter onto the robot's tray.
    parameters:
      item: item
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_at(item, at)"]
    effects: [on_tray(item), "not item_at(item, at)"]
    tags: [service]
    phrases: ["load the {item}", "pick up the {item}", "put the {item} on your tray"]

  - name: serve_item
    description: Serves an item from the tray to the guests at a table. The tray must be raised.
    parameters:
      item: item
      table: table
    preconditions: [on_tray(item), robot_at(table), tray_raised]
    effects: ["item_at(item, table)", not on_tray(item)]
    tags: [service]
    phrases: ["serve the {item} to {table}", "bring the {item} to {table}", "put the {item} down"]

  - name: raise_tray
    description: Raises the tray lift so guests can reach the tray.
    parameters:
      height: {type: float, min: 50, max: 110, default: 75, description: centimetres above the floor}
    effects: [tray_raised]
    tags: [body]
    phrases: ["raise the tray", "lift the tray up"]

  - name: lower_tray
    description: Lowers the tray lift for driving.
    preconditions: [tray_raised]
    effects: [not tray_raised]
    tags: [body]
    phrases: ["lower the tray", "bring the tray down"]

  - name: clear_table
    description: Collects the dirty plates and glasses from a table into the robot's dish bin.
    parameters:
      table: table
    preconditions: [robot_at(table), dirty(table), not bin_full]
    effects: [not dirty(table), bin_full]
    tags: [service]
    phrases: ["clear {table}", "bus {table}"]

  - name: empty_bin
    description: Empties the dish bin at the dish return.
    preconditions: [robot_at(dish_return), bin_full]
    effects: [not bin_full]
    tags: [service]
    phrases: ["empty the bin", "drop off the dirty dishes"]

  - name: seat_party
    description: Leads a waiting party of guests to a free, clean table.
    parameters:
      party: party
      table: table
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), "party_at(party, from)", not occupied(table), not dirty(table), not tray_raised, from != table]
    effects: ["party_at(party, table)", occupied(table), robot_at(table), not robot_at(from), "not party_at(party, from)"]
    tags: [hosting]
    phrases: ["seat the {party} at {table}", "show the {party} to {table}"]

  - name: take_order
    description: Takes the order of the guests at a table on the touch screen and sends it to the kitchen.
    parameters:
      table: table
    preconditions: [robot_at(table), occupied(table)]
    effects: [order_taken(table)]
    tags: [hosting]
    phrases: ["take the order at {table}", "take {table}'s order"]

  - name: collect_payment
    description: Presents the bill on the screen at a table and takes the guests' card payment.
    parameters:
      table: table
    preconditions: [robot_at(table), occupied(table)]
    effects: [bill_paid(table)]
    tags: [hosting]
    phrases: ["collect payment at {table}", "cash out {table}"]

  - name: say
    description: Says a message aloud through the speaker.
    parameters:
      message: {type: text, description: the words to say}
    effects: [said(message)]
    tags: [speech]
    phrases: ["say {message}", "announce {message}", "tell the guests {message}"]

  - name: show_message
    description: Shows a message on the robot's head screen.
    parameters:
      message: {type: text, description: the text to show}
    effects: [displayed(message)]
    tags: [speech]
    phrases: ["show {message} on your screen", "display {message}"]

  - name: play_tune
    description: Plays a short tune on the speaker.
    parameters:
      tune: {type: text, choices: [birthday, chime, fanfare], description: which tune}
    effects: [played(tune)]
    tags: [speech]
    phrases: ["play the {tune}", "play the {tune} song"]

  - name: turn_on_lights
    description: Switches the LED light ring on.
    parameters:
      colour: {type: text, choices: [white, amber, blue], default: white, description: colour of the light ring}
    effects: [lights_on]
    tags: [body]
    phrases: ["turn on your lights", "switch the lights on"]

  - name: turn_off_lights
    description: Switches the LED light ring off.
    effects: [not lights_on]
    tags: [body]
    phrases: ["turn off your lights", "switch the lights off"]

  - name: set_warmer
    description: Sets the temperature of the warming drawer under the tray.
    parameters:
      temperature: {type: int, min: 30, max: 80, description: degrees Celsius}
    effects: [warmer_at(temperature)]
    tags: [body]
    phrases: ["set the warmer to {temperature} degrees"]

  - name: wait
    description: Waits where it is for a number of minutes.
    parameters:
      minutes: {type: float, min: 0, exclusive_min: true, max: 30, description: minutes}
    effects: [waited(minutes)]
    tags: [timing]
    phrases: ["wait {minutes} minutes", "hold on for {minutes} minutes"]

  - name: charge_battery
    description: Charges the battery on the charging dock.
    parameters:
      at: {type: dock, planning_only: true}
    preconditions: [robot_at(at)]
    effects: [battery_charged]
    tags: [energy]
    phrases: ["charge your battery", "recharge"]

world:
  objects:
    host_stand: {type: station, aliases: [entrance, host stand]}
    kitchen_pass: {type: station, aliases: [pass, kitchen]}
    bar: {type: station}
    dish_return: {type: station, aliases: [dish pit]}
    charging_dock: {type: dock, aliases: [dock, charger]}
    table_1: {type: table, attributes: {size: small, area: window}}
    table_2: {type: table, attributes: {size: large, area: window}}
    table_3: {type: table, attributes: {size: small, area: patio}}
    table_4: {type: table, attributes: {size: large, area: booth}}
    table_5: {type: table, attributes: {size: small, area: booth}}
    table_6: {type: table, attributes: {size: large, area: patio}}
    garcia_party: {type: party, aliases: [garcias, garcia party], attributes: {guests: "4"}}
    lee_party: {type: party, aliases: [lees, lee party], attributes: {guests: "2"}}
    tomato_soup: {type: dish, aliases: [soup], attributes: {kind: soup, table: table_4}}
    burger: {type: dish, attributes: {kind: burger, table: table_4}}
    margherita_pizza: {type: dish, aliases: [pizza, margherita], attributes: {kind: pizza, table: table_2}}
    large_salad: {type: dish, aliases: [salad], attributes: {kind: salad, size: large, table: table_2}}
    small_salad: {type: dish, aliases: [salad], attributes: {kind: salad, size: small, table: table_5}}
    cheesecake: {type: dish, aliases: [dessert], attributes: {kind: cake, table: table_5}}
    red_wine: {type: drink, aliases: [wine, glass of red], attributes: {kind: wine, colour: red, table: table_2}}
    white_wine: {type: drink, aliases: [wine, glass of white], attributes: {kind: wine, colour: white, table: table_2}}
    lemonade: {type: drink, attributes: {kind: lemonade, table: table_4}}
    latte_1: {type: drink, aliases: [latte], attributes: {kind: coffee, milk: oat, table: table_4}}
    latte_2: {type: drink, aliases: [latte], attributes: {kind: coffee, milk: whole, table: table_4}}
    cola: {type: drink, aliases: [coke], attributes: {kind: soda, table: table_5}}
    espresso: {type: drink, aliases: [coffee], attributes: {kind: coffee, table: table_5}}
    sparkling_water: {type: drink, aliases: [water, fizzy water], attributes: {kind: water, table: table_5}}
  facts:
    - robot_at(kitchen_pass)
    - party_at(garcia_party, host_stand)
    - party_at(lee_party, host_stand)
    - occupied(table_2)
    - occupied(table_4)
    - occupied(table_5)
    - dirty(table_3)
    - dirty(table_6)
    - item_at(tomato_soup, kitchen_pass)
    - item_at(burger, kitchen_pass)
    - item_at(margherita_pizza, kitchen_pass)
    - item_at(large_salad, kitchen_pass)
    - item_at(small_salad, kitchen_pass)
    - item_at(cheesecake, kitchen_pass)
    - item_at(red_wine, bar)
    - item_at(white_wine, bar)
    - item_at(lemonade, bar)
    - item_at(latte_1, bar)
    - item_at(latte_2, bar)
    - item_at(cola, bar)
    - item_at(espresso, bar)
    - item_at(sparkling_water, bar)
