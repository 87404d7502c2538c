# A dispensing robot in a hospital pharmacy: it drives between the shelves, the numbered bins,
# the medicine fridge, the controlled-drugs safe, the dispensing bench and the pickup counter;
# it picks and puts back medicines, counts pills and prints labels at the bench, verifies
# prescriptions, checks expiry dates, hands orders to customers and makes announcements.
name: pharmacy
description: A hospital pharmacy robot that fetches medicines from shelves, bins, the fridge and the controlled-drugs safe, counts pills, labels medicines for prescriptions, hands them to customers at the pickup counter and makes announcements.

types:
  place: {description: somewhere the robot can drive to}
  shelf: {parent: place, description: an open shelf}
  bin: {parent: place, description: a numbered storage bin on a shelf}
  fridge: {parent: place, description: a medicine fridge with a door}
  safe: {parent: place, description: a locked safe for controlled drugs}
  station: {parent: place, description: a work area such as the bench or the counter}
  item: {description: something the robot can carry}
  medicine: {parent: item, description: a medicine}
  cold_medicine: {parent: medicine, description: a medicine kept between 2 and 8 degrees}
  controlled_drug: {parent: medicine, description: a medicine kept in the safe}
  supply: {parent: item, description: a pharmacy supply that is not a medicine}
  prescription: {description: a prescription written for a patient}
  customer: {description: a patient or customer}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  item_in: {args: [item, place], description: the item is in or on the place}
  holding: {args: [item], description: the robot holds the item}
  gripper_empty: {description: the robot holds nothing}
  bin_on: {args: [bin, shelf], description: the bin sits on the shelf}
  locked: {args: [place], description: the place (a safe) is locked}
  closed: {args: [place], description: the door of the place (a fridge) is closed}
  customer_at: {args: [customer, place], description: the customer waits at the place}
  received: {args: [customer, item], description: the customer has been handed the item}
  prescribed: {args: [prescription, medicine], description: the prescription is for the medicine}
  prescription_for: {args: [prescription, customer], description: the prescription was written for the customer}
  verified: {args: [prescription], description: the prescription has been checked}
  expiry_checked: {args: [medicine], description: the expiry date of the medicine has been checked}
  counted: {args: [medicine, int], description: that many pills of the medicine have been counted out}
  labelled: {args: [medicine, prescription], description: the medicine carries the label of the prescription}
  label_directions: {args: [medicine, text], description: the directions printed on the label}
  fridge_temperature: {args: [fridge, float], description: the fridge is set to this temperature}
  announced: {args: [text], description: the robot has announced the message}

constants:
  bench: station

