# A workshop robot in a small bicycle repair shop: it wheels bikes between the rack, the wash bay,
# the repair stand and the till, clamps one bike at a time on the stand, fetches parts and tools,
# fits parts, oils chains, pumps tyres to a set pressure, washes bikes, writes repair tags and
# hands finished bikes back to their owners. It has one gripper and a work light on its head.
name: bikeshop
description: A bicycle repair shop robot that wheels bikes around the shop, clamps them on the repair stand, fits parts, oils chains, pumps tyres, washes bikes, tags them and hands them back to their owners.

types:
  place: {description: a spot in the shop the robot can go to}
  stand: {parent: place, description: the repair stand that clamps one bike at a time}
  bay: {parent: place, description: the wash bay with the hose and brushes}
  shelf: {parent: place, description: a shelf where spare parts are kept}
  counter: {parent: place, description: "the shop counter with the till, where customers collect bikes"}
  bike: {description: a customer's bicycle in for repair}
  item: {description: a small thing the robot can carry in its gripper}
  part: {parent: item, description: a spare part that can be fitted to a bike}
  tube: {parent: part, description: an inner tube}
  tyre: {parent: part, description: a tyre}
  tool: {parent: item, description: a workshop tool}
  lube: {parent: item, description: a bottle of chain lubricant}
  person: {description: a customer or a member of staff}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  bike_at: {args: [bike, place], description: the bike stands at the place}
  on_wheels: {args: [bike], description: the bike stands on its own wheels and can be wheeled around}
  on_stand: {args: [bike], description: the bike is clamped on the repair stand}
  stand_empty: {description: no bike is clamped on the repair stand}
  item_at: {args: [item, place], description: the item lies at the place}
  holding: {args: [item], description: the robot holds the item in its gripper}
  hands_free: {description: the robot's gripper is empty}
  work_light_on: {description: the work light on the robot's head is switched on}
  fits: {args: [part, bike], description: the part is the right size for the bike}
  fitted: {args: [part, bike], description: the part has been fitted to the bike}
  chain_oiled: {args: [bike], description: the bike's chain has been oiled}
  inflated: {args: [bike, int], description: the bike's tyres have been pumped to this pressure in psi}
  muddy: {args: [bike], description: the bike is covered in mud}
  washed: {args: [bike], description: the bike has been washed}
  flat: {args: [bike], description: the bike has a flat tyre}
  tagged: {args: [bike, text], description: a repair tag with this text hangs on the bike}
  owns: {args: [person, bike], description: the person owns the bike}
  handed_back: {args: [bike, person], description: the bike has been handed back to the person}

capabilities:
  - name: go_to
    description: Drives the robot to a place in the shop.
    parameters:
      place: place
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from)]
    effects: [robot_at(place), not robot_at(from)]
    cost: 1
    tags: [locomotion]
    invoke: {ros_action: bikeshop/navigate}
    phrases: ["go to the {place}", "drive to the {place}", "move to the {place}"]

  - name: wheel_bike
    description: Wheels a bike that stands on its wheels from where it is to another place, walking beside it with the gripper on the handlebar.
    parameters:
      bike: bike
      destination: place
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), "bike_at(bike, from)", on_wheels(bike), hands_free, from != destination]
    effects: [robot_at(destination), not robot_at(from), "bike_at(bike, destination)", "not bike_at(bike, from)"]
    cost: 2
    tags: [locomotion, bikes]
    invoke: {ros_action: bikeshop/wheel_bike}
    phrases: ["wheel the {bike} to the {destination}", "push the {bike} to the {destination}", "roll the {bike} over to the {destination}"]

  - name: mount_on_stand
    description: Lifts a bike that stands at the repair stand into the stand and clamps it.
    parameters:
      bike: bike
      stand: {type: stand, planning_only: true}
    preconditions: [robot_at(stand), "bike_at(bike, stand)", on_wheels(bike), stand_empty, hands_free]
    effects: [on_stand(bike), not on_wheels(bike), not stand_empty]
    tags: [bikes]
    invoke: {ros_action: bikeshop/mount}
    phrases: ["put the {bike} on the stand", "clamp the {bike} on the stand", "mount the {bike} on the repair stand"]

  - name: take_off_stand
    description: Unclamps the bike on the repair stand and lowers it onto its wheels.
    parameters:
      bike: bike
      stand: {type: stand, planning_only: true}
    preconditions: [robot_at(stand), on_stand(bike), hands_free]
    effects: [on_wheels(bike), stand_empty, not on_stand(bike)]
    tags: [bikes]
    invoke: {ros_action: bikeshop/unmount}
    phrases: ["take the {bike} off the stand", "unclamp the {bike}", "lower the {bike} from the stand"]

  - name: pick_up
    description: Picks up an item at the robot's place with the gripper.
    parameters:
      item: item
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_at(item, at)", hands_free]
    effects: [holding(item), not hands_free, "not item_at(item, at)"]
    tags: [manipulation]
    invoke: {ros_action: bikeshop/pick}
    phrases: ["pick up the {item}", "grab the {item}", "fetch the {item}"]

  - name: put_down
    description: Puts the held item down at the robot's place.
    parameters:
      item: item
      place: place
    preconditions: [holding(item), robot_at(place)]
    effects: ["item_at(item, place)", hands_free, not holding(item)]
    tags: [manipulation]
    invoke: {ros_action: bikeshop/place}
    phrases: ["put the {item} on the {place}", "put down the {item}", "leave the {item} at the {place}"]

  - name: fit_part
    description: Fits a held spare part (an inner tube, a tyre, a chain, brake pads) to the bike clamped on the repair stand; the part must be the right size for the bike.
    parameters:
      part: part
      bike: bike
      stand: {type: stand, planning_only: true}
    preconditions: [holding(part), on_stand(bike), robot_at(stand), "fits(part, bike)"]
    effects: ["fitted(part, bike)", hands_free, not holding(part)]
    tags: [repair]
    invoke: {ros_action: bikeshop/fit_part}
    phrases: ["fit the {part} to the {bike}", "install the {part} on the {bike}", "replace the {part} on the {bike}"]

  - name: oil_chain
    description: Oils the chain of the bike clamped on the repair stand with the chain oil the robot holds.
    parameters:
      bike: bike
      oil: {type: lube, planning_only: true}
      stand: {type: stand, planning_only: true}
    preconditions: [holding(oil), on_stand(bike), robot_at(stand)]
    effects: [chain_oiled(bike)]
    tags: [repair]
    invoke: {ros_action: bikeshop/oil_chain}
    phrases: ["oil the chain of the {bike}", "lube the chain on the {bike}", "oil the {bike}"]

  - name: inflate_tyres
    description: Sets the floor pump to a pressure and pumps both tyres of the bike on the repair stand up to it.
    parameters:
      bike: bike
      pressure: {type: int, min: 20, max: 120, default: 60, description: tyre pressure in psi}
      stand: {type: stand, planning_only: true}
    preconditions: [on_stand(bike), robot_at(stand), hands_free]
    effects: ["inflated(bike, pressure)"]
    tags: [repair]
    invoke: {ros_action: bikeshop/inflate}
    phrases: ["pump up the tyres of the {bike} to {pressure} psi", "inflate the {bike} to {pressure} psi", "pump the {bike} to {pressure} psi"]

  - name: wash_bike
    description: Hoses down and brushes a bike standing in the wash bay.
    parameters:
      bike: bike
      bay: {type: bay, planning_only: true}
    preconditions: [robot_at(bay), "bike_at(bike, bay)", on_wheels(bike), hands_free]
    effects: [washed(bike), not muddy(bike)]
    tags: [cleaning]
    invoke: {ros_action: bikeshop/wash}
    phrases: ["wash the {bike}", "clean the {bike}", "hose down the {bike}"]

  - name: write_tag
    description: Writes a text on a repair tag and ties the tag to a bike at the robot's place.
    parameters:
      bike: bike
      text: {type: text, description: the words written on the tag}
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "bike_at(bike, at)", hands_free]
    effects: ["tagged(bike, text)"]
    tags: [admin]
    invoke: {ros_service: bikeshop/write_tag}
    phrases: ["tag the {bike} with {text}", "write {text} on a tag for the {bike}", "label the {bike} {text}"]

  - name: hand_back
    description: Hands a bike standing at the counter back to its owner.
    parameters:
      bike: bike
      owner: person
      at: {type: counter, planning_only: true}
    preconditions: [robot_at(at), "bike_at(bike, at)", on_wheels(bike), "owns(owner, bike)", hands_free]
    effects: ["handed_back(bike, owner)", "not bike_at(bike, at)"]
    tags: [customers]
    invoke: {ros_action: bikeshop/hand_back}
    phrases: ["hand the {bike} back to {owner}", "give the {bike} back to {owner}", "return the {bike} to {owner}"]

  - name: switch_light_on
    description: Switches on the work light on the robot's head.
    effects: [work_light_on]
    tags: [lighting]
    invoke: {ros_service: bikeshop/light_on}
    phrases: ["switch on the work light", "turn on your light", "light up"]

  - name: switch_light_off
    description: Switches off the work light on the robot's head.
    effects: [not work_light_on]
    tags: [lighting]
    invoke: {ros_service: bikeshop/light_off}
    phrases: ["switch off the work light", "turn off your light"]

