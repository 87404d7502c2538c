# An underground mine inspection robot: a tracked vehicle with a telescopic mast that carries the
# gas sensor and the camera, and headlights. It drives along the roadways between tunnels, shafts
# and its charging bay, passes ventilation doors (which it opens and closes), measures gas and
# temperature, photographs the walls, deploys and recovers sensor pods from its pod rack, sprays
# marker paint and talks to the surface over the leaky-feeder radio (only near the main shaft).
name: mine
description: A tracked mine inspection robot with a telescopic mast, a gas sensor, headlights and a camera that drives between tunnels, shafts and its charging bay.

types:
  place: {description: a part of the mine the robot can drive to}
  tunnel: {parent: place, description: a horizontal tunnel (a drift)}
  shaft: {parent: place, description: "a vertical shaft, reached at its landing"}
  bay: {parent: place, description: the robot's charging bay}
  door: {description: a ventilation door between two places}
  wall: {description: "a wall of the mine: a rib, a face or a shaft lining"}
  pod: {description: a sensor pod the robot deploys and recovers}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  route: {args: [place, place], description: an open roadway leads from the first place to the second}
  door_between: {args: [door, place, place], description: the ventilation door separates the first place from the second}
  door_side: {args: [door, place], description: the ventilation door can be reached from the place}
  door_open: {args: [door], description: the ventilation door is open}
  wall_in: {args: [wall, place], description: the wall is at the place}
  cracked: {args: [wall], description: the wall shows cracks}
  has_signal: {args: [place], description: the leaky-feeder radio reaches the surface from the place}
  mast_raised: {description: the robot's telescopic mast is extended}
  lights_on: {description: the robot's headlights are on}
  battery_full: {description: the robot's battery is fully charged}
  carrying: {args: [pod], description: the pod sits in the robot's pod rack}
  pod_at: {args: [pod, place], description: the pod is deployed at the place}
  gas_reading: {args: [place], description: "a gas reading (methane, carbon monoxide, oxygen) has been taken at the place"}
  temperature_logged: {args: [place], description: the air temperature at the place has been measured and logged}
  photographed: {args: [wall], description: the camera has photographed the wall}
  marked: {args: [wall, text], description: the mark has been sprayed on the wall in marker paint}
  radioed: {args: [text], description: the message has been radioed to the surface}
  report_sent: {description: the surface control room has received the inspection report}
  waited: {args: [float], description: the robot has waited that many minutes}

capabilities:
  - name: drive_to
    description: Drives along an open roadway to a neighbouring place. The mast must be lowered.
    parameters:
      destination: place
      speed: {type: float, min: 0.5, max: 8, default: 3, description: speed in kilometres per hour (km/h)}
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), "route(from, destination)", not mast_raised]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [locomotion]
    invoke: {ros_action: mine/drive_to}
    phrases: ["drive to {destination}", "go to {destination}"]

  - name: pass_door
    description: Drives through an open ventilation door to the place on its other side. The mast must be lowered.
    parameters:
      door: door
      from: {type: place, planning_only: true}
      to: {type: place, planning_only: true}
    preconditions: [robot_at(from), "door_between(door, from, to)", door_open(door), not mast_raised]
    effects: [robot_at(to), not robot_at(from)]
    cost: 2
    tags: [locomotion]
    invoke: {ros_action: mine/pass_door}
    phrases: ["drive through {door}", "pass through {door}"]

  - name: open_door
    description: Opens a ventilation door next to the robot.
    parameters:
      door: door
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "door_side(door, at)", not door_open(door)]
    effects: [door_open(door)]
    tags: [doors]
    invoke: {ros_action: mine/open_door}
    phrases: ["open {door}"]

  - name: close_door
    description: Closes an open ventilation door next to the robot.
    parameters:
      door: door
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "door_side(door, at)", door_open(door)]
    effects: [not door_open(door)]
    tags: [doors]
    invoke: {ros_action: mine/close_door}
    phrases: ["close {door}", "shut {door}"]

  - name: raise_mast
    description: Extends the telescopic mast that carries the gas sensor.
    parameters:
      height: {type: float, min: 0.5, max: 3, default: 2, description: height in metres}
    preconditions: [not mast_raised]
    effects: [mast_raised]
    tags: [mast]
    invoke: {ros_action: mine/mast_extend}
    phrases: ["raise the mast", "extend the mast to {height}"]

  - name: lower_mast
    description: Retracts the telescopic mast so the robot can drive.
    preconditions: [mast_raised]
    effects: [not mast_raised]
    tags: [mast]
    invoke: {ros_action: mine/mast_retract}
    phrases: ["lower the mast", "retract the mast"]

  - name: switch_lights_on
    description: Switches the robot's headlights on.
    preconditions: [not lights_on]
    effects: [lights_on]
    tags: [lights]
    invoke: {ros_service: mine/lights_on}
    phrases: ["switch on the lights", "turn the headlights on"]

  - name: switch_lights_off
    description: Switches the robot's headlights off.
    preconditions: [lights_on]
    effects: [not lights_on]
    tags: [lights]
    invoke: {ros_service: mine/lights_off}
    phrases: ["switch off the lights", "turn the headlights off"]

  - name: measure_gas
    description: Samples the air for methane, carbon monoxide and oxygen with the sensor on the raised mast.
    parameters:
      duration: {type: float, min: 5, max: 300, default: 30, description: sampling time in seconds}
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), mast_raised]
    effects: [gas_reading(at)]
    tags: [sensing]
    invoke: {ros_action: mine/measure_gas}
    phrases: ["measure the gas", "take a gas reading"]

  - name: measure_temperature
    description: Measures the air temperature where the robot is and logs it.
    parameters:
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at)]
    effects: [temperature_logged(at)]
    tags: [sensing]
    invoke: {ros_service: mine/measure_temperature}
    phrases: ["measure the temperature", "check the temperature"]

  - name: photograph_wall
    description: Photographs a wall at the robot's place with the camera; needs the headlights on.
    parameters:
      wall: wall
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "wall_in(wall, at)", lights_on]
    effects: [photographed(wall)]
    tags: [camera]
    invoke: {ros_action: mine/photograph}
    phrases: ["photograph {wall}", "take a picture of {wall}"]

  - name: place_pod
    description: Takes a sensor pod from the pod rack and sets it down at the robot's place.
    parameters:
      pod: pod
      at: {type: place, planning_only: true}
    preconditions: [carrying(pod), robot_at(at)]
    effects: ["pod_at(pod, at)", not carrying(pod)]
    tags: [pods]
    invoke: {ros_action: mine/place_pod}
    phrases: ["place {pod}", "deploy {pod}"]

  - name: collect_pod
    description: Picks up a deployed sensor pod at the robot's place and stows it in the pod rack.
    parameters:
      pod: pod
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "pod_at(pod, at)"]
    effects: [carrying(pod), "not pod_at(pod, at)"]
    tags: [pods]
    invoke: {ros_action: mine/collect_pod}
    phrases: ["collect {pod}", "recover {pod}"]

  - name: spray_marker
    description: Sprays a mark on a wall at the robot's place with marker paint.
    parameters:
      wall: wall
      mark: {type: text, description: the text or symbol to spray}
      colour: {type: text, choices: [orange, white, yellow], default: orange, description: the paint colour}
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "wall_in(wall, at)"]
    effects: ["marked(wall, mark)"]
    tags: [marking]
    invoke: {ros_action: mine/spray}
    phrases: ["spray {mark} on {wall}", "paint {mark} on {wall} in {colour}"]

  - name: radio_surface
    description: Radios a message to the surface over the leaky feeder; needs a place with signal.
    parameters:
      message: {type: text, description: the message to send}
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), has_signal(at)]
    effects: [radioed(message)]
    tags: [comms]
    invoke: {ros_service: mine/radio}
    phrases: ["radio the surface {message}", "tell the surface {message}"]

  - name: transmit_log
    description: Uploads the inspection log to the surface control room; needs a place with signal.
    parameters:
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), has_signal(at)]
    effects: [report_sent]
    tags: [comms]
    invoke: {ros_service: mine/upload_log}
    phrases: ["upload the log", "transmit the log"]

  - name: wait
    description: Holds position for a number of minutes.
    parameters:
      minutes: {type: float, min: 0, exclusive_min: true, max: 120, description: minutes}
    effects: [waited(minutes)]
    tags: [timing]
    invoke: {ros_action: mine/wait}
    phrases: ["wait {minutes} minutes", "hold position for {minutes} minutes"]

  - name: charge
    description: Charges the battery at the charging bay.
    parameters:
      at: {type: bay, planning_only: true}
    preconditions: [robot_at(at), not battery_full]
    effects: [battery_full]
    tags: [energy]
    invoke: {ros_service: mine/charge}
    phrases: ["charge the battery", "recharge"]

