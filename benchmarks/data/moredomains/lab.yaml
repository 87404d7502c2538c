# A laboratory automation robot on a rail between two benches, three sample racks, a
# centrifuge, an incubator, a fridge, a freezer and a fume hood. It moves tubes and plates with
# its gripper, takes lids off and puts them back, pipettes between open containers, spins tubes,
# incubates labware, doses reagents under the fume hood (sash open), reads barcodes, prints
# labels and logs results to the LIMS.
name: lab
description: A lab automation robot that moves test tubes and plates between benches, racks, the centrifuge, the incubator, the fridge, the freezer and the fume hood, removes and replaces lids, pipettes volumes, centrifuges, incubates, adds reagents under the fume hood, opens and closes the hood sash, scans barcodes, prints labels and logs results.

types:
  place: {description: a station the robot's arm can reach}
  bench: {parent: place, description: a work bench}
  rack: {parent: place, description: a sample rack holding tubes}
  instrument: {parent: place, description: a lab instrument that takes labware}
  centrifuge: {parent: instrument, description: a benchtop centrifuge}
  incubator: {parent: instrument, description: a temperature-controlled incubator}
  cold_storage: {parent: place, description: a fridge or freezer}
  fume_hood: {parent: place, description: a fume hood with a sliding sash}
  labware: {description: a container with a lid and a barcode}
  tube: {parent: labware, description: a test tube}
  plate: {parent: labware, description: a multi-well plate}
  reagent: {description: a reagent bottle kept in the fume hood}

predicates:
  robot_at: {args: [place], description: the robot's arm is at the place}
  labware_at: {args: [labware, place], description: the labware stands at the place}
  rack_on: {args: [rack, bench], description: the rack stands on the bench}
  holding: {args: [labware], description: the gripper holds the labware}
  gripper_empty: {description: the gripper holds nothing}
  lid_on: {args: [labware], description: the labware has its lid or cap on}
  sash_open: {args: [fume_hood], description: the sash of the fume hood is raised}
  transferred: {args: [labware, labware, float], description: "that many microlitres were pipetted from the first container into the second"}
  spun: {args: [tube, int, int], description: "the tube was centrifuged at rpm for minutes"}
  incubated: {args: [labware, float, int], description: "the labware was incubated at degrees Celsius for minutes"}
  dosed: {args: [labware, reagent, float], description: "that many millilitres of the reagent were added to the labware"}
  scanned: {args: [labware], description: the barcode of the labware has been read}
  labelled: {args: [labware, text], description: the labware carries a printed label with the text}
  logged: {args: [labware, text], description: the result has been logged for the labware}

capabilities:
  - name: move_to
    description: Moves the robot along its rail to a bench, rack, instrument, storage or the fume hood.
    parameters:
      destination: place
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    tags: [motion]
    invoke: {ros_action: lab/move_to}
    phrases: ["go to {destination}", "move to {destination}"]

  - name: pick
    description: Grips a tube or plate at the robot's place.
    parameters:
      labware: labware
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "labware_at(labware, at)", gripper_empty]
    effects: [holding(labware), not gripper_empty, "not labware_at(labware, at)"]
    tags: [handling]
    invoke: {ros_action: lab/pick}
    phrases: ["pick up {labware}", "grab {labware}", "take {labware}"]

  - name: place
    description: Sets the held tube or plate down at the robot's place.
    parameters:
      labware: labware
      location: place
    preconditions: [holding(labware), robot_at(location)]
    effects: ["labware_at(labware, location)", gripper_empty, not holding(labware)]
    tags: [handling]
    invoke: {ros_action: lab/place}
    phrases: ["put {labware} in {location}", "place {labware} on {location}"]

  - name: remove_lid
    description: Takes the lid or cap off a tube or plate at the robot's place.
    parameters:
      labware: labware
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "labware_at(labware, at)", lid_on(labware)]
    effects: [not lid_on(labware)]
    tags: [handling]
    invoke: {ros_action: lab/remove_lid}
    phrases: ["remove the lid from {labware}", "uncap {labware}", "open {labware}"]

  - name: replace_lid
    description: Puts the lid or cap back on a tube or plate at the robot's place.
    parameters:
      labware: labware
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "labware_at(labware, at)", not lid_on(labware)]
    effects: [lid_on(labware)]
    tags: [handling]
    invoke: {ros_action: lab/replace_lid}
    phrases: ["put the lid on {labware}", "cap {labware}", "close {labware}"]

  - name: pipette
    description: Pipettes a volume from one open container into another, both at the robot's place.
    parameters:
      source: labware
      target: labware
      volume: {type: float, min: 0.5, max: 5000, description: volume in microlitres}
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "labware_at(source, at)", "labware_at(target, at)", not lid_on(source), not lid_on(target), source != target]
    effects: ["transferred(source, target, volume)"]
    tags: [liquid_handling]
    invoke: {ros_action: lab/pipette}
    phrases: ["pipette {volume} microlitres from {source} into {target}", "transfer {volume} ul from {source} to {target}"]

  - name: centrifuge
    description: Spins a capped tube that stands in the centrifuge.
    parameters:
      tube: tube
      machine: centrifuge
      rpm: {type: int, min: 100, max: 15000, description: rotor speed in revolutions per minute}
      minutes: {type: int, min: 1, max: 90, description: run time in minutes}
    preconditions: [robot_at(machine), "labware_at(tube, machine)", lid_on(tube)]
    effects: ["spun(tube, rpm, minutes)"]
    tags: [instruments]
    invoke: {ros_action: lab/centrifuge}
    phrases: ["spin {tube} at {rpm} rpm for {minutes} minutes", "centrifuge {tube} at {rpm} rpm for {minutes} minutes"]

  - name: incubate
    description: Incubates a closed tube or plate that stands in the incubator.
    parameters:
      labware: labware
      machine: incubator
      celsius: {type: float, min: 4, max: 70, description: temperature in degrees Celsius}
      minutes: {type: int, min: 1, max: 1440, description: incubation time in minutes}
    preconditions: [robot_at(machine), "labware_at(labware, machine)", lid_on(labware)]
    effects: ["incubated(labware, celsius, minutes)"]
    tags: [instruments]
    invoke: {ros_action: lab/incubate}
    phrases: ["incubate {labware} at {celsius} degrees for {minutes} minutes"]

  - name: open_sash
    description: Raises the sash of the fume hood the robot is at.
    parameters:
      hood: fume_hood
    preconditions: [robot_at(hood), not sash_open(hood)]
    effects: [sash_open(hood)]
    tags: [safety]
    invoke: {ros_service: lab/open_sash}

  - name: close_sash
    description: Lowers the sash of the fume hood the robot is at.
    parameters:
      hood: fume_hood
    preconditions: [robot_at(hood), sash_open(hood)]
    effects: [not sash_open(hood)]
    tags: [safety]
    invoke: {ros_service: lab/close_sash}
    phrases: ["close the sash of {hood}", "shut the {hood} sash"]

  - name: add_reagent
    description: Adds millilitres of a reagent to an open container standing in the fume hood; the sash must be open.
    parameters:
      reagent: reagent
      target: labware
      millilitres: {type: float, min: 0.1, max: 50, description: volume in millilitres}
      hood: {type: fume_hood, planning_only: true}
    preconditions: [robot_at(hood), sash_open(hood), "labware_at(target, hood)", not lid_on(target)]
    effects: ["dosed(target, reagent, millilitres)"]
    tags: [liquid_handling]
    invoke: {ros_action: lab/add_reagent}
    phrases: ["add {millilitres} ml of {reagent} to {target}", "dispense {millilitres} ml of {reagent} into {target}"]

  - name: scan_barcode
    description: Reads the barcode of the held tube or plate into the LIMS.
    parameters:
      labware: labware
    preconditions: [holding(labware)]
    effects: [scanned(labware)]
    tags: [records]
    invoke: {ros_service: lab/scan_barcode}

  - name: print_label
    description: Prints a label with a text and sticks it on a tube or plate at the robot's place.
    parameters:
      labware: labware
      text: {type: text, description: the label text}
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "labware_at(labware, at)"]
    effects: ["labelled(labware, text)"]
    tags: [records]
    invoke: {ros_action: lab/print_label}
    phrases: ["label {labware} {text}", "print a label {text} for {labware}"]

  - name: log_result
    description: Records a result for a tube or plate whose barcode has been scanned.
    parameters:
      labware: labware
      result: {type: text, description: the result to record}
    preconditions: [scanned(labware)]
    effects: ["logged(labware, result)"]
    tags: [records]
    invoke: {ros_service: lab/log_result}
    phrases: ["log {result} for {labware}", "record the result {result} for {labware}"]

