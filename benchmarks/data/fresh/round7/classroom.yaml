# A primary-school classroom assistant: a small wheeled robot with one arm, a tray it carries
# things on, a projector and a speaker. It drives between the pupils' tables, the reading corner,
# the supplies cupboard, the whiteboard and the door (its arm folded while it drives), hands out
# and collects worksheets, books, tablets and art supplies, waters the class plants, writes on
# the whiteboard, projects slides, runs a countdown timer, opens and closes the window and the
# blinds, reads stories aloud and tells pupils and the teacher things.
name: classroom
description: A classroom assistant robot that drives between the tables, carries things on its tray, hands them out and collects them, waters the plants, writes on the whiteboard, projects slides, runs a timer, opens and closes the window and blinds, reads stories and talks to the class.

types:
  place: {description: a spot in the classroom the robot can drive to}
  table: {parent: place, description: a table the pupils sit at}
  item: {description: something the robot can carry on its tray}
  worksheet: {parent: item, description: a paper worksheet}
  book: {parent: item, description: a book from the class library}
  tablet: {parent: item, description: a class tablet computer}
  art_supply: {parent: item, description: art and craft materials}
  equipment: {parent: item, description: classroom equipment}
  person: {description: someone in the classroom}
  pupil: {parent: person, description: a child in the class}
  teacher: {parent: person, description: the class teacher}
  group: {parent: person, description: a group of people spoken to at once}
  plant: {description: a class plant in a pot}
  opening: {description: the window or the blinds}
  slideshow: {description: a set of slides the projector can show}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  item_at: {args: [item, place], description: the item lies at the place}
  on_tray: {args: [item], description: the item is on the robot's tray}
  has: {args: [person, item], description: the person has been handed the item}
  sits_at: {args: [person, place], description: the person sits at the place}
  plant_at: {args: [plant, place], description: the plant stands at the place}
  opening_at: {args: [opening, place], description: the window or blind is reached from the place}
  opened: {args: [opening], description: "the window is open, or the blinds are up"}
  arm_folded: {description: the robot's arm is folded against its body}
  projector_on: {description: the robot's projector lamp is switched on}
  timer_running: {description: the robot's countdown timer is running}
  countdown_set: {args: [int], description: a countdown of that many minutes has been started on the robot's screen}
  watered: {args: [plant], description: the plant has been watered}
  given_water: {args: [plant, int], description: the plant has been given that many millilitres of water}
  written: {args: [text], description: the text is written on the whiteboard}
  showing: {args: [slideshow], description: the slideshow is projected on the whiteboard}
  heard_story: {args: [book], description: the class has heard the story in the book read aloud}
  told: {args: [person, text], description: the robot has told the person the message}

constants:
  whiteboard: place
  reading_corner: place
  watering_can: equipment

capabilities:
  - name: drive_to
    description: Drives the robot to a place in the classroom; the arm must be folded while driving.
    parameters:
      destination: place
      speed: {type: text, choices: [slow, normal], default: normal, description: how fast to drive}
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), arm_folded, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    tags: [locomotion]
    phrases: ["go to the {destination}", "drive to the {destination}"]

  - name: unfold_arm
    description: Unfolds the robot's arm so it can reach things.
    preconditions: [arm_folded]
    effects: [not arm_folded]
    tags: [arm]
    phrases: ["unfold your arm", "unfold the arm"]

  - name: fold_arm
    description: Folds the robot's arm against its body, as needed before driving.
    preconditions: [not arm_folded]
    effects: [arm_folded]
    tags: [arm]
    phrases: ["fold your arm", "fold the arm away"]

  - name: pick_up
    description: Picks up an item at the robot's place with the arm and puts it on the tray.
    parameters:
      item: item
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_at(item, at)", not arm_folded]
    effects: [on_tray(item), "not item_at(item, at)"]
    tags: [arm, carrying]
    phrases: ["pick up the {item}", "fetch the {item}"]

  - name: put_down
    description: Takes an item off the tray and puts it down at the robot's place.
    parameters:
      item: item
      place: place
    preconditions: [on_tray(item), robot_at(place), not arm_folded]
    effects: ["item_at(item, place)", not on_tray(item)]
    tags: [arm, carrying]
    phrases: ["put the {item} on the {place}", "put down the {item}"]

  - name: hand_out
    description: Hands an item from the tray to a person sitting at the robot's place.
    parameters:
      item: item
      recipient: person
      at: {type: place, planning_only: true}
    preconditions: [on_tray(item), robot_at(at), "sits_at(recipient, at)", not arm_folded]
    effects: ["has(recipient, item)", not on_tray(item)]
    tags: [arm, carrying]
    phrases: ["hand the {item} to {recipient}", "give {recipient} the {item}", "hand out the {item}"]

  - name: collect
    description: Collects an item from a person sitting at the robot's place and puts it on the tray.
    parameters:
      item: item
      holder: person
      at: {type: place, planning_only: true}
    preconditions: ["has(holder, item)", robot_at(at), "sits_at(holder, at)", not arm_folded]
    effects: [on_tray(item), "not has(holder, item)"]
    tags: [arm, carrying]
    phrases: ["collect the {item} from {holder}", "collect the {item}"]

  - name: water_plant
    description: Waters a plant at the robot's place from the watering can on the tray.
    parameters:
      plant: plant
      amount: {type: int, min: 10, max: 1000, default: 200, description: millilitres (ml) of water}
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "plant_at(plant, at)", on_tray(watering_can), not arm_folded]
    effects: [watered(plant), "given_water(plant, amount)"]
    tags: [arm, plants]
    phrases: ["water the {plant}", "water the {plant} with {amount} ml"]

  - name: write_on_board
    description: Writes a text on the whiteboard with the marker in the robot's gripper.
    parameters:
      message: {type: text, description: the text to write}
    preconditions: [robot_at(whiteboard), not arm_folded]
    effects: [written(message)]
    tags: [arm, board]
    phrases: ["write {message} on the board", "write {message} on the whiteboard"]

  - name: project_slides
    description: Projects a slideshow onto the whiteboard with the robot's projector.
    parameters:
      slideshow: slideshow
    preconditions: [projector_on, robot_at(whiteboard)]
    effects: [showing(slideshow)]
    tags: [projector, board]
    phrases: ["project the {slideshow}", "show the {slideshow} on the whiteboard"]

  - name: switch_on_projector
    description: Switches the robot's projector on.
    preconditions: [not projector_on]
    effects: [projector_on]
    tags: [projector]
    phrases: ["switch on your projector", "turn the projector on"]

  - name: switch_off_projector
    description: Switches the robot's projector off.
    preconditions: [projector_on]
    effects: [not projector_on]
    tags: [projector]
    phrases: ["switch off your projector", "turn the projector off"]

  - name: set_timer
    description: Starts a countdown timer of a number of minutes on the robot's screen; it rings at the end.
    parameters:
      minutes: {type: int, min: 1, max: 120, description: minutes}
    preconditions: [not timer_running]
    effects: [timer_running, countdown_set(minutes)]
    tags: [timer]
    phrases: ["set a timer for {minutes} minutes", "set the timer to {minutes} minutes"]

  - name: stop_timer
    description: Stops and resets the countdown timer, also after it has rung.
    parameters:
      minutes: {type: int, min: 1, max: 120, description: the length in minutes of the running countdown}
    preconditions: [timer_running, countdown_set(minutes)]
    effects: [not timer_running, not countdown_set(minutes)]
    tags: [timer]
    phrases: ["stop the timer", "reset the timer"]

  - name: open
    description: Opens the window or raises the blinds, from the place next to them.
    parameters:
      opening: opening
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "opening_at(opening, at)", not arm_folded, not opened(opening)]
    effects: [opened(opening)]
    tags: [arm, room]
    phrases: ["open the {opening}", "pull up the {opening}"]

  - name: close
    description: Closes the window or lowers the blinds, from the place next to them.
    parameters:
      opening: opening
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "opening_at(opening, at)", not arm_folded, opened(opening)]
    effects: [not opened(opening)]
    tags: [arm, room]
    phrases: ["close the {opening}", "pull down the {opening}"]

  - name: read_story
    description: Reads the story in a book on the tray aloud to the class, in the reading corner.
    parameters:
      book: book
    preconditions: [on_tray(book), robot_at(reading_corner)]
    effects: [heard_story(book)]
    tags: [speech, stories]
    phrases: ["read the {book} to the class", "read the {book} aloud"]

  - name: tell
    description: Tells a person or the whole class a message through the speaker.
    parameters:
      listener: person
      message: {type: text, description: the message to say}
      voice: {type: text, choices: [normal, quiet, loud], default: normal, description: how loudly to speak}
    effects: ["told(listener, message)"]
    tags: [speech]
    phrases: ["tell {listener} {message}", "say {message} to {listener}"]

world:
  objects:
    charging_dock: {type: place, aliases: [dock, charger]}
    table_1: {type: table, attributes: {colour: red}}
    table_2: {type: table, attributes: {colour: blue}}
    table_3: {type: table, attributes: {colour: green}}
    table_4: {type: table, attributes: {colour: yellow}}
    reading_corner: {type: place, aliases: [book corner]}
    bookshelf: {type: place, aliases: [bookcase, shelf], description: the bookshelf in the reading corner}
    supplies_cupboard: {type: place, aliases: [cupboard, supply cupboard, stock cupboard]}
    whiteboard: {type: place, aliases: [board]}
    door: {type: place, aliases: [classroom door]}
    teachers_desk: {type: place, aliases: [desk, teacher's desk]}
    windowsill: {type: place, aliases: [window sill, window ledge]}
    ms_patel: {type: teacher, aliases: [Ms Patel, Mrs Patel, miss, teacher, me]}
    whole_class: {type: group, aliases: [class, children, kids]}
    amir: pupil
    bella: pupil
    chloe: pupil
    dev: pupil
    ella: pupil
    finn: pupil
    grace: pupil
    harry: pupil
    isla: pupil
    maths_sheet_1: {type: worksheet, aliases: [maths worksheet, marked worksheet], attributes: {subject: maths, owner: amir}}
    maths_sheet_2: {type: worksheet, aliases: [maths worksheet, marked worksheet], attributes: {subject: maths, owner: bella}}
    maths_sheet_3: {type: worksheet, aliases: [maths worksheet, marked worksheet], attributes: {subject: maths, owner: chloe}}
    spelling_sheet_1: {type: worksheet, aliases: [spelling worksheet, spelling sheet], attributes: {subject: spelling, owner: dev}}
    spelling_sheet_2: {type: worksheet, aliases: [spelling worksheet, spelling sheet], attributes: {subject: spelling, owner: ella}}
    gruffalo: {type: book, aliases: [The Gruffalo], attributes: {author: Julia Donaldson, kind: picture book}}
    room_on_the_broom: {type: book, aliases: [Room on the Broom], attributes: {author: Julia Donaldson, kind: picture book}}
    atlas: {type: book, aliases: [world atlas], attributes: {kind: reference book}}
    tablet_1: {type: tablet, aliases: [iPad], attributes: {colour: red}}
    tablet_2: {type: tablet, aliases: [iPad], attributes: {colour: blue}}
    tablet_3: {type: tablet, aliases: [iPad], attributes: {colour: green}}
    glue_sticks: {type: art_supply, aliases: [glue, glue sticks]}
    paint_pots: {type: art_supply, aliases: [paints, paint pots]}
    crayons: {type: art_supply, aliases: [crayon box, crayons]}
    scissors_1: {type: art_supply, aliases: [scissors], attributes: {size: large}}
    scissors_2: {type: art_supply, aliases: [scissors], attributes: {size: small}}
    watering_can: {type: equipment, aliases: [watering can, can]}
    fern: {type: plant, attributes: {size: small}}
    spider_plant: {type: plant, aliases: [spider plant], attributes: {size: large}}
    cactus: {type: plant, attributes: {size: small}}
    window: {type: opening}
    blinds: {type: opening, aliases: [blind]}
    fractions_slides: {type: slideshow, aliases: [fractions slides, fractions], attributes: {subject: maths}}
    phonics_slides: {type: slideshow, aliases: [phonics slides, phonics], attributes: {subject: phonics}}
    weather_slides: {type: slideshow, aliases: [weather slides], attributes: {subject: geography}}
  facts:
    - robot_at(charging_dock)
    - arm_folded
    - opened(window)
    - "item_at(maths_sheet_1, teachers_desk)"
    - "item_at(maths_sheet_2, teachers_desk)"
    - "item_at(maths_sheet_3, teachers_desk)"
    - "has(dev, spelling_sheet_1)"
    - "has(ella, spelling_sheet_2)"
    - "item_at(gruffalo, bookshelf)"
    - "item_at(room_on_the_broom, bookshelf)"
    - "item_at(atlas, teachers_desk)"
    - "item_at(tablet_1, supplies_cupboard)"
    - "item_at(tablet_2, supplies_cupboard)"
    - "item_at(tablet_3, supplies_cupboard)"
    - "item_at(glue_sticks, supplies_cupboard)"
    - "item_at(paint_pots, supplies_cupboard)"
    - "item_at(scissors_1, supplies_cupboard)"
    - "item_at(scissors_2, table_3)"
    - "item_at(crayons, table_4)"
    - "item_at(watering_can, supplies_cupboard)"
    - "plant_at(fern, windowsill)"
    - "plant_at(spider_plant, reading_corner)"
    - "plant_at(cactus, teachers_desk)"
    - "opening_at(window, windowsill)"
    - "opening_at(blinds, windowsill)"
    - "sits_at(amir, table_1)"
    - "sits_at(bella, table_1)"
    - "sits_at(chloe, table_1)"
    - "sits_at(dev, table_2)"
    - "sits_at(ella, table_2)"
    - "sits_at(finn, table_3)"
    - "sits_at(grace, table_3)"
    - "sits_at(harry, table_4)"
    - "sits_at(isla, table_4)"
    - "sits_at(ms_patel, teachers_desk)"
