# A pool-maintenance robot for a public swimming pool: it drives around the deck, skims the
# surface with a net on its telescopic arm, vacuums the lanes, empties skimmer baskets, carries
# chemicals from the stores and doses the water, rolls the pool covers on and off, tests the
# water and makes announcements through its loudspeaker. An amber warning beacon on its mast
# must be on while it vacuums; its arm must be folded down while it drives.
name: pool
description: A swimming-pool maintenance robot that skims, vacuums lanes, empties skimmers, doses chemicals, works the covers, tests the water and makes announcements.

types:
  spot: {parent: object, description: a place on the pool grounds the robot can drive to}
  pool: {parent: spot, description: a basin of water with its own cover}
  lifeguard_chair: {parent: spot, description: a raised lifeguard chair on the deck}
  lane: {parent: object, description: a swimming lane of a pool}
  skimmer: {parent: object, description: a skimmer box with a basket in a pool wall}
  chemical: {parent: object, description: a container of pool chemical the robot can carry}

predicates:
  robot_at: {args: [spot], description: the robot is at the spot}
  arm_raised: {description: the robot's telescopic arm with the skimming net is raised}
  beacon_on: {description: the robot's amber warning beacon is flashing}
  lane_in: {args: [lane, pool], description: the lane belongs to the pool}
  dirty: {args: [lane], description: the lane floor has debris on it}
  vacuumed: {args: [lane], description: the lane floor has been vacuumed}
  skimmed: {args: [pool], description: leaves and debris have been netted off the pool surface}
  skimmer_at: {args: [skimmer, pool], description: the skimmer is in the wall of the pool}
  basket_full: {args: [skimmer], description: the skimmer basket is full of debris}
  emptied: {args: [skimmer], description: the skimmer basket has been emptied}
  stored_at: {args: [chemical, spot], description: the chemical container is stored at the spot}
  carrying: {args: [chemical], description: the robot carries the chemical container}
  dosed: {args: [chemical, pool, int], description: that many grams of the chemical were added to the pool}
  cover_closed: {args: [pool], description: the cover is pulled over the pool}
  water_tested: {args: [pool], description: the water of the pool was tested and a reading printed}
  announced: {args: [text], description: the robot announced the message over its loudspeaker}

capabilities:
  - name: drive_to
    description: Drives the robot across the deck to a spot. The arm must be folded down.
    parameters:
      destination: spot
      from: {type: spot, planning_only: true}
    preconditions: [robot_at(from), not arm_raised, from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    cost: 2
    tags: [mobility]
    phrases: ["drive to the {destination}", "go to the {destination}", "roll over to the {destination}"]

  - name: raise_arm
    description: Raises the telescopic arm that holds the skimming net.
    effects: [arm_raised]
    tags: [arm]
    phrases: ["raise your arm", "lift your arm", "extend the arm"]

  - name: lower_arm
    description: Lowers and folds the telescopic arm so the robot can drive.
    preconditions: [arm_raised]
    effects: [not arm_raised]
    tags: [arm]
    phrases: ["lower your arm", "fold the arm down", "retract the arm"]

  - name: switch_on_beacon
    description: Switches on the amber warning beacon that warns swimmers the robot is working.
    effects: [beacon_on]
    tags: [signal]
    phrases: ["switch on the beacon", "turn on your warning light"]

  - name: switch_off_beacon
    description: Switches off the amber warning beacon.
    preconditions: [beacon_on]
    effects: [not beacon_on]
    tags: [signal]
    phrases: ["switch off the beacon", "turn off your warning light"]

  - name: vacuum_lane
    description: Vacuums the floor of a lane with the arm folded down and the beacon flashing.
    parameters:
      lane: lane
      pool: {type: pool, planning_only: true}
    preconditions: [robot_at(pool), "lane_in(lane, pool)", beacon_on, not arm_raised, not cover_closed(pool)]
    effects: [vacuumed(lane), not dirty(lane)]
    cost: 3
    tags: [cleaning]
    phrases: ["vacuum {lane}", "hoover {lane}", "clean the floor of {lane}"]

  - name: skim_pool
    description: Skims leaves and debris off the surface of an uncovered pool with the net on the raised arm.
    parameters:
      pool: pool
    preconditions: [robot_at(pool), arm_raised, not cover_closed(pool)]
    effects: [skimmed(pool)]
    cost: 2
    tags: [cleaning]
    phrases: ["skim the {pool}", "net the leaves off the {pool}"]

  - name: empty_skimmer
    description: Lifts out the basket of a skimmer, empties it into the robot's bin and puts it back.
    parameters:
      skimmer: skimmer
      pool: {type: pool, planning_only: true}
    preconditions: [robot_at(pool), "skimmer_at(skimmer, pool)"]
    effects: [emptied(skimmer), not basket_full(skimmer)]
    tags: [cleaning]
    phrases: ["empty {skimmer}", "clear out {skimmer}"]

  - name: fetch_chemical
    description: Picks up a chemical container from the spot where it is stored.
    parameters:
      chemical: chemical
      at: {type: spot, planning_only: true}
    preconditions: [robot_at(at), "stored_at(chemical, at)"]
    effects: [carrying(chemical), "not stored_at(chemical, at)"]
    tags: [chemistry]
    phrases: ["fetch the {chemical}", "pick up the {chemical}", "grab the {chemical}", "collect the {chemical}"]

  - name: dose_pool
    description: Adds a measured amount of a carried chemical to an uncovered pool.
    parameters:
      chemical: chemical
      pool: pool
      amount: {type: int, min: 50, max: 2000, default: 250, description: grams}
    preconditions: [carrying(chemical), robot_at(pool), not cover_closed(pool)]
    effects: ["dosed(chemical, pool, amount)"]
    cost: 2
    tags: [chemistry]
    phrases: ["add {amount} grams of {chemical} to the {pool}", "dose the {pool} with {chemical}", "pour the {chemical} into the {pool}"]

  - name: close_cover
    description: Rolls the cover over a pool with the arm folded down.
    parameters:
      pool: pool
    preconditions: [robot_at(pool), not arm_raised, not cover_closed(pool)]
    effects: [cover_closed(pool)]
    tags: [covers]
    phrases: ["close the cover of the {pool}", "cover the {pool}", "pull the cover over the {pool}"]

  - name: open_cover
    description: Rolls the cover back off a pool with the arm folded down.
    parameters:
      pool: pool
    preconditions: [robot_at(pool), not arm_raised, cover_closed(pool)]
    effects: [not cover_closed(pool)]
    tags: [covers]
    phrases: ["open the cover of the {pool}", "uncover the {pool}", "roll back the cover on the {pool}"]

  - name: test_water
    description: Takes a water sample from an uncovered pool, measures chlorine and pH and prints the reading.
    parameters:
      pool: pool
    preconditions: [robot_at(pool), not cover_closed(pool)]
    effects: [water_tested(pool)]
    tags: [chemistry]
    phrases: ["test the water in the {pool}", "take a water reading of the {pool}", "check the chemistry of the {pool}"]

  - name: announce
    description: Announces a message to the swimmers over the loudspeaker.
    parameters:
      message: {type: text, description: the words to announce}
    effects: [announced(message)]
    tags: [speech]
    phrases: ["announce {message}", "say {message}", "tell the swimmers {message}"]

world:
  objects:
    dock: {type: spot, aliases: [charging bay, charger, base], description: where the robot charges}
    pump_room: {type: spot, aliases: [plant room, pump house]}
    chem_shed: {type: spot, aliases: [chemical shed, chemical store, chem store]}
    office: {type: spot, aliases: [front office]}
    main_pool: {type: pool, aliases: [main pool, big pool, lap pool]}
    kiddie_pool: {type: pool, aliases: [kiddie pool, paddling pool, kids pool, wading pool]}
    spa: {type: pool, aliases: [hot tub, jacuzzi, whirlpool]}
    chair_red: {type: lifeguard_chair, aliases: [lifeguard chair, chair], attributes: {colour: red}}
    chair_grey: {type: lifeguard_chair, aliases: [lifeguard chair, chair], attributes: {colour: grey}}
    lane_1: {type: lane, aliases: [fast lane]}
    lane_2: {type: lane}
    lane_3: {type: lane}
    lane_4: {type: lane}
    lane_5: {type: lane}
    lane_6: {type: lane, aliases: [slow lane]}
    skimmer_1: skimmer
    skimmer_2: skimmer
    skimmer_3: skimmer
    skimmer_4: skimmer
    skimmer_5: skimmer
    chlorine_big: {type: chemical, aliases: [chlorine, chlorine bucket, bucket], attributes: {size: large}}
    chlorine_small: {type: chemical, aliases: [chlorine, chlorine bucket, bucket], attributes: {size: small}}
    ph_minus: {type: chemical, aliases: [ph minus, ph down, ph reducer, jug], attributes: {colour: red}}
    ph_plus: {type: chemical, aliases: [ph plus, ph up, ph increaser, jug], attributes: {colour: blue}}
    algaecide: {type: chemical, aliases: [algae killer, bottle]}
    clarifier: {type: chemical, aliases: [water clarifier, bottle]}
  facts:
    - robot_at(dock)
    - cover_closed(main_pool)
    - cover_closed(spa)
    - "lane_in(lane_1, main_pool)"
    - "lane_in(lane_2, main_pool)"
    - "lane_in(lane_3, main_pool)"
    - "lane_in(lane_4, main_pool)"
    - "lane_in(lane_5, main_pool)"
    - "lane_in(lane_6, main_pool)"
    - dirty(lane_2)
    - dirty(lane_5)
    - "skimmer_at(skimmer_1, main_pool)"
    - "skimmer_at(skimmer_2, main_pool)"
    - "skimmer_at(skimmer_3, main_pool)"
    - "skimmer_at(skimmer_4, kiddie_pool)"
    - "skimmer_at(skimmer_5, spa)"
    - basket_full(skimmer_1)
    - basket_full(skimmer_3)
    - basket_full(skimmer_5)
    - "stored_at(chlorine_big, chem_shed)"
    - "stored_at(chlorine_small, chem_shed)"
    - "stored_at(ph_minus, chem_shed)"
    - "stored_at(ph_plus, chem_shed)"
    - "stored_at(algaecide, chem_shed)"
    - "stored_at(clarifier, pump_room)"