world:
  objects:
    workbench: {type: place, aliases: [bench]}
    tool_wall: {type: place, aliases: [pegboard, tool board]}
    parts_shelf: {type: shelf, aliases: [shelf]}
    repair_stand: {type: stand, aliases: [stand, work stand]}
    wash_bay: {type: bay, aliases: [wash area]}
    till_counter: {type: counter, aliases: [counter, till, front desk]}
    bike_rack: {type: place, aliases: [rack]}
    bike_1: {type: bike, aliases: [bicycle, road bike], attributes: {colour: red, owner: priya, size: large}}
    bike_2: {type: bike, aliases: [bicycle, mountain bike, mtb], attributes: {colour: grey, owner: tom, size: large}}
    bike_3: {type: bike, aliases: [bicycle, road bike], attributes: {colour: blue, owner: priya, size: large}}
    bike_4: {type: bike, aliases: [bicycle, kids bike, "kid's bike", "child's bike"], attributes: {colour: green, owner: tom, size: small}}
    bike_5: {type: bike, aliases: [bicycle, city bike, commuter], attributes: {colour: black, owner: lena, size: large}}
    tube_1: {type: tube, aliases: [inner tube], attributes: {size: small}}
    tube_2: {type: tube, aliases: [inner tube], attributes: {size: large}}
    slick_tyre: {type: tyre, aliases: [road tyre], attributes: {colour: black, width: narrow}}
    knobbly_tyre: {type: tyre, aliases: [mountain tyre], attributes: {colour: tan, width: wide}}
    new_chain: {type: part, aliases: [spare chain]}
    brake_pads: {type: part, aliases: [pads]}
    chain_oil: {type: lube, aliases: [oil, lube]}
    torque_wrench: {type: tool, aliases: [wrench]}
    levers_1: {type: tool, aliases: [tyre levers], attributes: {colour: blue}}
    levers_2: {type: tool, aliases: [tyre levers], attributes: {colour: yellow}}
    allen_keys: {type: tool, aliases: [hex keys]}
    priya: {type: person, description: a customer}
    tom: {type: person, description: a customer}
    lena: {type: person, description: a customer}
    marco: {type: person, description: the shop's mechanic}
  facts:
    - robot_at(till_counter)
    - hands_free
    - "bike_at(bike_1, bike_rack)"
    - on_wheels(bike_1)
    - "bike_at(bike_2, wash_bay)"
    - on_wheels(bike_2)
    - muddy(bike_2)
    - "bike_at(bike_3, repair_stand)"
    - on_stand(bike_3)
    - "bike_at(bike_4, bike_rack)"
    - on_wheels(bike_4)
    - flat(bike_4)
    - "bike_at(bike_5, till_counter)"
    - on_wheels(bike_5)
    - "item_at(tube_1, parts_shelf)"
    - "item_at(tube_2, parts_shelf)"
    - "item_at(slick_tyre, parts_shelf)"
    - "item_at(knobbly_tyre, parts_shelf)"
    - "item_at(new_chain, parts_shelf)"
    - "item_at(brake_pads, parts_shelf)"
    - "item_at(chain_oil, workbench)"
    - "item_at(torque_wrench, tool_wall)"
    - "item_at(levers_1, tool_wall)"
    - "item_at(levers_2, workbench)"
    - "item_at(allen_keys, tool_wall)"
    - "owns(priya, bike_1)"
    - "owns(priya, bike_3)"
    - "owns(tom, bike_2)"
    - "owns(tom, bike_4)"
    - "owns(lena, bike_5)"
    - "fits(tube_1, bike_4)"
    - "fits(tube_2, bike_1)"
    - "fits(tube_2, bike_2)"
    - "fits(tube_2, bike_3)"
    - "fits(tube_2, bike_5)"
    - "fits(slick_tyre, bike_1)"
    - "fits(slick_tyre, bike_3)"
    - "fits(slick_tyre, bike_5)"
    - "fits(knobbly_tyre, bike_2)"
    - "fits(new_chain, bike_1)"
    - "fits(new_chain, bike_2)"
    - "fits(new_chain, bike_3)"
    - "fits(new_chain, bike_5)"
    - "fits(brake_pads, bike_1)"
    - "fits(brake_pads, bike_2)"
    - "fits(brake_pads, bike_3)"
    - "fits(brake_pads, bike_4)"
    - "fits(brake_pads, bike_5)"
