# A flower-shop robot: a wheeled base with one arm and a gripper, a ring light on its head for
# product photos, and a pen holder. It drives between the shop's stations, carries one thing at
# a time, arranges stems into bouquets and vases, ties ribbons, wraps bouquets, writes gift
# cards, packs delivery crates, hands orders to customers and sets the cold room's thermostat.
# The arm stays up after any handling and must be lowered (folded) before the base may drive.
name: florist
description: A flower shop robot that drives between stations, carries stems, vases, bouquets and cards, arranges and wraps bouquets, writes cards, packs delivery crates and serves customers.

types:
  place: {parent: object, description: a station in the shop the robot can drive to}
  item: {parent: object, description: something the robot can carry with its gripper}
  stem: {parent: item, description: a single cut flower or sprig of greenery}
  holder: {parent: item, description: something stems can be arranged in}
  bouquet: {parent: holder, description: a hand-tied bunch of flowers}
  vase: {parent: holder, description: a vase for a display arrangement}
  card: {parent: item, description: a small gift card that goes with an order}
  ribbon: {parent: item, description: a reel of ribbon}
  crate: {parent: object, description: a delivery crate that orders are packed into}
  customer: {parent: object, description: a person being served in the shop}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  item_at: {args: [item, place], description: the item lies at the place}
  crate_at: {args: [crate, place], description: the crate stands at the place}
  customer_at: {args: [customer, place], description: the customer is waiting at the place}
  holding: {args: [item], description: the robot holds the item in its gripper}
  gripper_empty: {description: the robot's gripper holds nothing}
  arm_raised: {description: the robot's arm is up and unfolded; it must be lowered before driving}
  light_on: {description: the robot's ring light is on}
  arranged_in: {args: [stem, holder], description: the stem has been arranged in the bouquet or vase}
  tied_with: {args: [bouquet, ribbon], description: the bouquet is tied with the ribbon}
  wrapped_in: {args: [bouquet, text], description: the bouquet is wrapped in that kind of paper}
  card_says: {args: [card, text], description: the card has the message written on it}
  photographed: {args: [item], description: a photo of the item has been taken}
  in_crate: {args: [item, crate], description: the item is packed in the delivery crate}
  given_to: {args: [item, customer], description: the item has been handed to the customer}
  cold_room_temp: {args: [int], description: the cold room thermostat is set to that many degrees Celsius}

constants:
  cold_room: place

capabilities:
  - name: drive_to
    description: Drives the robot's base to a station in the shop. The arm must be lowered first.
    parameters:
      destination: place
      speed: {type: float, min: 0.1, max: 1.0, default: 0.4, description: metres per second}
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), not arm_raised, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [base]
    phrases: ["drive to the {destination}", "go to the {destination}", "roll over to the {destination}"]

  - name: lower_arm
    description: Lowers and folds the arm against the robot's body so that the base may drive.
    effects: [not arm_raised]
    tags: [arm]
    phrases: ["lower your arm", "fold your arm", "tuck your arm in"]

  - name: light_up
    description: Switches on the ring light; photos need it.
    effects: [light_on]
    tags: [camera]
    phrases: ["switch on your light", "turn your light on"]

  - name: light_down
    description: Switches off the ring light.
    effects: [not light_on]
    tags: [camera]
    phrases: ["switch off your light", "turn your light off"]

  - name: pick_up
    description: Picks up an item at the robot's station with the gripper; raises the arm.
    parameters:
      item: item
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_at(item, at)", gripper_empty]
    effects: [holding(item), not gripper_empty, "not item_at(item, at)", arm_raised]
    tags: [arm]
    phrases: ["pick up the {item}", "grab the {item}", "take the {item}"]

  - name: set_down
    description: Sets the held item down at the robot's station.
    parameters:
      item: item
      spot: place
    preconditions: [holding(item), robot_at(spot)]
    effects: ["item_at(item, spot)", gripper_empty, not holding(item), arm_raised]
    tags: [arm]
    phrases: ["put the {item} on the {spot}", "set the {item} down at the {spot}", "leave the {item} at the {spot}"]

  - name: arrange_stem
    description: Arranges a held stem into a bouquet or a vase standing at the robot's station.
    parameters:
      stem: stem
      holder: holder
      at: {type: place, planning_only: true}
    preconditions: [holding(stem), robot_at(at), "item_at(holder, at)"]
    effects: ["arranged_in(stem, holder)", gripper_empty, not holding(stem), arm_raised]
    tags: [arranging]
    phrases: ["add the {stem} to the {holder}", "arrange the {stem} in the {holder}", "put the {stem} in the {holder}"]

  - name: tie_ribbon
    description: Ties a ribbon around a bouquet; the bouquet and the ribbon reel must both be at the robot's station and the gripper free.
    parameters:
      bouquet: bouquet
      ribbon: ribbon
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_at(bouquet, at)", "item_at(ribbon, at)", gripper_empty]
    effects: ["tied_with(bouquet, ribbon)", arm_raised]
    tags: [arranging]
    phrases: ["tie the {ribbon} around the {bouquet}", "tie the {bouquet} with the {ribbon}"]

  - name: wrap_bouquet
    description: Wraps a bouquet at the robot's station in paper.
    parameters:
      bouquet: bouquet
      paper: {type: text, choices: [kraft, tissue, cellophane], default: kraft, description: the wrapping paper}
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_at(bouquet, at)", gripper_empty]
    effects: ["wrapped_in(bouquet, paper)", arm_raised]
    tags: [arranging]
    phrases: ["wrap the {bouquet} in {paper}", "wrap the {bouquet} in {paper} paper"]

  - name: write_card
    description: Writes a message by hand on a gift card lying at the robot's station.
    parameters:
      card: card
      message: {type: text, description: "the words to write, exactly as given"}
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_at(card, at)", gripper_empty]
    effects: ["card_says(card, message)", arm_raised]
    tags: [cards]
    phrases: ["write {message} on the {card}", "write the {card} saying {message}"]

  - name: take_photo
    description: Takes a photo of an item at the robot's station for the shop's website; needs the ring light on.
    parameters:
      item: item
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_at(item, at)", light_on]
    effects: [photographed(item)]
    tags: [camera]
    phrases: ["take a photo of the {item}", "photograph the {item}", "snap the {item}"]

  - name: pack_crate
    description: Packs the held item into a delivery crate at the robot's station.
    parameters:
      item: item
      crate: crate
      at: {type: place, planning_only: true}
    preconditions: [holding(item), robot_at(at), "crate_at(crate, at)"]
    effects: ["in_crate(item, crate)", gripper_empty, not holding(item), arm_raised]
    tags: [delivery]
    phrases: ["pack the {item} into the {crate}", "load the {item} into the {crate}"]

  - name: hand_over
    description: Hands the held item to a customer waiting at the robot's station.
    parameters:
      item: item
      customer: customer
      at: {type: place, planning_only: true}
    preconditions: [holding(item), robot_at(at), "customer_at(customer, at)"]
    effects: ["given_to(item, customer)", gripper_empty, not holding(item), arm_raised]
    tags: [service]
    phrases: ["give the {item} to {customer}", "hand the {item} to {customer}"]

  - name: set_cold_room
    description: Sets the cold room thermostat; the robot must be in the cold room.
    parameters:
      temperature: {type: int, min: 1, max: 10, description: degrees Celsius}
    preconditions: [robot_at(cold_room)]
    effects: [cold_room_temp(temperature)]
    tags: [climate]
    phrases: ["set the cold room to {temperature} degrees", "set the thermostat to {temperature} degrees"]

world:
  objects:
    counter: {type: place, aliases: [till, front counter]}
    workbench: {type: place, aliases: [bench, work table]}
    cold_room: {type: place, aliases: [cooler, fridge]}
    delivery_bay: {type: place, aliases: [loading bay, back door]}
    window_display: {type: place, aliases: [window, shop window]}
    entrance: {type: place, aliases: [front door, door]}
    red_rose: {type: stem, attributes: {kind: rose, colour: red}}
    white_rose: {type: stem, attributes: {kind: rose, colour: white}}
    yellow_tulip: {type: stem, attributes: {kind: tulip, colour: yellow}}
    purple_tulip: {type: stem, attributes: {kind: tulip, colour: purple}}
    white_lily: {type: stem, attributes: {kind: lily, colour: white}}
    peony: {type: stem, attributes: {kind: peony, colour: pink}}
    sunflower: {type: stem, attributes: {kind: sunflower, colour: yellow}}
    eucalyptus: {type: stem, aliases: [greenery, foliage], attributes: {kind: eucalyptus, colour: green}}
    bouquet_1: {type: bouquet, attributes: {size: large, customer: ines}}
    bouquet_2: {type: bouquet, attributes: {size: small, customer: tom}}
    bouquet_3: {type: bouquet, attributes: {size: medium}, description: the display bouquet}
    glass_vase: {type: vase, attributes: {material: glass}}
    blue_vase: {type: vase, attributes: {colour: blue, material: ceramic}}
    grey_vase: {type: vase, attributes: {colour: grey, material: ceramic}}
    birthday_card: {type: card, attributes: {design: birthday}}
    sympathy_card: {type: card, attributes: {design: sympathy}}
    plain_card: {type: card, attributes: {design: plain}}
    red_ribbon: {type: ribbon, attributes: {colour: red}}
    gold_ribbon: {type: ribbon, attributes: {colour: gold}}
    white_ribbon: {type: ribbon, attributes: {colour: white}}
    crate_1: {type: crate, attributes: {size: large}}
    crate_2: {type: crate, attributes: {size: small}}
    crate_3: {type: crate, attributes: {size: small}}
    ines: {type: customer, aliases: [Ines Moreau]}
    tom: {type: customer, aliases: [Tom Hale]}
    mrs_patel: {type: customer, aliases: [Mrs Patel, Mrs. Patel]}
  facts:
    - robot_at(workbench)
    - gripper_empty
    - cold_room_temp(6)
    - "item_at(red_rose, cold_room)"
    - "item_at(white_rose, cold_room)"
    - "item_at(yellow_tulip, cold_room)"
    - "item_at(white_lily, cold_room)"
    - "item_at(peony, cold_room)"
    - "item_at(purple_tulip, workbench)"
    - "item_at(sunflower, workbench)"
    - "item_at(eucalyptus, workbench)"
    - "item_at(bouquet_1, workbench)"
    - "item_at(bouquet_2, workbench)"
    - "item_at(bouquet_3, window_display)"
    - "item_at(glass_vase, window_display)"
    - "item_at(blue_vase, counter)"
    - "item_at(grey_vase, counter)"
    - "item_at(birthday_card, counter)"
    - "item_at(sympathy_card, counter)"
    - "item_at(plain_card, workbench)"
    - "item_at(red_ribbon, workbench)"
    - "item_at(gold_ribbon, workbench)"
    - "item_at(white_ribbon, workbench)"
    - "crate_at(crate_1, delivery_bay)"
    - "crate_at(crate_2, delivery_bay)"
    - "crate_at(crate_3, delivery_bay)"
    - "customer_at(ines, counter)"
    - "customer_at(tom, counter)"
    - "customer_at(mrs_patel, entrance)"
