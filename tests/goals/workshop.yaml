# A workshop robot written for the interpreter's tests (not a dev-set domain): tools on benches
# and a wall, machines that are switched on and off, a lockable cabinet, dusty benches, parts
# to paint and bolts to tighten, lights with a state, and announcements.
name: workshop
description: A workshop robot that drives between benches, the tool wall, the cabinet and its charger, fetches and returns tools, runs and stops machines, locks the cabinet, cleans benches, paints parts and tightens bolts.

types:
  place: {description: somewhere the robot can drive to}
  bench: {parent: place, description: a work bench}
  cabinet: {parent: place, description: a tool cabinet with a lock}
  tool: {description: a hand tool}
  machine: {description: a machine tool that is switched on or off}
  part: {description: a workpiece}
  worker: {description: a person in the workshop}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  tool_at: {args: [tool, place], description: the tool lies at the place}
  holding: {args: [tool], description: the robot holds the tool}
  gripper_empty: {description: the robot holds nothing}
  machine_at: {args: [machine, place], description: the machine stands at the place}
  running: {args: [machine], description: the machine is running}
  locked: {args: [cabinet], description: the cabinet is locked}
  dusty: {args: [bench], description: the bench is covered in dust}
  part_at: {args: [part, place], description: the part lies at the place}
  painted: {args: [part, text], description: the part has been painted in that colour}
  tightened: {args: [part, int], description: the bolts of the part are tightened to that torque}
  lights: {args: [text], description: the workshop lights are in this state}
  given: {args: [tool, worker], description: the worker has been handed the tool}
  worker_at: {args: [worker, place], description: the worker stands at the place}
  announced: {args: [text], description: the robot has announced the message}
  waited: {args: [int], description: the robot has waited that many minutes}
  alarm_at: {args: [int, int], description: the shift alarm is set to that hour and minute}
  told: {args: [worker, text], description: the worker has been told the message}

constants:
  scrap_bin: place

