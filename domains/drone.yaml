# SPDX-License-Identifier: MIT
# An inspection drone: take off, fly between waypoints (one battery level per leg), inspect
# targets, land, and recharge at its base.
name: drone
description: An inspection drone that takes off, flies between waypoints on a limited battery, inspects targets and lands.

types:
  waypoint: {description: a point the drone can fly to}
  base: {parent: waypoint, description: a landing pad with a charger}
  target: {description: something to inspect}
  level: {description: a battery charge level}

predicates:
  drone_at: {args: [waypoint]}
  flying: {description: the drone is in the air}
  landed: {description: the drone is on the ground}
  battery: {args: [level]}
  next_level: {args: [level, level], description: the second level is one above the first}
  target_at: {args: [target, waypoint], description: the target is seen from the waypoint}
  inspected: {args: [target], description: the target has been inspected}

constants:
  full: level

capabilities:
  - name: takeoff
    description: Takes off from the ground.
    parameters:
      altitude: {type: float, min: 2, max: 120, default: 10, description: metres}
    preconditions: [landed]
    effects: [flying, not landed]
    tags: [flight]
    invoke: {ros_action: drone/takeoff}
    phrases: ["take off", "launch"]

  - name: fly_to
    description: Flies to a waypoint; uses one battery level.
    parameters:
      waypoint: waypoint
      altitude: {type: float, min: 2, max: 120, default: 30, description: metres}
      from: {type: waypoint, planning_only: true}
      level: {type: level, planning_only: true}
      lower: {type: level, planning_only: true}
    preconditions: [flying, drone_at(from), battery(level), "next_level(lower, level)", from != waypoint]
    effects: [drone_at(waypoint), not drone_at(from), battery(lower), not battery(level)]
    tags: [flight]
    invoke: {ros_action: drone/fly_to}
    phrases: ["fly to {waypoint}", "go to {waypoint}"]

  - name: inspect
    description: Records an inspection of a target seen from the current waypoint.
    parameters:
      target: target
      at: {type: waypoint, planning_only: true}
    preconditions: [flying, drone_at(at), "target_at(target, at)"]
    effects: [inspected(target)]
    tags: [sensing]
    invoke: {ros_action: drone/inspect}
    phrases: ["inspect the {target}", "check the {target}"]

  - name: land
    description: Lands at the current waypoint.
    parameters:
      at: {type: waypoint, planning_only: true}
    preconditions: [flying, drone_at(at)]
    effects: [landed, not flying]
    tags: [flight]
    invoke: {ros_action: drone/land}
    phrases: ["land"]

  - name: recharge
    description: Recharges the battery to full while landed at a base.
    parameters:
      at: {type: base, planning_only: true}
      level: {type: level, planning_only: true}
    preconditions: [landed, drone_at(at), battery(level), level != full]
    effects: [battery(full), not battery(level)]
    tags: [energy]
    invoke: {ros_service: drone/recharge}
    phrases: ["recharge"]

world:
  objects:
    home_base: base
    north: waypoint
    east: waypoint
    south: waypoint
    west: waypoint
    tower: target
    bridge: target
    roof: target
    empty: level
    low: level
    mid: level
    high: level
    full: level
  facts:
    - drone_at(home_base)
    - landed
    - battery(full)
    - "target_at(tower, north)"
    - "target_at(bridge, east)"
    - "target_at(roof, south)"
    - "next_level(empty, low)"
    - "next_level(low, mid)"
    - "next_level(mid, high)"
    - "next_level(high, full)"