world:
  objects:
    charging_bay: {type: bay, aliases: [bay, charger, charging station]}
    main_shaft: {type: shaft, aliases: [hoist shaft]}
    vent_shaft: {type: shaft, aliases: [ventilation shaft, return shaft]}
    tunnel_1: tunnel
    tunnel_2: tunnel
    tunnel_3: tunnel
    tunnel_4: {type: tunnel, aliases: [old workings]}
    door_a: {type: door, aliases: [ventilation door, vent door]}
    door_b: {type: door, aliases: [ventilation door, vent door]}
    t1_face: {type: wall, aliases: [face, working face], description: the face at the end of tunnel 1}
    t2_left_rib: {type: wall, aliases: [rib], attributes: {side: left}}
    t2_right_rib: {type: wall, aliases: [rib], attributes: {side: right}}
    t3_face: {type: wall, aliases: [face, working face], description: the face at the end of tunnel 3}
    t4_face: {type: wall, aliases: [face], description: the old face at the end of tunnel 4}
    shaft_lining: {type: wall, aliases: [lining, shaft wall], description: the concrete lining of the main shaft}
    pod_1: {type: pod, aliases: [sensor pod], attributes: {colour: red, size: small, sensor: gas}}
    pod_2: {type: pod, aliases: [sensor pod], attributes: {colour: yellow, size: large, sensor: seismic}}
    pod_3: {type: pod, aliases: [sensor pod], attributes: {colour: blue, size: small, sensor: gas}}
    pod_4: {type: pod, aliases: [sensor pod], attributes: {colour: yellow, size: small, sensor: gas}}
    pod_5: {type: pod, aliases: [sensor pod], attributes: {colour: green, size: large, sensor: seismic}}
  facts:
    - robot_at(charging_bay)
    - "route(charging_bay, main_shaft)"
    - "route(main_shaft, charging_bay)"
    - "route(main_shaft, tunnel_1)"
    - "route(tunnel_1, main_shaft)"
    - "route(main_shaft, tunnel_2)"
    - "route(tunnel_2, main_shaft)"
    - "route(tunnel_3, tunnel_4)"
    - "route(tunnel_4, tunnel_3)"
    - "door_between(door_a, tunnel_2, tunnel_3)"
    - "door_between(door_a, tunnel_3, tunnel_2)"
    - "door_between(door_b, tunnel_1, vent_shaft)"
    - "door_between(door_b, vent_shaft, tunnel_1)"
    - "door_side(door_a, tunnel_2)"
    - "door_side(door_a, tunnel_3)"
    - "door_side(door_b, tunnel_1)"
    - "door_side(door_b, vent_shaft)"
    - "wall_in(t1_face, tunnel_1)"
    - "wall_in(t2_left_rib, tunnel_2)"
    - "wall_in(t2_right_rib, tunnel_2)"
    - "wall_in(t3_face, tunnel_3)"
    - "wall_in(t4_face, tunnel_4)"
    - "wall_in(shaft_lining, main_shaft)"
    - cracked(t4_face)
    - has_signal(charging_bay)
    - has_signal(main_shaft)
    - carrying(pod_1)
    - carrying(pod_2)
    - "pod_at(pod_3, tunnel_4)"
    - "pod_at(pod_4, tunnel_1)"
    - "pod_at(pod_5, vent_shaft)"