capabilities:
  - name: drive_to
    description: Drives to a place.
    parameters:
      destination: place
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    phrases: ["drive to {destination}", "go to {destination}"]

  - name: fetch_tool
    description: Takes a tool from the place the robot is at; a locked cabinet must be unlocked first.
    parameters:
      tool: tool
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "tool_at(tool, at)", gripper_empty, not locked(at)]
    effects: [holding(tool), not gripper_empty, "not tool_at(tool, at)"]
    phrases: ["fetch the {tool}", "pick up the {tool}"]

  - name: put_tool
    description: Puts the held tool down at the place the robot is at.
    parameters:
      tool: tool
      place: place
    preconditions: [holding(tool), robot_at(place)]
    effects: ["tool_at(tool, place)", gripper_empty, not holding(tool)]
    phrases: ["put the {tool} on {place}"]

  - name: hand_over
    description: Hands the held tool to a worker at the robot's place.
    parameters:
      tool: tool
      worker: worker
      at: {type: place, planning_only: true}
    preconditions: [holding(tool), robot_at(at), "worker_at(worker, at)"]
    effects: ["given(tool, worker)", gripper_empty, not holding(tool)]
    phrases: ["give the {tool} to {worker}"]

  - name: start_machine
    description: Starts a machine at the robot's place.
    parameters:
      machine: machine
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "machine_at(machine, at)", not running(machine)]
    effects: [running(machine)]
    phrases: ["start the {machine}"]

  - name: stop_machine
    description: Stops a machine at the robot's place.
    parameters:
      machine: machine
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "machine_at(machine, at)", running(machine)]
    effects: [not running(machine)]
    phrases: ["stop the {machine}"]

  - name: lock_cabinet
    description: Locks the cabinet the robot is at.
    parameters:
      cabinet: cabinet
    preconditions: [robot_at(cabinet), not locked(cabinet)]
    effects: [locked(cabinet)]
    phrases: ["lock the {cabinet}"]

  - name: unlock_cabinet
    description: Unlocks the cabinet the robot is at.
    parameters:
      cabinet: cabinet
    preconditions: [robot_at(cabinet), locked(cabinet)]
    effects: [not locked(cabinet)]

  - name: dust_bench
    description: Vacuums the dust off a bench the robot is at.
    parameters:
      bench: bench
    preconditions: [robot_at(bench), dusty(bench)]
    effects: [not dusty(bench)]

  - name: paint_part
    description: Sprays a part at the robot's place in a colour.
    parameters:
      part: part
      colour: {type: text, choices: [red, green, grey], description: the paint colour}
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "part_at(part, at)"]
    effects: ["painted(part, colour)"]
    phrases: ["paint the {part} {colour}"]

  - name: tighten_bolts
    description: Tightens the bolts of a part at the robot's place to a torque.
    parameters:
      part: part
      torque: {type: int, min: 5, max: 50, default: 20, description: torque in newton metres}
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "part_at(part, at)"]
    effects: ["tightened(part, torque)"]
    phrases: ["tighten the {part} to {torque} newton metres"]

  - name: set_lights
    description: Switches the workshop lights on or off.
    parameters:
      state: {type: text, choices: ["on", "off"]}
    effects: [lights(state)]
    phrases: ["switch the lights {state}"]

  - name: announce
    description: Announces a message over the speaker.
    parameters:
      message: text
    effects: [announced(message)]
    phrases: ["announce {message}"]

  - name: pause
    description: Waits for a number of minutes.
    parameters:
      minutes: {type: int, min: 1, max: 60, description: minutes}
    effects: [waited(minutes)]
    phrases: ["wait {minutes} minutes"]

  - name: scrap_tool
    description: Drops the held tool into the scrap bin.
    parameters:
      tool: tool
    preconditions: [holding(tool), robot_at(scrap_bin)]
    effects: ["tool_at(tool, scrap_bin)", gripper_empty, not holding(tool)]

  - name: set_alarm
    description: Sets the shift alarm to a time of day on the 24-hour clock.
    parameters:
      hour: {type: int, min: 0, max: 23, description: hour of the day}
      minute: {type: int, min: 0, max: 59, default: 0, description: minutes past the hour}
    effects: ["alarm_at(hour, minute)"]

  - name: call_worker
    description: Calls a worker on the intercom and says a message.
    parameters:
      worker: worker
      message: text
    effects: ["told(worker, message)"]
    phrases: ["call {worker} and say {message}"]

world:
  objects:
    charger: {type: place, aliases: [dock, charging point]}
    bench_1: {type: bench, aliases: [bench, workbench], attributes: {position: window}}
    bench_2: {type: bench, aliases: [bench, workbench], attributes: {position: door}}
    tool_wall: {type: place, aliases: [wall, tool board]}
    steel_cabinet: {type: cabinet, aliases: [cabinet, locker], attributes: {colour: grey}}
    wrench_1: {type: tool, aliases: [wrench, spanner], attributes: {colour: red, size: large}}
    wrench_2: {type: tool, aliases: [wrench, spanner], attributes: {colour: blue, size: small}}
    drill: {type: tool, aliases: [power drill], attributes: {kind: cordless drill, colour: yellow, owner: dr_kim}}
    hammer: {type: tool, attributes: {kind: claw hammer, owner: sam}}
    lathe: {type: machine, attributes: {kind: metal lathe}}
    saw: {type: machine, aliases: [band saw]}
    bracket: {type: part, aliases: [steel bracket]}
    frame: {type: part, aliases: [bike frame]}
    sam: {type: worker, aliases: [Sam, welder]}
    dr_kim: {type: worker, aliases: [Dr. Kim, Kim, engineer]}
  facts:
    - robot_at(charger)
    - gripper_empty
    - "tool_at(wrench_1, tool_wall)"
    - "tool_at(wrench_2, bench_1)"
    - "tool_at(drill, steel_cabinet)"
    - "tool_at(hammer, bench_2)"
    - "machine_at(lathe, bench_1)"
    - "machine_at(saw, bench_2)"
    - running(saw)
    - locked(steel_cabinet)
    - dusty(bench_1)
    - dusty(bench_2)
    - "part_at(bracket, bench_1)"
    - "part_at(frame, bench_2)"
    - "worker_at(sam, bench_2)"
    - "worker_at(dr_kim, bench_1)"
