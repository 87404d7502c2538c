# An assistant robot for a mountain observatory: a wheeled base with one arm and a gripper,
# a white headlamp, and access to the telescope controls in each dome. It drives between the
# control room, the domes, the instrument lab, the storage room and the visitor gallery,
# carries cameras, filters and eyepieces, mounts cameras and fits filters on the telescopes,
# opens and closes the dome shutters, points the telescopes, takes images, keeps the
# observing log, and waits.
name: observatory
description: An observatory assistant robot that drives between the domes and rooms, carries and mounts cameras and filters, opens and closes the domes, points the telescopes, takes images, writes the observing log and waits.

types:
  area: {description: a room or dome of the observatory the robot can drive to}
  dome: {parent: area, description: a telescope dome whose shutter opens to the sky}
  telescope: {description: a telescope standing in a dome}
  item: {description: a thing the robot can carry in its gripper}
  camera: {parent: item, description: an astronomical camera that mounts on a telescope}
  filter: {parent: item, description: an optical filter that goes into a telescope's filter slot}
  eyepiece: {parent: item, description: an eyepiece for looking through a telescope}
  person: {description: a member of the observatory staff}
  target: {description: a sky object or a position a telescope can point at}

predicates:
  robot_at: {args: [area], description: the robot is in the area}
  item_at: {args: [item, area], description: the item lies in the area}
  holding: {args: [item], description: the robot holds the item in its gripper}
  gripper_empty: {description: the robot's gripper holds nothing}
  arm_stowed: {description: the robot's arm is folded down in its driving position}
  headlamp_on: {description: the robot's white headlamp (its light) is on}
  dome_open: {args: [dome], description: the shutter of the dome is open}
  telescope_in: {args: [telescope, dome], description: the telescope stands in the dome}
  port_free: {args: [telescope], description: no camera is mounted on the telescope}
  mounted: {args: [camera, telescope], description: the camera is mounted on the telescope}
  slot_free: {args: [telescope], description: the filter slot of the telescope is empty}
  filter_in: {args: [filter, telescope], description: the filter sits in the filter slot of the telescope}
  can_observe: {args: [telescope, target], description: the telescope may safely point at the target}
  aimed_at: {args: [telescope, target], description: the telescope points at the target}
  image_taken: {args: [target, telescope], description: an image of the target has been taken through the telescope}
  logged: {args: [text], description: the entry is written in the observing log}
  waited: {args: [float], description: the robot has waited that many seconds}

capabilities:
  - name: drive_to
    description: Drives the robot to a room or dome of the observatory. The arm must be stowed.
    parameters:
      destination: area
      speed: {type: float, min: 0.1, max: 1.5, default: 0.6, description: metres per second}
      from: {type: area, planning_only: true, description: where the robot is before it drives}
    preconditions: [robot_at(from), arm_stowed, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [base]
    invoke: {ros_action: obsbot/drive_to}
    phrases: ["drive to the {destination}", "go to the {destination}", "head to the {destination}"]

  - name: stow_arm
    description: Folds the robot's arm down into its driving position.
    preconditions: [not arm_stowed]
    effects: [arm_stowed]
    tags: [arm]
    invoke: {ros_action: obsbot/stow_arm}
    phrases: ["stow your arm", "fold your arm", "lower your arm"]

  - name: pick_up
    description: Picks up an item in the robot's area with the gripper; the arm unfolds to reach it.
    parameters:
      item: item
      at: {type: area, planning_only: true, description: where the item and the robot are}
    preconditions: [robot_at(at), "item_at(item, at)", gripper_empty]
    effects: [holding(item), not gripper_empty, "not item_at(item, at)", not arm_stowed]
    tags: [arm]
    invoke: {ros_action: obsbot/pick_up}
    phrases: ["pick up the {item}", "grab the {item}", "fetch the {item}"]

  - name: put_down
    description: Puts the held item down in the robot's area.
    parameters:
      item: item
      place: area
    preconditions: [holding(item), robot_at(place)]
    effects: ["item_at(item, place)", gripper_empty, not holding(item), not arm_stowed]
    tags: [arm]
    invoke: {ros_action: obsbot/put_down}
    phrases: ["put the {item} down in the {place}", "leave the {item} in the {place}", "drop off the {item} in the {place}"]

  - name: mount_camera
    description: Mounts the held camera on a telescope in the robot's dome; the telescope must have no camera on it.
    parameters:
      camera: camera
      telescope: telescope
      dome: {type: dome, planning_only: true, description: the dome the telescope and the robot are in}
    preconditions: [holding(camera), robot_at(dome), "telescope_in(telescope, dome)", port_free(telescope)]
    effects: ["mounted(camera, telescope)", not port_free(telescope), not holding(camera), gripper_empty, not arm_stowed]
    tags: [arm, instruments]
    invoke: {ros_action: obsbot/mount_camera}
    phrases: ["mount the {camera} on the {telescope}", "attach the {camera} to the {telescope}"]

  - name: fit_filter
    description: Fits the held filter into the empty filter slot of a telescope in the robot's dome.
    parameters:
      filter: filter
      telescope: telescope
      dome: {type: dome, planning_only: true, description: the dome the telescope and the robot are in}
    preconditions: [holding(filter), robot_at(dome), "telescope_in(telescope, dome)", slot_free(telescope)]
    effects: ["filter_in(filter, telescope)", not slot_free(telescope), not holding(filter), gripper_empty, not arm_stowed]
    tags: [arm, instruments]
    invoke: {ros_action: obsbot/fit_filter}
    phrases: ["fit the {filter} to the {telescope}", "insert the {filter} into the {telescope}"]

  - name: open_dome
    description: Opens the shutter of the dome the robot is in.
    parameters:
      dome: dome
    preconditions: [robot_at(dome), not dome_open(dome)]
    effects: [dome_open(dome)]
    tags: [dome]
    invoke: {ros_service: obsbot/dome_shutter_open}
    phrases: ["open the {dome}", "open the shutter of the {dome}"]

  - name: close_dome
    description: Closes the shutter of the dome the robot is in.
    parameters:
      dome: dome
    preconditions: [robot_at(dome), dome_open(dome)]
    effects: [not dome_open(dome)]
    tags: [dome]
    invoke: {ros_service: obsbot/dome_shutter_close}
    phrases: ["close the {dome}", "close the shutter of the {dome}"]

  - name: point_telescope
    description: Slews a telescope in the robot's dome to a target it may safely observe.
    parameters:
      telescope: telescope
      target: target
      previous: {type: target, planning_only: true, description: where the telescope points before}
      dome: {type: dome, planning_only: true, description: the dome the telescope and the robot are in}
    preconditions: [robot_at(dome), "telescope_in(telescope, dome)", "can_observe(telescope, target)", "aimed_at(telescope, previous)", previous != target]
    effects: ["aimed_at(telescope, target)", "not aimed_at(telescope, previous)"]
    tags: [telescope]
    invoke: {ros_action: obsbot/slew}
    phrases: ["point the {telescope} at {target}", "slew the {telescope} to {target}", "aim the {telescope} at {target}"]

  - name: capture_image
    description: Takes an image (a photograph) of the target with the camera mounted on the telescope; the telescope must point at it through an open dome, with the headlamp off.
    parameters:
      target: target
      telescope: telescope
      exposure: {type: float, min: 0.001, max: 900, default: 10, description: exposure time in seconds}
      camera: {type: camera, planning_only: true, description: the camera mounted on the telescope}
      dome: {type: dome, planning_only: true, description: the dome the telescope stands in}
    preconditions: ["aimed_at(telescope, target)", "mounted(camera, telescope)", "telescope_in(telescope, dome)", dome_open(dome), not headlamp_on]
    effects: ["image_taken(target, telescope)"]
    tags: [telescope, instruments]
    invoke: {ros_action: obsbot/capture_image}
    phrases: ["take an image of {target} with the {telescope}", "photograph {target} with the {telescope}", "take a picture of {target} through the {telescope}"]

  - name: switch_on_headlamp
    description: Switches on the robot's white headlamp.
    preconditions: [not headlamp_on]
    effects: [headlamp_on]
    tags: [lights]
    invoke: {ros_service: obsbot/headlamp_on}
    phrases: ["switch on your headlamp", "turn on your light"]

  - name: switch_off_headlamp
    description: Switches off the robot's white headlamp.
    preconditions: [headlamp_on]
    effects: [not headlamp_on]
    tags: [lights]
    invoke: {ros_service: obsbot/headlamp_off}
    phrases: ["switch off your headlamp", "turn off your light"]

  - name: write_log
    description: Writes an entry in the observing log.
    parameters:
      entry: {type: text, description: "the text of the log entry, kept as given"}
    effects: [logged(entry)]
    tags: [records]
    invoke: {ros_service: obsbot/write_log}
    phrases: ["write {entry} in the log", "log {entry}", "note {entry} in the observing log"]

  - name: pause
    description: Waits for a number of seconds, for example while a mirror cools down or clouds pass.
    parameters:
      duration: {type: float, min: 1, max: 3600, description: seconds}
    effects: [waited(duration)]
    tags: [timing]
    invoke: {ros_action: obsbot/wait}
    phrases: ["wait {duration} seconds", "pause for {duration} seconds"]

world:
  objects:
    control_room: {type: area, aliases: [ops room]}
    north_dome: {type: dome, aliases: [big dome, dome 1]}
    south_dome: {type: dome, aliases: [small dome, dome 2]}
    instrument_lab: {type: area, aliases: [lab, workshop]}
    storage_room: {type: area, aliases: [store room, storeroom]}
    visitor_gallery: {type: area, aliases: [gallery, visitor centre]}
    big_reflector: {type: telescope, aliases: [main telescope, main scope, big scope, reflector], attributes: {size: large}, description: the 1-metre reflector in the north dome}
    refractor: {type: telescope, aliases: [refractor telescope], attributes: {size: small}, description: the 150 mm refractor in the south dome}
    solar_telescope: {type: telescope, aliases: [solar scope, sun telescope], attributes: {size: small}, description: the solar telescope in the south dome}
    ccd_camera: {type: camera, aliases: [CCD, science camera], attributes: {colour: black, size: large}}
    planetary_camera: {type: camera, aliases: [planetary cam], attributes: {colour: red, size: small}}
    guide_camera: {type: camera, aliases: [guider, guide cam], attributes: {colour: grey, size: small}}
    red_filter: {type: filter, attributes: {colour: red, size: large}}
    blue_filter: {type: filter, attributes: {colour: blue, size: large}}
    green_filter: {type: filter, attributes: {colour: green, size: small}}
    halpha_filter: {type: filter, aliases: [h-alpha filter, hydrogen alpha filter], attributes: {size: large}}
    nd_filter_1: {type: filter, aliases: [ND filter, neutral density filter], attributes: {colour: grey, size: small}}
    nd_filter_2: {type: filter, aliases: [ND filter, neutral density filter], attributes: {colour: grey, size: large}}
    eyepiece_25mm: {type: eyepiece, aliases: [25 mm eyepiece, low power eyepiece], attributes: {size: large}}
    eyepiece_10mm: {type: eyepiece, aliases: [10 mm eyepiece, high power eyepiece], attributes: {size: small}}
    star_atlas: {type: item, aliases: [atlas, sky atlas]}
    okafor_mug: {type: item, aliases: [mug, coffee mug], attributes: {owner: okafor, colour: white}}
    mei_mug: {type: item, aliases: [mug, coffee mug], attributes: {owner: mei, colour: blue}}
    okafor: {type: person, aliases: [Dr Okafor], description: the night astronomer}
    mei: {type: person, description: the instrument technician}
    moon: {type: target}
    sun: {type: target}
    jupiter: {type: target}
    saturn: {type: target}
    vega: {type: target}
    m31: {type: target, aliases: [andromeda, andromeda galaxy]}
    m42: {type: target, aliases: [orion nebula]}
    m45: {type: target, aliases: [pleiades, seven sisters]}
    park_position: {type: target, aliases: [park, home position]}
  facts:
    - robot_at(control_room)
    - arm_stowed
    - gripper_empty
    - "telescope_in(big_reflector, north_dome)"
    - "telescope_in(refractor, south_dome)"
    - "telescope_in(solar_telescope, south_dome)"
    - port_free(big_reflector)
    - port_free(solar_telescope)
    - "mounted(guide_camera, refractor)"
    - slot_free(big_reflector)
    - slot_free(refractor)
    - "filter_in(halpha_filter, solar_telescope)"
    - "aimed_at(big_reflector, park_position)"
    - "aimed_at(refractor, park_position)"
    - "aimed_at(solar_telescope, park_position)"
    - "can_observe(big_reflector, moon)"
    - "can_observe(big_reflector, jupiter)"
    - "can_observe(big_reflector, saturn)"
    - "can_observe(big_reflector, vega)"
    - "can_observe(big_reflector, m31)"
    - "can_observe(big_reflector, m42)"
    - "can_observe(big_reflector, m45)"
    - "can_observe(big_reflector, park_position)"
    - "can_observe(refractor, moon)"
    - "can_observe(refractor, jupiter)"
    - "can_observe(refractor, saturn)"
    - "can_observe(refractor, vega)"
    - "can_observe(refractor, m31)"
    - "can_observe(refractor, m42)"
    - "can_observe(refractor, m45)"
    - "can_observe(refractor, park_position)"
    - "can_observe(solar_telescope, sun)"
    - "can_observe(solar_telescope, park_position)"
    - "item_at(ccd_camera, instrument_lab)"
    - "item_at(planetary_camera, instrument_lab)"
    - "item_at(green_filter, instrument_lab)"
    - "item_at(nd_filter_1, instrument_lab)"
    - "item_at(red_filter, storage_room)"
    - "item_at(blue_filter, storage_room)"
    - "item_at(nd_filter_2, storage_room)"
    - "item_at(eyepiece_25mm, control_room)"
    - "item_at(eyepiece_10mm, control_room)"
    - "item_at(star_atlas, control_room)"
    - "item_at(okafor_mug, control_room)"
    - "item_at(mei_mug, visitor_gallery)"
