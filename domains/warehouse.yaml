# SPDX-License-Identifier: MIT
# An autonomous mobile robot (AMR) moving totes between shelves and stations, with a battery
# that each drive drains by one level and the charger refills.
name: warehouse
description: An AMR that drives between shelves, stations and a charger, carries one tote at a time, and recharges its battery.

types:
  location: {description: a place on the warehouse floor}
  shelf: {parent: location, description: a storage shelf}
  station: {parent: location, description: a packing or picking station}
  charger: {parent: location, description: a charging dock}
  tote: {description: a box the robot carries}
  level: {description: a battery charge level}

predicates:
  robot_at: {args: [location], description: the robot is at the location}
  tote_at: {args: [tote, location], description: the tote stands at the location}
  carrying: {args: [tote], description: the robot carries the tote}
  cargo_empty: {description: the robot carries nothing}
  battery: {args: [level], description: the battery is at this level}
  next_level: {args: [level, level], description: the second level is one above the first}

constants:
  full: level

capabilities:
  - name: drive_to
    description: Drives to a location; uses one battery level.
    parameters:
      destination: location
      speed: {type: float, min: 0.2, max: 2.0, default: 1.0, description: metres per second}
      from: {type: location, planning_only: true}
      level: {type: level, planning_only: true}
      lower: {type: level, planning_only: true}
    preconditions: [robot_at(from), battery(level), "next_level(lower, level)", from != destination]
    effects: [robot_at(destination), not robot_at(from), battery(lower), not battery(level)]
    cost: 2
    tags: [locomotion]
    invoke: {ros_action: amr/navigate, interface: nav2_msgs/action/NavigateToPose}
    phrases: ["drive to {destination}", "go to {destination}"]

  - name: pick_tote
    description: Lifts a tote at the robot's location.
    parameters:
      tote: tote
      at: {type: location, planning_only: true}
    preconditions: [robot_at(at), "tote_at(tote, at)", cargo_empty]
    effects: [carrying(tote), not cargo_empty, "not tote_at(tote, at)"]
    tags: [manipulation]
    invoke: {ros_action: amr/lift}
    phrases: ["pick up {tote}", "lift {tote}"]

  - name: drop_tote
    description: Sets the carried tote down at the robot's location.
    parameters:
      tote: tote
      at: {type: location, planning_only: true}
    preconditions: [carrying(tote), robot_at(at)]
    effects: ["tote_at(tote, at)", cargo_empty, not carrying(tote)]
    tags: [manipulation]
    invoke: {ros_action: amr/drop}
    phrases: ["drop {tote}", "put down {tote}"]

  - name: charge
    description: Charges the battery to full at a charger.
    parameters:
      at: {type: charger, planning_only: true}
      level: {type: level, planning_only: true}
    preconditions: [robot_at(at), battery(level), level != full]
    effects: [battery(full), not battery(level)]
    tags: [energy]
    invoke: {ros_service: amr/charge}
    phrases: ["charge", "recharge the battery"]

world:
  objects:
    shelf_a: shelf
    shelf_b: shelf
    shelf_c: shelf
    station_1: station
    station_2: station
    dock: {type: charger, aliases: [charger]}
    tote_1: tote
    tote_2: tote
    tote_3: tote
    empty: level
    low: level
    medium: level
    high: level
    full: level
  facts:
    - robot_at(dock)
    - battery(full)
    - cargo_empty
    - "tote_at(tote_1, shelf_a)"
    - "tote_at(tote_2, shelf_b)"
    - "tote_at(tote_3, shelf_c)"
    - "next_level(empty, low)"
    - "next_level(low, medium)"
    - "next_level(medium, high)"
    - "next_level(high, full)"