capabilities:
  - name: move_to
    description: Drives to a place.
    parameters:
      destination: place
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    tags: [locomotion]
    invoke: {ros_action: pharmacy/move_to}
    phrases: ["go to {destination}", "move to {destination}", "drive to {destination}"]

  - name: pick_up
    description: Takes an item from the place the robot is at; the safe must be unlocked and the fridge open.
    parameters:
      item: item
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_in(item, at)", gripper_empty, not locked(at), not closed(at)]
    effects: [holding(item), not gripper_empty, "not item_in(item, at)"]
    tags: [manipulation]
    invoke: {ros_action: pharmacy/pick_up}
    phrases: ["pick up the {item}", "take the {item}", "grab the {item}"]

  - name: put_in
    description: Puts the held item in or on the place the robot is at.
    parameters:
      item: item
      place: place
    preconditions: [holding(item), robot_at(place), not locked(place), not closed(place)]
    effects: ["item_in(item, place)", gripper_empty, not holding(item)]
    tags: [manipulation]
    invoke: {ros_action: pharmacy/put_in}
    phrases: ["put the {item} in {place}", "place the {item} on {place}", "put the {item} back in {place}"]

  - name: hand_to
    description: Hands the held item to a customer at the robot's place.
    parameters:
      item: item
      customer: customer
      at: {type: place, planning_only: true}
    preconditions: [holding(item), robot_at(at), "customer_at(customer, at)"]
    effects: ["received(customer, item)", gripper_empty, not holding(item)]
    tags: [manipulation, service]
    invoke: {ros_action: pharmacy/hand_to}
    phrases: ["hand the {item} to {customer}", "give {customer} the {item}"]

  - name: unlock_safe
    description: Unlocks the controlled-drugs safe the robot is at.
    parameters:
      safe: safe
    preconditions: [robot_at(safe), locked(safe)]
    effects: [not locked(safe)]
    tags: [security]
    invoke: {ros_service: pharmacy/unlock_safe}
    phrases: ["unlock the {safe}"]

  - name: lock_safe
    description: Locks the controlled-drugs safe the robot is at.
    parameters:
      safe: safe
    preconditions: [robot_at(safe), not locked(safe)]
    effects: [locked(safe)]
    tags: [security]
    invoke: {ros_service: pharmacy/lock_safe}
    phrases: ["lock the {safe}"]

  - name: open_fridge
    description: Opens the door of the fridge the robot is at.
    parameters:
      fridge: fridge
    preconditions: [robot_at(fridge), closed(fridge)]
    effects: [not closed(fridge)]
    tags: [manipulation]
    invoke: {ros_action: pharmacy/open_fridge}
    phrases: ["open the {fridge}"]

  - name: close_fridge
    description: Closes the door of the fridge the robot is at.
    parameters:
      fridge: fridge
    preconditions: [robot_at(fridge), not closed(fridge)]
    effects: [closed(fridge)]
    tags: [manipulation]
    invoke: {ros_action: pharmacy/close_fridge}
    phrases: ["close the {fridge}", "shut the {fridge} door"]

  - name: verify_prescription
    description: Checks a prescription against the patient record.
    parameters:
      prescription: prescription
    effects: [verified(prescription)]
    tags: [records]
    invoke: {ros_service: pharmacy/verify_prescription}

  - name: check_expiry
    description: Reads the expiry date of a medicine at the robot's place.
    parameters:
      medicine: medicine
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_in(medicine, at)", not locked(at), not closed(at)]
    effects: [expiry_checked(medicine)]
    tags: [inventory]
    invoke: {ros_action: pharmacy/check_expiry}

  - name: count_pills
    description: Counts pills of the held medicine out on the tray of the dispensing bench.
    parameters:
      medicine: medicine
      count: {type: int, min: 1, max: 500, description: number of pills}
    preconditions: [holding(medicine), robot_at(bench)]
    effects: ["counted(medicine, count)"]
    tags: [dispensing]
    invoke: {ros_action: pharmacy/count_pills}
    phrases: ["count {count} pills of {medicine}", "count out {count} {medicine}"]

  - name: print_label
    description: Prints and sticks the label of a verified prescription on the held medicine at the bench.
    parameters:
      medicine: medicine
      prescription: prescription
      directions: {type: text, choices: [once daily, twice daily, three times daily, as needed], default: once daily, description: how often the patient takes it}
    preconditions: [holding(medicine), robot_at(bench), verified(prescription), "prescribed(prescription, medicine)"]
    effects: ["labelled(medicine, prescription)", "label_directions(medicine, directions)"]
    tags: [dispensing]
    invoke: {ros_action: pharmacy/print_label}
    phrases: ["label the {medicine} for {prescription}", "print a label for the {medicine} saying {directions}"]

  - name: set_fridge_temperature
    description: Sets the thermostat of the fridge the robot is at.
    parameters:
      fridge: fridge
      celsius: {type: float, min: 2.0, max: 8.0, description: degrees Celsius}
    preconditions: [robot_at(fridge)]
    effects: ["fridge_temperature(fridge, celsius)"]
    tags: [climate]
    invoke: {ros_service: pharmacy/set_fridge_temperature}
    phrases: ["set the {fridge} to {celsius} degrees"]

  - name: announce
    description: Makes an announcement over the waiting-room speaker.
    parameters:
      message: {type: text, description: the words to announce}
    effects: [announced(message)]
    tags: [service]
    invoke: {ros_service: pharmacy/announce}
    phrases: ["announce {message}", "call out {message}"]

