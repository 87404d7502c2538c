# A straddle carrier in a small container port: it drives between the stacks, the trucks, the
# quay, the weighbridge and the reefer rack with its mast light on and its hoist up, lifts one
# container at a time with its spreader, weighs, inspects and seals containers, looks after the
# reefers' power and setpoints, and talks to control.
name: port
description: A robot straddle carrier that moves containers between stacks, trucks and the quay, weighs, inspects and seals them, and reports to control.

types:
  location: {description: a place in the container yard}
  stack: {parent: location, description: a row of stacked containers in the yard}
  truck: {parent: location, description: a road truck parked under the carrier's lane}
  quay: {parent: location, description: the quayside where ships are loaded}
  weighbridge: {parent: location, description: a weighbridge that weighs a carried container}
  reefer_rack: {parent: location, description: a rack with power points for refrigerated containers}
  depot: {parent: location, description: where the carrier parks between shifts}
  container: {description: a shipping container}
  reefer: {parent: container, description: a refrigerated container that needs power}

predicates:
  carrier_at: {args: [location], description: the straddle carrier is at the location}
  container_at: {args: [container, location], description: the container stands at the location}
  lifting: {args: [container], description: the spreader holds the container}
  spreader_free: {description: the spreader holds no container}
  hoist_raised: {description: the hoist and spreader are raised to travel height}
  mast_light_on: {description: the amber mast light on top of the carrier is on}
  weighed: {args: [container], description: the container's gross weight (VGM) has been measured and recorded}
  inspected: {args: [container], description: the container has been inspected}
  condition_logged: {args: [container, text], description: the inspection log gives this condition for the container}
  sealed: {args: [container], description: the container's doors carry a customs seal}
  powered: {args: [container], description: the reefer is plugged into a power point}
  setpoint: {args: [container, float], description: the reefer's temperature setpoint in degrees Celsius}
  displayed: {args: [text], description: the message board on the carrier's mast shows the message}
  radioed: {args: [text], description: control has been told the message over the radio}
  shift_report_sent: {description: the shift report with the list of moves has been sent to the terminal system}
  waited: {args: [float], description: the carrier has waited that many minutes}
  speed_limit: {args: [float], description: the carrier's top speed is limited to this many km/h}

capabilities:
  - name: drive_to
    description: Drives the carrier to a place in the yard. The mast light must be on and the hoist raised.
    parameters:
      destination: location
      speed: {type: float, min: 2, max: 25, default: 10, description: kilometres per hour (km/h)}
      from: {type: location, planning_only: true, description: where the carrier is before it moves}
    preconditions: [carrier_at(from), mast_light_on, hoist_raised, from != destination]
    effects: [carrier_at(destination), not carrier_at(from)]
    cost: 2
    tags: [driving]
    invoke: {ros_action: carrier/drive_to, interface: nav2_msgs/action/NavigateToPose}
    phrases: ["drive to {destination}", "go to {destination}", "move to {destination}"]

  - name: raise_hoist
    description: Raises the hoist and spreader to travel height.
    effects: [hoist_raised]
    tags: [hoist]
    invoke: {ros_action: carrier/hoist_up}
    phrases: ["raise the hoist", "hoist up"]

  - name: lower_hoist
    description: Lowers the hoist and spreader to the ground.
    effects: [not hoist_raised]
    tags: [hoist]
    invoke: {ros_action: carrier/hoist_down}
    phrases: ["lower the hoist", "hoist down"]

  - name: pick_up_container
    description: Locks the spreader onto a container at the carrier's place and lifts it. The hoist must be down and the spreader free; a reefer must be unplugged first.
    parameters:
      container: container
      at: {type: location, planning_only: true, description: where the container and the carrier are}
    preconditions: [carrier_at(at), "container_at(container, at)", spreader_free, not hoist_raised, not powered(container)]
    effects: [lifting(container), not spreader_free, "not container_at(container, at)"]
    tags: [handling]
    invoke: {ros_action: carrier/pick_up}
    phrases: ["pick up {container}", "lift {container}"]

  - name: set_down_container
    description: Sets the carried container down at the carrier's place (a stack, a truck, the quay) and unlocks the spreader. The hoist must be down.
    parameters:
      container: container
      destination: location
    preconditions: [lifting(container), carrier_at(destination), not hoist_raised]
    effects: ["container_at(container, destination)", spreader_free, not lifting(container)]
    tags: [handling]
    invoke: {ros_action: carrier/set_down}
    phrases: ["set down {container} at {destination}", "put {container} on {destination}", "land {container} on {destination}"]

  - name: switch_on_mast_light
    description: Switches the amber mast light on.
    effects: [mast_light_on]
    tags: [lights]
    invoke: {ros_service: carrier/mast_light_on}
    phrases: ["turn on the mast light", "switch the mast light on"]

  - name: switch_off_mast_light
    description: Switches the amber mast light off.
    effects: [not mast_light_on]
    tags: [lights]
    invoke: {ros_service: carrier/mast_light_off}
    phrases: ["turn off the mast light", "switch the mast light off"]

  - name: weigh_container
    description: Weighs the carried container on the weighbridge and records its gross weight.
    parameters:
      container: container
      at: {type: weighbridge, planning_only: true}
    preconditions: [lifting(container), carrier_at(at)]
    effects: [weighed(container)]
    tags: [checks]
    invoke: {ros_action: carrier/weigh}
    phrases: ["weigh {container}"]

  - name: inspect_container
    description: Inspects a container standing at the carrier's place with the cameras and logs its condition.
    parameters:
      container: container
      condition: {type: text, choices: [sound, damaged, leaking], default: sound, description: the condition to log}
      at: {type: location, planning_only: true}
    preconditions: [carrier_at(at), "container_at(container, at)"]
    effects: [inspected(container), "condition_logged(container, condition)"]
    tags: [checks]
    invoke: {ros_action: carrier/inspect}
    phrases: ["inspect {container}", "log the condition of {container} as {condition}"]

  - name: seal_container
    description: Fits a customs seal to the doors of an inspected container standing at the carrier's place.
    parameters:
      container: container
      seal_number: {type: text, default: auto, description: the number on the seal; auto takes the next seal in the magazine}
      at: {type: location, planning_only: true}
    preconditions: [carrier_at(at), "container_at(container, at)", inspected(container)]
    effects: [sealed(container)]
    tags: [checks]
    invoke: {ros_action: carrier/seal}
    phrases: ["seal {container}", "seal {container} with seal {seal_number}"]

  - name: plug_in_reefer
    description: Plugs a reefer on the reefer rack into its power point.
    parameters:
      container: reefer
      at: {type: reefer_rack, planning_only: true}
    preconditions: [carrier_at(at), "container_at(container, at)"]
    effects: [powered(container)]
    tags: [reefers]
    invoke: {ros_action: carrier/plug_in}
    phrases: ["plug in {container}", "connect {container} to power"]

  - name: unplug_reefer
    description: Unplugs a reefer from its power point so that it can be moved.
    parameters:
      container: reefer
      at: {type: location, planning_only: true}
    preconditions: [carrier_at(at), "container_at(container, at)", powered(container)]
    effects: [not powered(container)]
    tags: [reefers]
    invoke: {ros_action: carrier/unplug}
    phrases: ["unplug {container}", "disconnect {container}"]

  - name: set_reefer_temperature
    description: Sets the temperature setpoint of a plugged-in reefer at the carrier's place.
    parameters:
      container: reefer
      temperature: {type: float, min: -35, max: 30, description: degrees Celsius}
      at: {type: location, planning_only: true}
    preconditions: [carrier_at(at), "container_at(container, at)", powered(container)]
    effects: ["setpoint(container, temperature)"]
    tags: [reefers]
    invoke: {ros_service: carrier/reefer_setpoint}
    phrases: ["set {container} to {temperature} degrees", "set the temperature of {container} to {temperature}"]

  - name: show_message
    description: Shows a message on the message board on the carrier's mast.
    parameters:
      message: {type: text, description: the text to show}
    effects: [displayed(message)]
    tags: [comms]
    invoke: {ros_service: carrier/board}
    phrases: ["display {message}", "show {message} on the board"]

  - name: radio_control
    description: Sends a voice message to the control tower over the radio.
    parameters:
      message: {type: text, description: the message for control}
    effects: [radioed(message)]
    tags: [comms]
    invoke: {ros_service: carrier/radio}
    phrases: ["radio control {message}", "tell control {message}"]

  - name: close_shift
    description: Closes the shift and uploads the list of the shift's moves to the terminal system. The spreader must be free.
    preconditions: [spreader_free]
    effects: [shift_report_sent]
    tags: [comms]
    invoke: {ros_service: carrier/close_shift}
    phrases: ["close the shift", "end the shift"]

  - name: wait
    description: Waits in place for a number of minutes.
    parameters:
      duration: {type: float, min: 0, exclusive_min: true, max: 120, description: minutes}
    effects: [waited(duration)]
    tags: [timing]
    invoke: {ros_action: carrier/wait}
    phrases: ["wait {duration} minutes", "hold for {duration} minutes"]

  - name: set_speed_limit
    description: Limits the carrier's top speed.
    parameters:
      limit: {type: float, min: 2, max: 25, description: kilometres per hour (km/h)}
    effects: [speed_limit(limit)]
    tags: [driving]
    invoke: {ros_service: carrier/speed_limit}
    phrases: ["set the speed limit to {limit}", "limit the speed to {limit}"]

world:
  objects:
    depot: {type: depot, aliases: [garage, parking bay]}
    stack_a: {type: stack, aliases: [row a, block a]}
    stack_b: {type: stack, aliases: [row b, block b]}
    stack_c: {type: stack, aliases: [row c, block c]}
    truck_1: {type: truck, attributes: {haulier: Kessler}}
    truck_2: {type: truck, attributes: {haulier: Brandt}}
    quay: {type: quay, aliases: [quayside, berth]}
    weighbridge: {type: weighbridge, aliases: [scale, scales]}
    reefer_rack: {type: reefer_rack, aliases: [reefer stack, power rack]}
    box_101: {type: container, aliases: [box, container 101], attributes: {colour: blue, size: 40ft, line: Nordline}}
    box_102: {type: container, aliases: [box, container 102], attributes: {colour: blue, size: 20ft, line: Nordline}}
    box_103: {type: container, aliases: [box, container 103], attributes: {colour: red, size: 40ft, line: Sunway}}
    box_104: {type: container, aliases: [box, container 104], attributes: {colour: grey, size: 20ft, line: Sunway}}
    box_105: {type: container, aliases: [box, container 105], attributes: {colour: green, size: 40ft, line: Kaito}}
    box_106: {type: container, aliases: [box, container 106], attributes: {colour: yellow, size: 20ft, line: Nordline}}
    reefer_201: {type: reefer, aliases: [box, container 201], attributes: {colour: white, size: 40ft, line: Kaito}}
    reefer_202: {type: reefer, aliases: [box, container 202], attributes: {colour: white, size: 20ft, line: Sunway}}
  facts:
    - carrier_at(depot)
    - spreader_free
    - "container_at(box_101, stack_a)"
    - "container_at(box_102, stack_a)"
    - "container_at(box_103, stack_b)"
    - "container_at(box_104, stack_b)"
    - "container_at(box_105, stack_c)"
    - "container_at(box_106, truck_1)"
    - "container_at(reefer_201, reefer_rack)"
    - "container_at(reefer_202, reefer_rack)"
    - powered(reefer_201)
    - powered(reefer_202)
