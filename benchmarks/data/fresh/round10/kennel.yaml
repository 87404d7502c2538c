# A kennel hand robot for a dog boarding kennel with a grooming parlour: it drives between the
# reception, the kitchen, the parlour, the exercise yard, the van and the dog runs, walks dogs on
# a lead, fills and serves food bowls, grooms, photographs dogs for their owners, prints receipts,
# makes announcements and hands boarders back to their owners at reception.
name: kennel
description: A kennel robot that walks dogs on a lead, feeds them, grooms them, takes their photos, prints receipts and hands dogs back to their owners.

types:
  place: {parent: object, description: "a room or area of the kennel, or the van"}
  run: {parent: place, description: a dog run (a pen) where boarders stay}
  dog: {parent: object, description: a boarding dog}
  owner: {parent: object, description: a person who owns a boarding dog}
  item: {parent: object, description: a thing the robot can carry in its gripper}
  bowl: {parent: item, description: a food bowl}
  lead: {parent: item, description: a dog lead (leash)}
  food: {parent: item, description: a bag or tub of dog food}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  dog_in: {args: [dog, place], description: the dog is in the place}
  item_at: {args: [item, place], description: the item is at the place}
  holding: {args: [item], description: the robot holds the item in its gripper}
  gripper_empty: {description: the robot's gripper holds nothing}
  arm_raised: {description: the robot's camera arm is raised}
  light_on: {description: the robot's light is switched on}
  dirty: {args: [bowl], description: the bowl is dirty}
  filled_with: {args: [bowl, food], description: the bowl is filled with the food}
  has_food: {args: [bowl], description: the bowl has food in it}
  portion: {args: [bowl, int], description: the bowl holds that many grams of food}
  suits: {args: [food, dog], description: the food is on the dog's diet plan}
  fed: {args: [dog], description: the dog has been fed}
  groomed: {args: [dog, text], description: the dog has had the grooming service}
  photo_of: {args: [dog], description: the robot has taken a photo of the dog}
  receipt_printed: {args: [owner], description: a receipt for the owner has been printed}
  announced: {args: [text], description: the robot has said the message aloud}
  owner_waiting: {args: [owner], description: the owner is waiting at reception}
  belongs_to: {args: [dog, owner], description: the dog belongs to the owner}
  returned_to: {args: [dog, owner], description: the dog has been handed back to its owner}

constants:
  reception: place
  kitchen: place
  grooming_parlour: place

capabilities:
  - name: go_to
    description: Drives the robot to a place. The camera arm must be lowered while driving.
    parameters:
      destination: place
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), not arm_raised, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 1
    tags: [locomotion]
    invoke: {ros_action: kennel/go_to}
    phrases: ["go to the {destination}", "drive to the {destination}", "head over to the {destination}"]

  - name: walk_dog
    description: Walks a dog on the lead the robot holds from where they both are to another place.
    parameters:
      dog: dog
      destination: place
      lead: {type: lead, planning_only: true, description: the lead in the robot's gripper}
      from: {type: place, planning_only: true}
    preconditions: [holding(lead), robot_at(from), "dog_in(dog, from)", not arm_raised, from != destination]
    effects: ["dog_in(dog, destination)", "not dog_in(dog, from)", robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [locomotion, dogs]
    invoke: {ros_action: kennel/walk_dog}
    phrases: ["walk {dog} to the {destination}", "lead {dog} to the {destination}", "take {dog} out to the {destination}"]

  - name: pick_up
    description: Picks up an item at the robot's place with the gripper.
    parameters:
      item: item
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_at(item, at)", gripper_empty]
    effects: [holding(item), not gripper_empty, "not item_at(item, at)"]
    tags: [manipulation]
    invoke: {ros_action: kennel/pick_up}
    phrases: ["pick up the {item}", "grab the {item}", "fetch the {item}"]

  - name: put_down
    description: Puts the held item down at the robot's place.
    parameters:
      item: item
      place: place
    preconditions: [holding(item), robot_at(place)]
    effects: ["item_at(item, place)", gripper_empty, not holding(item)]
    tags: [manipulation]
    invoke: {ros_action: kennel/put_down}
    phrases: ["put the {item} in the {place}", "leave the {item} in the {place}", "put down the {item}"]

  - name: fill_bowl
    description: Fills the clean, empty bowl the robot holds with food from a bag at the robot's place.
    parameters:
      bowl: bowl
      food: food
      grams: {type: int, min: 50, max: 1000, default: 200, description: grams}
      at: {type: place, planning_only: true}
    preconditions: [holding(bowl), not dirty(bowl), not has_food(bowl), robot_at(at), "item_at(food, at)"]
    effects: ["filled_with(bowl, food)", "portion(bowl, grams)", has_food(bowl)]
    tags: [feeding]
    invoke: {ros_action: kennel/fill_bowl}
    phrases: ["fill the {bowl} with {food}", "put {grams} grams of {food} in the {bowl}"]

  - name: feed_dog
    description: Sets the filled bowl the robot holds down in front of a dog whose diet allows the food; the dog eats and leaves the bowl empty and dirty.
    parameters:
      dog: dog
      bowl: {type: bowl, planning_only: true, description: the filled bowl in the gripper}
      food: {type: food, planning_only: true}
      at: {type: place, planning_only: true}
    preconditions: [holding(bowl), "filled_with(bowl, food)", "suits(food, dog)", robot_at(at), "dog_in(dog, at)"]
    effects: [fed(dog), "item_at(bowl, at)", gripper_empty, not holding(bowl), "not filled_with(bowl, food)", not has_food(bowl), dirty(bowl)]
    tags: [feeding, dogs]
    invoke: {ros_action: kennel/feed_dog}
    phrases: ["feed {dog}", "give {dog} its dinner"]

  - name: groom_dog
    description: Grooms a dog that is in the grooming parlour with one service.
    parameters:
      dog: dog
      service: {type: text, choices: [bath, brush, trim, nails], description: the grooming service}
    preconditions: [robot_at(grooming_parlour), "dog_in(dog, grooming_parlour)"]
    effects: ["groomed(dog, service)"]
    tags: [grooming, dogs]
    invoke: {ros_action: kennel/groom}
    phrases: ["groom {dog}", "give {dog} a {service}"]

  - name: take_photo
    description: Raises the camera arm and takes a photo of a dog at the robot's place; the light must be on.
    parameters:
      dog: dog
      at: {type: place, planning_only: true}
    preconditions: [light_on, robot_at(at), "dog_in(dog, at)"]
    effects: [photo_of(dog), arm_raised]
    tags: [camera, dogs]
    invoke: {ros_action: kennel/take_photo}
    phrases: ["take a photo of {dog}", "photograph {dog}", "snap a picture of {dog}"]

  - name: lower_arm
    description: Lowers and stows the camera arm.
    effects: [not arm_raised]
    tags: [camera]
    invoke: {ros_action: kennel/lower_arm}
    phrases: ["lower your arm", "put your arm down", "stow your arm"]

  - name: switch_on_light
    description: Switches the robot's light on.
    effects: [light_on]
    tags: [camera]
    invoke: {ros_service: kennel/light_on}
    phrases: ["switch on your light", "turn the light on"]

  - name: switch_off_light
    description: Switches the robot's light off.
    effects: [not light_on]
    tags: [camera]
    invoke: {ros_service: kennel/light_off}
    phrases: ["switch off your light", "turn the light off"]

  - name: print_receipt
    description: Prints a receipt for an owner on the reception printer.
    parameters:
      owner: owner
    preconditions: [robot_at(reception)]
    effects: [receipt_printed(owner)]
    tags: [office]
    invoke: {ros_service: kennel/print_receipt}
    phrases: ["print a receipt for {owner}", "print {owner} a receipt"]

  - name: announce
    description: Says a message aloud through the robot's speaker.
    parameters:
      message: {type: text, description: the words to say}
    effects: [announced(message)]
    tags: [speech]
    invoke: {ros_service: kennel/say}
    phrases: ["say {message}", "announce {message}"]

  - name: hand_over_dog
    description: Hands a dog at reception back to its owner, who must be waiting there.
    parameters:
      dog: dog
      owner: owner
    preconditions: [robot_at(reception), "dog_in(dog, reception)", owner_waiting(owner), "belongs_to(dog, owner)"]
    effects: ["returned_to(dog, owner)", "not dog_in(dog, reception)"]
    tags: [office, dogs]
    invoke: {ros_action: kennel/hand_over}
    phrases: ["hand {dog} over to {owner}", "return {dog} to {owner}", "give {dog} back to {owner}"]

world:
  objects:
    reception: {type: place, aliases: [front desk, reception desk, lobby]}
    kitchen: {type: place, aliases: [feed room, food prep room]}
    grooming_parlour: {type: place, aliases: [parlour, grooming room, grooming table, salon]}
    yard: {type: place, aliases: [exercise yard, play yard]}
    van: {type: place, aliases: [dog van, transport van]}
    run_1: {type: run, aliases: [pen 1], attributes: {size: medium}}
    run_2: {type: run, aliases: [pen 2], attributes: {size: small}}
    run_3: {type: run, aliases: [pen 3], attributes: {size: large}}
    run_4: {type: run, aliases: [pen 4], attributes: {size: large}}
    run_5: {type: run, aliases: [pen 5], attributes: {size: large}}
    run_6: {type: run, aliases: [pen 6], attributes: {size: small}}
    rex: {type: dog, attributes: {breed: german shepherd, size: large, colour: black, owner: mr_okafor}}
    max: {type: dog, attributes: {breed: labrador, size: large, colour: yellow, owner: mr_okafor}}
    bella: {type: dog, attributes: {breed: beagle, size: medium, colour: tan, owner: mrs_patel}}
    biscuit: {type: dog, attributes: {breed: dachshund, size: small, colour: brown, owner: mrs_patel}}
    pepper: {type: dog, attributes: {breed: poodle, size: small, colour: grey, owner: ms_lindqvist}}
    luna: {type: dog, attributes: {breed: husky, size: large, colour: grey, owner: dr_reyes}}
    ziggy: {type: dog, attributes: {breed: terrier, size: small, colour: white, owner: dr_reyes}}
    mr_okafor: {type: owner, aliases: [okafor]}
    mrs_patel: {type: owner, aliases: [patel]}
    ms_lindqvist: {type: owner, aliases: [lindqvist]}
    dr_reyes: {type: owner, aliases: [reyes, doctor reyes]}
    bowl_1: {type: bowl, aliases: [dish], attributes: {colour: red, material: plastic}}
    bowl_2: {type: bowl, aliases: [dish], attributes: {colour: blue, material: plastic}}
    bowl_3: {type: bowl, aliases: [dish], attributes: {colour: green, material: plastic}}
    bowl_4: {type: bowl, aliases: [dish], attributes: {colour: silver, material: steel}}
    bowl_5: {type: bowl, aliases: [dish], attributes: {colour: red, material: ceramic}}
    bowl_6: {type: bowl, aliases: [dish], attributes: {colour: yellow, material: plastic}}
    red_lead: {type: lead, aliases: [leash], attributes: {colour: red, length: short}}
    blue_lead: {type: lead, aliases: [leash], attributes: {colour: blue, length: long}}
    black_lead: {type: lead, aliases: [leash, retractable lead], attributes: {colour: black, length: short}}
    kibble: {type: food, aliases: [dry food], attributes: {kind: dry}}
    wet_food: {type: food, aliases: [tinned food, canned food, meat], attributes: {kind: wet}}
    grain_free_food: {type: food, aliases: [grain-free food, grain free food, hypoallergenic food], attributes: {kind: grain-free}}
  facts:
    - robot_at(reception)
    - gripper_empty
    - "dog_in(bella, run_1)"
    - "dog_in(biscuit, run_1)"
    - "dog_in(pepper, run_2)"
    - "dog_in(rex, run_3)"
    - "dog_in(max, run_4)"
    - "dog_in(luna, run_5)"
    - "dog_in(ziggy, grooming_parlour)"
    - "item_at(red_lead, reception)"
    - "item_at(blue_lead, reception)"
    - "item_at(black_lead, reception)"
    - "item_at(bowl_1, kitchen)"
    - "item_at(bowl_2, kitchen)"
    - "item_at(bowl_3, kitchen)"
    - "item_at(bowl_4, run_3)"
    - "item_at(bowl_5, run_5)"
    - "item_at(bowl_6, kitchen)"
    - dirty(bowl_3)
    - dirty(bowl_5)
    - "item_at(kibble, kitchen)"
    - "item_at(wet_food, kitchen)"
    - "item_at(grain_free_food, kitchen)"
    - "suits(kibble, rex)"
    - "suits(kibble, max)"
    - "suits(kibble, bella)"
    - "suits(wet_food, biscuit)"
    - "suits(wet_food, ziggy)"
    - "suits(grain_free_food, pepper)"
    - "suits(grain_free_food, luna)"
    - "belongs_to(rex, mr_okafor)"
    - "belongs_to(max, mr_okafor)"
    - "belongs_to(bella, mrs_patel)"
    - "belongs_to(biscuit, mrs_patel)"
    - "belongs_to(pepper, ms_lindqvist)"
    - "belongs_to(luna, dr_reyes)"
    - "belongs_to(ziggy, dr_reyes)"
    - owner_waiting(mr_okafor)
    - owner_waiting(mrs_patel)