world:
  objects:
    bench_1: {type: bench, aliases: [bench, prep bench], attributes: {side: left}}
    bench_2: {type: bench, aliases: [bench, culture bench], attributes: {side: right}}
    rack_1: {type: rack, aliases: [rack], attributes: {colour: blue}}
    rack_2: {type: rack, aliases: [rack], attributes: {colour: white}}
    rack_3: {type: rack, aliases: [rack], attributes: {colour: yellow}}
    centrifuge_1: {type: centrifuge, aliases: [centrifuge, spinner]}
    incubator_1: {type: incubator, aliases: [incubator]}
    fridge: {type: cold_storage, aliases: [refrigerator, cold room], attributes: {temperature: 4 C}}
    freezer: {type: cold_storage, aliases: [minus twenty], attributes: {temperature: "-20 C"}}
    fume_hood: {type: fume_hood, aliases: [hood, fume cupboard]}
    tube_1: {type: tube, aliases: [tube, blood sample], attributes: {barcode: TB-1001, colour: blue, sample: blood}}
    tube_2: {type: tube, aliases: [tube, plasma sample], attributes: {barcode: TB-1002, colour: red, sample: plasma}}
    tube_3: {type: tube, aliases: [tube, urine sample], attributes: {barcode: TB-1003, colour: blue, sample: urine}}
    tube_4: {type: tube, aliases: [tube, buffer tube], attributes: {barcode: TB-1004, colour: clear, sample: buffer}}
    plate_1: {type: plate, aliases: [plate, culture plate], attributes: {barcode: PL-2001, format: 96-well, contents: E. coli culture}}
    plate_2: {type: plate, aliases: [plate, assay plate], attributes: {barcode: PL-2002, format: 384-well, contents: ELISA assay}}
    ethanol: {type: reagent, aliases: [alcohol, EtOH]}
    pbs_buffer: {type: reagent, aliases: [PBS, saline buffer]}
    trypsin: {type: reagent, aliases: [enzyme]}
  facts:
    - robot_at(bench_1)
    - gripper_empty
    - "rack_on(rack_1, bench_1)"
    - "rack_on(rack_2, bench_1)"
    - "rack_on(rack_3, bench_2)"
    - "labware_at(tube_1, rack_1)"
    - "labware_at(tube_2, rack_1)"
    - "labware_at(tube_3, rack_3)"
    - "labware_at(tube_4, rack_2)"
    - "labware_at(plate_1, bench_2)"
    - "labware_at(plate_2, fridge)"
    - lid_on(tube_1)
    - lid_on(tube_2)
    - lid_on(tube_3)
    - lid_on(tube_4)
    - lid_on(plate_1)
    - lid_on(plate_2)
