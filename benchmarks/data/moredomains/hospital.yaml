# A hospital delivery and nursing-assistant robot on two floors. It drives along the ward
# corridors and to the pharmacy, the lab, the supply room and the nurses' station, takes the
# lift between floors, opens and closes the doors of patient rooms, collects and drops off
# medicine trays, specimens and supplies, delivers items to patients after scanning their
# wristband, takes vital signs, adjusts the head of beds, answers call lights, runs its UV-C
# lamp in empty rooms, pages staff and makes announcements.
name: hospital
description: A hospital delivery and nursing-assistant robot that drives between wards, rooms, the pharmacy, the lab and the nurses' station, rides the lift, opens and closes room doors, carries medicine trays, specimens and supplies, delivers them to patients, takes vital signs, adjusts beds, answers call lights, disinfects rooms, pages staff and makes announcements.

types:
  place: {description: somewhere the robot can be}
  area: {parent: place, description: a corridor-side place the robot drives to directly}
  station: {parent: area, description: "a service point: pharmacy, lab, supply room, nurses' station, charging dock"}
  ward: {parent: area, description: a ward corridor with patient rooms along it}
  lift: {parent: area, description: a lift that stops on every floor}
  room: {parent: place, description: a patient room behind a door}
  floor: {description: a floor of the hospital}
  door: {description: a room door that opens and closes}
  bed: {description: a patient bed with an adjustable head section}
  person: {description: someone in the hospital}
  patient: {parent: person, description: a patient in a room}
  staff: {parent: person, description: a doctor or a nurse}
  item: {description: something the robot carries in its drawers}
  medicine_tray: {parent: item, description: a tray with a patient's medicines}
  specimen: {parent: item, description: a sample for the lab}
  supply: {parent: item, description: "linen, jugs and other ward supplies"}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  robot_on: {args: [floor], description: the robot is on the floor}
  on_floor: {args: [area, floor], description: the area is on the floor}
  room_in: {args: [room, ward], description: the room opens onto the ward corridor}
  door_of: {args: [door, room], description: the door is the door of the room}
  beside: {args: [door, place], description: the robot can reach the door from the place}
  door_open: {args: [door], description: the door is open}
  bed_in: {args: [bed, room], description: the bed stands in the room}
  in_bed: {args: [patient, bed], description: the patient lies in the bed}
  patient_in: {args: [patient, room], description: the patient is in the room}
  item_at: {args: [item, place], description: the item is at the place}
  carrying: {args: [item], description: the item is in the robot's drawers}
  identified: {args: [patient], description: the patient's wristband has been scanned}
  delivered: {args: [item, patient], description: the item has been handed to the patient}
  vitals_taken: {args: [patient], description: the patient's vital signs have been measured}
  bed_angle: {args: [bed, int], description: the head of the bed is raised to that many degrees}
  call_light_on: {args: [room], description: the call light of the room is lit}
  uv_cleaned: {args: [room, int], description: the room has been disinfected with UV-C light for that many minutes}
  paged: {args: [staff, text], description: the staff member has been paged with the message}
  said: {args: [text], description: the robot has said the message aloud}

capabilities:
  - name: move_to
    description: Drives along the corridors to a station, a ward or the lift on the floor the robot is on.
    parameters:
      destination: area
      from: {type: place, planning_only: true}
      level: {type: floor, planning_only: true}
    preconditions: [robot_at(from), robot_on(level), "on_floor(destination, level)", from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    tags: [navigation]
    invoke: {ros_action: hospital/move_to}
    phrases: ["go to {destination}", "drive to {destination}", "move to {destination}"]

  - name: ride_lift
    description: Rides the lift the robot is in to another floor.
    parameters:
      level: floor
      lift: {type: lift, planning_only: true}
      current: {type: floor, planning_only: true}
    preconditions: [robot_at(lift), robot_on(current), current != level]
    effects: [robot_on(level), not robot_on(current)]
    tags: [navigation]
    invoke: {ros_action: hospital/ride_lift}
    phrases: ["take the lift to {level}", "ride the lift to {level}"]

  - name: enter_room
    description: Drives from the ward corridor into a patient room through its open door.
    parameters:
      room: room
      ward: {type: ward, planning_only: true}
      door: {type: door, planning_only: true}
    preconditions: [robot_at(ward), "room_in(room, ward)", "door_of(door, room)", door_open(door)]
    effects: [robot_at(room), not robot_at(ward)]
    tags: [navigation]
    invoke: {ros_action: hospital/enter_room}
    phrases: ["go into {room}", "enter {room}"]

  - name: open_door
    description: Opens a room door the robot is next to, from the corridor or from inside the room.
    parameters:
      door: door
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "beside(door, at)", not door_open(door)]
    effects: [door_open(door)]
    tags: [doors]
    invoke: {ros_service: hospital/open_door}
    phrases: ["open {door}"]

  - name: close_door
    description: Closes a room door the robot is next to, from the corridor or from inside the room.
    parameters:
      door: door
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "beside(door, at)", door_open(door)]
    effects: [not door_open(door)]
    tags: [doors]
    invoke: {ros_service: hospital/close_door}
    phrases: ["close {door}", "shut {door}"]

  - name: load_item
    description: Puts an item at the robot's place into one of its drawers.
    parameters:
      item: item
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_at(item, at)"]
    effects: [carrying(item), "not item_at(item, at)"]
    tags: [delivery]
    invoke: {ros_action: hospital/load_item}
    phrases: ["pick up {item}", "collect {item}", "load {item}"]

  - name: drop_off
    description: Takes an item out of the drawers and leaves it at the robot's place.
    parameters:
      item: item
      place: place
    preconditions: [carrying(item), robot_at(place)]
    effects: ["item_at(item, place)", not carrying(item)]
    tags: [delivery]
    invoke: {ros_action: hospital/drop_off}
    phrases: ["drop off {item} at {place}", "leave {item} in {place}", "take {item} to {place}"]

  - name: deliver
    description: Hands a carried item to an identified patient in the room the robot is in.
    parameters:
      item: item
      patient: patient
      room: {type: room, planning_only: true}
    preconditions: [robot_at(room), "patient_in(patient, room)", carrying(item), identified(patient)]
    effects: ["delivered(item, patient)", not carrying(item)]
    tags: [delivery]
    invoke: {ros_action: hospital/deliver}
    phrases: ["deliver {item} to {patient}", "give {item} to {patient}", "bring {item} to {patient}"]

  - name: scan_wristband
    description: Scans the wristband of a patient in the robot's room to confirm who they are; needed before a delivery.
    parameters:
      patient: patient
      room: {type: room, planning_only: true}
    preconditions: [robot_at(room), "patient_in(patient, room)"]
    effects: [identified(patient)]
    tags: [care]
    invoke: {ros_service: hospital/scan_wristband}

  - name: measure_vitals
    description: Measures temperature, pulse and blood pressure of a patient in the robot's room.
    parameters:
      patient: patient
      room: {type: room, planning_only: true}
    preconditions: [robot_at(room), "patient_in(patient, room)"]
    effects: [vitals_taken(patient)]
    tags: [care]
    invoke: {ros_action: hospital/measure_vitals}
    phrases: ["take the vitals of {patient}", "check the vital signs of {patient}", "measure {patient}'s vitals"]

  - name: adjust_bed
    description: Sets the head section of a bed in the robot's room to an angle.
    parameters:
      bed: bed
      angle: {type: int, min: 0, max: 60, description: angle of the head section in degrees}
      room: {type: room, planning_only: true}
    preconditions: [robot_at(room), "bed_in(bed, room)"]
    effects: ["bed_angle(bed, angle)"]
    tags: [care]
    invoke: {ros_service: hospital/adjust_bed}
    phrases: ["raise {bed} to {angle} degrees", "set the head of {bed} to {angle} degrees"]

  - name: reset_call_light
    description: Answers the call light of the room the robot is in and switches it off.
    parameters:
      room: room
    preconditions: [robot_at(room), call_light_on(room)]
    effects: [not call_light_on(room)]
    tags: [care]
    invoke: {ros_service: hospital/reset_call_light}

  - name: disinfect_room
    description: Runs the UV-C lamp in the room the robot is in for a number of minutes; the room's door must be closed.
    parameters:
      room: room
      minutes: {type: int, min: 5, max: 30, default: 10, description: minutes of UV-C light}
      door: {type: door, planning_only: true}
    preconditions: [robot_at(room), "door_of(door, room)", not door_open(door)]
    effects: ["uv_cleaned(room, minutes)"]
    tags: [cleaning]
    invoke: {ros_action: hospital/disinfect_room}

  - name: page_staff
    description: Sends a message to a doctor's or nurse's pager.
    parameters:
      staff_member: staff
      message: {type: text, description: the message to send}
    effects: ["paged(staff_member, message)"]
    tags: [communication]
    invoke: {ros_service: hospital/page}
    phrases: ["page {staff_member} with the message {message}", "tell {staff_member} that {message}"]

  - name: say
    description: Says a message aloud through the robot's speaker.
    parameters:
      message: {type: text, description: the message to say}
    effects: [said(message)]
    tags: [communication]
    invoke: {ros_service: hospital/say}
    phrases: ["say {message}", "announce {message}"]

world:
  objects:
    floor_1: {type: floor, aliases: [ground floor, level 1]}
    floor_2: {type: floor, aliases: [second floor, upstairs, level 2]}
    dock: {type: station, aliases: [charger, charging dock, home base]}
    pharmacy: {type: station, aliases: [dispensary]}
    lab: {type: station, aliases: [laboratory, pathology lab]}
    nurses_station: {type: station, aliases: [nurses' station, nurse station, nursing station]}
    supply_room: {type: station, aliases: [store room, linen room]}
    main_lift: {type: lift, aliases: [lift, elevator]}
    ward_a: {type: ward, aliases: [ward A, surgical ward], attributes: {specialty: surgery}}
    ward_b: {type: ward, aliases: [ward B, children's ward, paediatric ward], attributes: {specialty: paediatrics}}
    room_12: {type: room, attributes: {beds: "2"}}
    room_14: {type: room, attributes: {beds: "1"}}
    room_21: {type: room, attributes: {beds: "1"}}
    room_22: {type: room, attributes: {beds: "1"}}
    door_12: {type: door, aliases: [door]}
    door_14: {type: door, aliases: [door]}
    door_21: {type: door, aliases: [door]}
    door_22: {type: door, aliases: [door]}
    bed_1: {type: bed, aliases: [bed], attributes: {position: window}}
    bed_2: {type: bed, aliases: [bed], attributes: {position: door}}
    bed_3: {type: bed, aliases: [bed]}
    bed_4: {type: bed, aliases: [bed], attributes: {size: child}}
    bed_5: {type: bed, aliases: [bed], attributes: {size: child}}
    arthur_jones: {type: patient, aliases: [Mr. Jones, Arthur Jones, Arthur], attributes: {age: "71"}}
    maria_garcia: {type: patient, aliases: [Mrs. Garcia, Maria Garcia, Maria], attributes: {age: "64"}}
    ben_okafor: {type: patient, aliases: [Mr. Okafor, Ben Okafor], attributes: {age: "45"}}
    lily_chen: {type: patient, aliases: [Lily, Lily Chen], attributes: {age: "8"}}
    noah_chen: {type: patient, aliases: [Noah, Noah Chen], attributes: {age: "6"}}
    dr_lee: {type: staff, aliases: [Dr. Lee, Doctor Lee, doctor], attributes: {role: doctor}}
    dr_shah: {type: staff, aliases: [Dr. Shah, Doctor Shah, doctor], attributes: {role: doctor}}
    nurse_ana: {type: staff, aliases: [Nurse Ana, Ana, nurse], attributes: {role: nurse}}
    nurse_omar: {type: staff, aliases: [Nurse Omar, Omar, nurse], attributes: {role: nurse}}
    tray_1: {type: medicine_tray, aliases: [tray, medicine tray, meds tray], attributes: {colour: blue, patient: arthur_jones}}
    tray_2: {type: medicine_tray, aliases: [tray, medicine tray, meds tray], attributes: {colour: blue, patient: lily_chen}}
    tray_3: {type: medicine_tray, aliases: [tray, medicine tray, meds tray], attributes: {colour: white, patient: ben_okafor}}
    sample_1: {type: specimen, aliases: [sample, specimen, blood sample], attributes: {kind: blood, patient: ben_okafor}}
    sample_2: {type: specimen, aliases: [sample, specimen, urine sample], attributes: {kind: urine, patient: noah_chen}}
    blanket_1: {type: supply, aliases: [blanket], attributes: {colour: white}}
    water_jug: {type: supply, aliases: [jug, water jug]}
  facts:
    - robot_at(dock)
    - robot_on(floor_1)
    - "on_floor(dock, floor_1)"
    - "on_floor(pharmacy, floor_1)"
    - "on_floor(lab, floor_1)"
    - "on_floor(ward_a, floor_1)"
    - "on_floor(main_lift, floor_1)"
    - "on_floor(main_lift, floor_2)"
    - "on_floor(nurses_station, floor_2)"
    - "on_floor(supply_room, floor_2)"
    - "on_floor(ward_b, floor_2)"
    - "room_in(room_12, ward_a)"
    - "room_in(room_14, ward_a)"
    - "room_in(room_21, ward_b)"
    - "room_in(room_22, ward_b)"
    - "door_of(door_12, room_12)"
    - "door_of(door_14, room_14)"
    - "door_of(door_21, room_21)"
    - "door_of(door_22, room_22)"
    - "beside(door_12, ward_a)"
    - "beside(door_12, room_12)"
    - "beside(door_14, ward_a)"
    - "beside(door_14, room_14)"
    - "beside(door_21, ward_b)"
    - "beside(door_21, room_21)"
    - "beside(door_22, ward_b)"
    - "beside(door_22, room_22)"
    - door_open(door_12)
    - door_open(door_22)
    - "bed_in(bed_1, room_12)"
    - "bed_in(bed_2, room_12)"
    - "bed_in(bed_3, room_14)"
    - "bed_in(bed_4, room_21)"
    - "bed_in(bed_5, room_22)"
    - "patient_in(arthur_jones, room_12)"
    - "patient_in(maria_garcia, room_12)"
    - "patient_in(ben_okafor, room_14)"
    - "patient_in(lily_chen, room_21)"
    - "patient_in(noah_chen, room_22)"
    - "in_bed(arthur_jones, bed_1)"
    - "in_bed(maria_garcia, bed_2)"
    - "in_bed(ben_okafor, bed_3)"
    - "in_bed(lily_chen, bed_4)"
    - "in_bed(noah_chen, bed_5)"
    - "item_at(tray_1, pharmacy)"
    - "item_at(tray_2, pharmacy)"
    - "item_at(tray_3, pharmacy)"
    - "item_at(sample_1, room_14)"
    - "item_at(sample_2, nurses_station)"
    - "item_at(blanket_1, supply_room)"
    - "item_at(water_jug, nurses_station)"
    - call_light_on(room_14)
    - call_light_on(room_21)