world:
  objects:
    dock: {type: place, aliases: [charger, charging dock]}
    waiting_room: {type: place, aliases: [waiting room, waiting area]}
    bench: {type: station, aliases: [dispensing bench, workbench, labelling bench]}
    pickup_counter: {type: station, aliases: [pickup counter, counter, front counter]}
    shelf_1: {type: shelf, attributes: {section: pain relief}}
    shelf_2: {type: shelf, attributes: {section: antibiotics}}
    shelf_3: {type: shelf, attributes: {section: supplies}}
    bin_4: {type: bin, aliases: [bin], attributes: {colour: blue}}
    bin_7: {type: bin, aliases: [bin], attributes: {colour: red}}
    bin_12: {type: bin, aliases: [bin], attributes: {colour: yellow}}
    fridge_1: {type: fridge, aliases: [fridge, refrigerator, medicine fridge]}
    cd_safe: {type: safe, aliases: [safe, controlled drugs safe, CD safe]}
    paracetamol: {type: medicine, aliases: [acetaminophen, painkiller], attributes: {dose: 500 mg, form: tablet, expiry: 2026-09}}
    ibuprofen: {type: medicine, aliases: [painkiller], attributes: {dose: 200 mg, form: tablet, expiry: 2025-11}}
    amoxicillin_500: {type: medicine, aliases: [amoxicillin, antibiotic], attributes: {dose: 500 mg, form: capsule, expiry: 2026-02}}
    amoxicillin_250: {type: medicine, aliases: [amoxicillin, antibiotic], attributes: {dose: 250 mg, form: capsule, expiry: 2025-12}}
    metformin: {type: medicine, attributes: {dose: 850 mg, form: tablet, expiry: 2027-01}}
    insulin_pen: {type: cold_medicine, aliases: [insulin, insulin pen], attributes: {expiry: 2025-10}}
    flu_vaccine: {type: cold_medicine, aliases: [vaccine, flu shot, flu jab], attributes: {expiry: 2026-03}}
    morphine: {type: controlled_drug, aliases: [morphine sulfate], attributes: {dose: 10 mg, form: tablet}}
    oxycodone: {type: controlled_drug, attributes: {dose: 5 mg, form: tablet}}
    cool_bag: {type: supply, aliases: [cool bag, insulated bag], attributes: {colour: blue}}
    pill_bottle: {type: supply, aliases: [bottle, empty bottle], attributes: {colour: amber, size: small}}
    rx_101: {type: prescription, aliases: [prescription], attributes: {doctor: Dr. Kaur, patient: Mr. Okafor}}
    rx_102: {type: prescription, aliases: [prescription], attributes: {doctor: Dr. Mensah, patient: Mrs. Lindqvist}}
    rx_103: {type: prescription, aliases: [prescription], attributes: {doctor: Dr. Kaur, patient: Ms. Chen}}
    mr_okafor: {type: customer, aliases: [customer, Mr. Okafor]}
    mrs_lindqvist: {type: customer, aliases: [customer, Mrs. Lindqvist]}
    ms_chen: {type: customer, aliases: [customer, Ms. Chen]}
  facts:
    - robot_at(dock)
    - gripper_empty
    - locked(cd_safe)
    - closed(fridge_1)
    - "bin_on(bin_4, shelf_2)"
    - "bin_on(bin_7, shelf_2)"
    - "bin_on(bin_12, shelf_3)"
    - "item_in(paracetamol, shelf_1)"
    - "item_in(ibuprofen, shelf_1)"
    - "item_in(amoxicillin_500, bin_4)"
    - "item_in(amoxicillin_250, bin_7)"
    - "item_in(metformin, bin_12)"
    - "item_in(insulin_pen, fridge_1)"
    - "item_in(flu_vaccine, fridge_1)"
    - "item_in(morphine, cd_safe)"
    - "item_in(oxycodone, cd_safe)"
    - "item_in(cool_bag, shelf_3)"
    - "item_in(pill_bottle, bench)"
    - "prescribed(rx_101, amoxicillin_500)"
    - "prescribed(rx_102, insulin_pen)"
    - "prescribed(rx_103, morphine)"
    - "prescription_for(rx_101, mr_okafor)"
    - "prescription_for(rx_102, mrs_lindqvist)"
    - "prescription_for(rx_103, ms_chen)"
    - "customer_at(mr_okafor, pickup_counter)"
    - "customer_at(ms_chen, pickup_counter)"
    - "customer_at(mrs_lindqvist, waiting_room)"
