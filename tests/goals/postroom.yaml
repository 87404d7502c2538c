# A post room robot written for the interpreter's tests of the kinds of language users bring
# (not a dev-set domain): its own parts (a beacon, a lift arm), what its acts make (a scan log,
# a label), verbs made from nouns (bag, shelve into a pigeonhole), values with units.
name: postroom
description: A post room robot that drives between the sorting table, the pigeonholes, the loading bay and the van, carries parcels and letters, bags them, weighs and labels parcels, uploads its scan log and shows notices.

types:
  spot: {description: somewhere the robot can drive to}
  pigeonhole: {parent: spot, description: a pigeonhole for one person's post}
  bag: {parent: spot, description: a mail bag}
  mail: {description: a parcel or a letter}
  parcel: {parent: mail}
  letter: {parent: mail}
  person: {description: someone post is for}

predicates:
  robot_at: {args: [spot], description: the robot is at the spot}
  mail_at: {args: [mail, spot], description: the post lies at the spot}
  carrying: {args: [mail], description: the robot carries the post}
  hands_free: {description: the robot carries nothing}
  beacon_on: {description: the warning beacon on top of the robot flashes}
  arm_raised: {description: the lift arm is raised}
  weighed: {args: [parcel, float], description: the parcel was weighed at that many kilograms}
  labelled: {args: [parcel, text], description: the parcel carries a label with the text}
  scan_log_uploaded: {description: the log of the day's scans is uploaded to the office}
  notice_shown: {args: [text], description: the robot's screen shows the notice}
  arm_height: {args: [float], description: the lift arm is at that many centimetres}

capabilities:
  - name: drive_to
    description: Drives to a spot with the lift arm down.
    parameters:
      spot: spot
      speed: {type: float, min: 0.1, max: 1.5, default: 0.5, description: speed in metres per second}
      from: {type: spot, planning_only: true}
    preconditions: [robot_at(from), from != spot, not arm_raised]
    effects: [robot_at(spot), not robot_at(from)]
    phrases: ["drive to the {spot}", "go to the {spot}"]

  - name: pick_up
    description: Picks up post at the robot's spot.
    parameters:
      mail: mail
      at: {type: spot, planning_only: true}
    preconditions: [robot_at(at), "mail_at(mail, at)", hands_free]
    effects: [carrying(mail), not hands_free, "not mail_at(mail, at)"]
    phrases: ["pick up the {mail}", "take the {mail}"]

  - name: drop_off
    description: Puts the carried post into a pigeonhole, a bag or onto a spot the robot is at.
    parameters:
      mail: mail
      spot: spot
    preconditions: [carrying(mail), robot_at(spot)]
    effects: ["mail_at(mail, spot)", hands_free, not carrying(mail)]
    phrases: ["put the {mail} in the {spot}", "drop the {mail} off at the {spot}"]

  - name: raise_arm
    description: Raises the lift arm to a height.
    parameters:
      height: {type: float, min: 20, max: 120, default: 80, description: height in centimetres}
    effects: [arm_raised, "arm_height(height)"]
    phrases: ["raise the arm", "lift the arm to {height} cm"]

  - name: lower_arm
    description: Lowers the lift arm.
    effects: [not arm_raised]
    phrases: ["lower the arm"]

  - name: beacon_on
    description: Switches the warning beacon on.
    effects: [beacon_on]
    phrases: ["switch the beacon on"]

  - name: beacon_off
    description: Switches the warning beacon off.
    effects: [not beacon_on]
    phrases: ["switch the beacon off"]

  - name: weigh_parcel
    description: Weighs a carried parcel.
    parameters:
      parcel: parcel
      kilograms: {type: float, default: 1.0, description: the weight in kilograms}
    preconditions: [carrying(parcel)]
    effects: ["weighed(parcel, kilograms)"]
    phrases: ["weigh the {parcel}"]

  - name: label_parcel
    description: Prints a label and sticks it on a carried parcel.
    parameters:
      parcel: parcel
      text: {type: text, description: what the label says}
    preconditions: [carrying(parcel)]
    effects: ["labelled(parcel, text)"]
    phrases: ["label the {parcel} {text}"]

  - name: upload_log
    description: Uploads the day's scan log to the office over the network.
    effects: [scan_log_uploaded]

  - name: show_notice
    description: Shows a notice on the robot's screen.
    parameters:
      notice: text
    effects: ["notice_shown(notice)"]
    phrases: ["show {notice} on your screen"]

world:
  objects:
    sorting_table: {type: spot, aliases: [table, sorting bench]}
    loading_bay: {type: spot, aliases: [bay]}
    van: {type: spot}
    hole_ana: {type: pigeonhole, aliases: [ana's pigeonhole], attributes: {owner: ana}}
    hole_ben: {type: pigeonhole, aliases: [ben's pigeonhole], attributes: {owner: ben}}
    red_bag: {type: bag, attributes: {colour: red}}
    parcel_1: {type: parcel, attributes: {colour: brown, size: large, for: ana}}
    parcel_2: {type: parcel, attributes: {colour: white, size: small, for: ben}}
    letter_1: {type: letter, attributes: {colour: white, for: ana}}
    letter_2: {type: letter, attributes: {colour: blue, for: ben}}
    letter_3: {type: letter, attributes: {colour: yellow, for: ben}}
    ana: {type: person, aliases: [Ana]}
    ben: {type: person, aliases: [Ben]}
  facts:
    - robot_at(loading_bay)
    - hands_free
    - "mail_at(parcel_1, sorting_table)"
    - "mail_at(parcel_2, sorting_table)"
    - "mail_at(letter_1, sorting_table)"
    - "mail_at(letter_2, van)"
    - "mail_at(letter_3, van)"
