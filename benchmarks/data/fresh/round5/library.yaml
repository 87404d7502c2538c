# A public library robot: a tall shelving base with a raisable mast and a book gripper, a
# barcode scanner, its own returns bin, a reading lamp, a small screen and a speaker. It drives
# between the stacks (numbered aisles with numbered shelves), the returns desk, the reading room
# and the children's corner. The base only drives with the mast lowered; shelf work needs the
# mast raised. A returned book must be checked in before it goes back on a shelf.
name: library
description: A public library robot that drives between the aisles, the returns desk and the reading rooms, shelves and fetches books, checks them in and out, scans shelves for misplaced books, reserves books, and makes announcements and notices.

types:
  place: {description: a place in the library the robot can drive to}
  aisle: {parent: place, description: an aisle of the stacks}
  desk: {parent: place, description: a service desk}
  room: {parent: place, description: a room or corner for readers}
  shelf: {description: a shelf inside an aisle}
  book: {description: a library book}
  member: {description: a library member with a card}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  shelf_in: {args: [shelf, aisle], description: the shelf is in the aisle}
  on_shelf: {args: [book, shelf], description: the book stands on the shelf}
  book_at: {args: [book, place], description: the book lies at the place (on a desk or table there)}
  holding: {args: [book], description: the robot's gripper holds the book}
  gripper_empty: {description: the robot's book gripper holds nothing}
  mast_raised: {description: the robot's shelving mast is raised to reach the shelves}
  lamp_on: {description: the robot's reading lamp is on}
  returns_bin_empty: {description: the robot's own returns bin is empty}
  checked_in: {args: [book], description: the book is checked in and can be lent}
  on_loan: {args: [book, member], description: the book is on loan to the member}
  reserved_for: {args: [book, member], description: a hold is placed on the book for the member}
  shelf_audited: {args: [shelf], description: the shelf's barcodes were scanned and a report of the misplaced books on it was made}
  closing_announced: {args: [int], description: closing time was announced with this many minutes to go}
  said: {args: [text], description: the robot has said the message over its speaker}
  notice_posted: {args: [text, place], description: a notice with this wording is up on the noticeboard at the place}
  noise_warning_given: {args: [place], description: a noise warning was given in the place}

capabilities:
  - name: drive_to
    description: Drives the shelving base to a place in the library; the mast must be lowered first.
    parameters:
      destination: place
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), not mast_raised, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [locomotion]
    phrases: ["go to {destination}", "drive to {destination}", "move to {destination}"]

  - name: raise_mast
    description: Raises the shelving mast so the gripper reaches the shelves.
    preconditions: [not mast_raised]
    effects: [mast_raised]
    tags: [mast]
    phrases: ["raise the mast", "extend the mast", "put the mast up"]

  - name: lower_mast
    description: Lowers the shelving mast so the base can drive safely.
    preconditions: [mast_raised]
    effects: [not mast_raised]
    tags: [mast]
    phrases: ["lower the mast", "retract the mast", "put the mast down"]

  - name: take_from_shelf
    description: Takes a book off a shelf in the aisle where the robot is, with the mast raised and an empty gripper.
    parameters:
      book: book
      shelf: shelf
      at: {type: aisle, planning_only: true}
    preconditions: [robot_at(at), "shelf_in(shelf, at)", "on_shelf(book, shelf)", mast_raised, gripper_empty]
    effects: [holding(book), not gripper_empty, "not on_shelf(book, shelf)"]
    tags: [manipulation]
    phrases: ["take {book} off {shelf}", "get {book} from {shelf}", "fetch {book} from {shelf}"]

  - name: put_on_shelf
    description: Puts the held book on a shelf in the aisle where the robot is; the mast must be raised and the book checked in.
    parameters:
      book: book
      shelf: shelf
      at: {type: aisle, planning_only: true}
    preconditions: [holding(book), robot_at(at), "shelf_in(shelf, at)", mast_raised, checked_in(book)]
    effects: ["on_shelf(book, shelf)", gripper_empty, not holding(book)]
    tags: [manipulation]
    phrases: ["put {book} on {shelf}", "place {book} on {shelf}", "return {book} to {shelf}"]

  - name: pick_up_book
    description: Picks up a book lying at the robot's place (on a desk, a table or the floor).
    parameters:
      book: book
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "book_at(book, at)", gripper_empty]
    effects: [holding(book), not gripper_empty, "not book_at(book, at)"]
    tags: [manipulation]
    phrases: ["pick up {book}", "collect {book}"]

  - name: put_down_book
    description: Puts the held book down at the robot's place.
    parameters:
      book: book
      place: place
    preconditions: [holding(book), robot_at(place)]
    effects: ["book_at(book, place)", gripper_empty, not holding(book)]
    tags: [manipulation]
    phrases: ["put down {book}", "put {book} down in {place}", "leave {book} at {place}"]

  - name: check_in
    description: Scans a returned book's barcode at the returns desk and checks it in, ending the loan.
    parameters:
      book: book
      member: {type: member, planning_only: true, description: the member who had the book}
      at: {type: desk, planning_only: true}
    preconditions: [holding(book), robot_at(at), "on_loan(book, member)"]
    effects: [checked_in(book), "not on_loan(book, member)"]
    tags: [circulation]
    phrases: ["check in {book}", "check {book} in"]

  - name: check_out
    description: Scans a book's barcode at the returns desk and lends it to a member.
    parameters:
      book: book
      member: member
      at: {type: desk, planning_only: true}
    preconditions: [holding(book), robot_at(at), checked_in(book)]
    effects: ["on_loan(book, member)", not checked_in(book)]
    tags: [circulation]
    phrases: ["check out {book} for {member}", "lend {book} to {member}", "issue {book} to {member}"]

  - name: scan_shelf
    description: Scans the barcodes along a shelf with the mast raised and reports the misplaced books on it.
    parameters:
      shelf: shelf
      at: {type: aisle, planning_only: true}
    preconditions: [robot_at(at), "shelf_in(shelf, at)", mast_raised]
    effects: [shelf_audited(shelf)]
    tags: [scanning]
    phrases: ["scan {shelf}", "check {shelf} for misplaced books"]

  - name: reserve_book
    description: Places a hold on a book for a member, shown on the robot's screen.
    parameters:
      book: book
      member: member
    effects: ["reserved_for(book, member)"]
    tags: [circulation]
    phrases: ["reserve {book} for {member}", "set {book} aside for {member}"]

  - name: announce_closing
    description: Announces closing time over the speaker.
    parameters:
      minutes: {type: int, min: 1, max: 120, default: 15, description: minutes until the library closes}
    effects: [closing_announced(minutes)]
    tags: [speech]
    phrases: ["announce closing time", "announce that we close in {minutes} minutes"]

  - name: say
    description: Says a message over the speaker.
    parameters:
      message: {type: text, description: the words to say}
    effects: [said(message)]
    tags: [speech]
    phrases: ["say {message}", "tell everyone {message}"]

  - name: put_up_notice
    description: Prints a notice and pins it to the noticeboard at the robot's place.
    parameters:
      notice: {type: text, description: the wording of the notice}
      place: place
    preconditions: [robot_at(place)]
    effects: ["notice_posted(notice, place)"]
    tags: [notices]
    phrases: ["put up a notice saying {notice}", "post a notice saying {notice}"]

  - name: warn_about_noise
    description: Plays a noise warning over the speaker, asking the people in the area to keep quiet.
    parameters:
      area: place
      tone: {type: text, choices: [gentle, firm], default: gentle, description: how strict the warning sounds}
    preconditions: [robot_at(area)]
    effects: [noise_warning_given(area)]
    tags: [speech]
    phrases: ["give a noise warning in {area}", "warn {area} about the noise"]

  - name: switch_lamp_on
    description: Switches the robot's reading lamp on.
    preconditions: [not lamp_on]
    effects: [lamp_on]
    tags: [lamp]
    phrases: ["switch on the lamp", "turn the lamp on"]

  - name: switch_lamp_off
    description: Switches the robot's reading lamp off.
    preconditions: [lamp_on]
    effects: [not lamp_on]
    tags: [lamp]
    phrases: ["switch off the lamp", "turn the lamp off"]

  - name: empty_returns_bin
    description: Empties the robot's own returns bin onto the returns desk.
    parameters:
      at: {type: desk, planning_only: true}
    preconditions: [robot_at(at)]
    effects: [returns_bin_empty]
    tags: [returns]
    phrases: ["empty the returns bin", "empty the bin"]

world:
  objects:
    aisle_1: {type: aisle, aliases: [fiction aisle], attributes: {section: fiction}}
    aisle_2: {type: aisle, aliases: [reference aisle], attributes: {section: reference}}
    aisle_3: {type: aisle, aliases: [cookery aisle], attributes: {section: cookery}}
    shelf_1: {type: shelf, attributes: {section: fiction, position: top}}
    shelf_2: {type: shelf, attributes: {section: fiction, position: bottom}}
    shelf_3: {type: shelf, attributes: {section: reference, position: top}}
    shelf_4: {type: shelf, attributes: {section: reference, position: bottom}}
    shelf_5: {type: shelf, attributes: {section: cookery, position: top}}
    shelf_6: {type: shelf, attributes: {section: cookery, position: bottom}}
    returns_desk: {type: desk, aliases: [returns desk, desk, returns counter]}
    reading_room: {type: room, aliases: [reading room, quiet room]}
    childrens_corner: {type: room, aliases: ["children's corner", "kids' corner", kids corner]}
    hobbit_1: {type: book, aliases: [hobbit, the hobbit], attributes: {author: J. R. R. Tolkien, format: hardback, colour: green, kind: novel}}
    hobbit_2: {type: book, aliases: [hobbit, the hobbit], attributes: {author: J. R. R. Tolkien, format: paperback, colour: green, kind: novel}}
    middlemarch: {type: book, aliases: [middlemarch], attributes: {author: George Eliot, format: paperback, colour: grey, kind: novel}}
    rebecca: {type: book, aliases: [rebecca], attributes: {author: Daphne du Maurier, format: hardback, colour: black, kind: novel}}
    world_atlas: {type: book, aliases: [atlas, world atlas], attributes: {size: large, colour: blue, kind: atlas}}
    road_atlas: {type: book, aliases: [atlas, road atlas], attributes: {size: small, colour: red, kind: atlas}}
    bread_book: {type: book, aliases: [bread book, baking book], attributes: {author: Paul Hollywood, colour: yellow, kind: cookbook}}
    gruffalo: {type: book, aliases: [gruffalo, the gruffalo], attributes: {size: large, colour: brown, kind: picture book}}
    hungry_caterpillar: {type: book, aliases: [hungry caterpillar, the very hungry caterpillar, caterpillar book], attributes: {size: small, colour: green, kind: picture book}}
    sapiens: {type: book, aliases: [sapiens], attributes: {author: Yuval Noah Harari, format: paperback, colour: white, kind: history}}
    mrs_patel: {type: member, aliases: [mrs patel, anita patel, anita]}
    tom: {type: member, aliases: [tom, tom okafor, mr okafor]}
    ella: {type: member, aliases: [ella, ella brown]}
  facts:
    - robot_at(returns_desk)
    - gripper_empty
    - "shelf_in(shelf_1, aisle_1)"
    - "shelf_in(shelf_2, aisle_1)"
    - "shelf_in(shelf_3, aisle_2)"
    - "shelf_in(shelf_4, aisle_2)"
    - "shelf_in(shelf_5, aisle_3)"
    - "shelf_in(shelf_6, aisle_3)"
    - "on_shelf(hobbit_1, shelf_1)"
    - "on_shelf(middlemarch, shelf_2)"
    - "on_shelf(road_atlas, shelf_3)"
    - "on_shelf(world_atlas, shelf_4)"
    - "on_shelf(bread_book, shelf_5)"
    - "book_at(hobbit_2, returns_desk)"
    - "book_at(rebecca, returns_desk)"
    - "book_at(gruffalo, childrens_corner)"
    - "book_at(hungry_caterpillar, childrens_corner)"
    - checked_in(hobbit_1)
    - checked_in(middlemarch)
    - checked_in(road_atlas)
    - checked_in(world_atlas)
    - checked_in(bread_book)
    - checked_in(gruffalo)
    - checked_in(hungry_caterpillar)
    - "on_loan(hobbit_2, tom)"
    - "on_loan(rebecca, mrs_patel)"
    - "on_loan(sapiens, ella)"
