# A guide and security robot in a small art museum: it moves between the entrance hall, three
# galleries, the security office and the lost-and-found desk, leads visitor groups on guided
# tours, describes exhibits, locks and unlocks display cases (only while the alarm zone of the
# gallery is disarmed), arms and disarms alarm zones from the security office, sets and switches
# off gallery lights, makes announcements, and collects lost property.
name: museum
description: A museum guide and security robot that moves between the entrance hall, the galleries, the security office and the lost-and-found desk, guides groups, describes exhibits, locks and unlocks display cases, arms and disarms alarm zones, dims and switches off gallery lights, makes announcements and handles lost property.

types:
  place: {description: somewhere in the museum the robot can go}
  gallery: {parent: place, description: an exhibition room}
  hall: {parent: place, description: a public hall}
  office: {parent: place, description: a staff room or desk}
  display_case: {description: a glass case with a lock}
  exhibit: {description: a work on show}
  painting: {parent: exhibit, description: a painting}
  sculpture: {parent: exhibit, description: a sculpture}
  artifact: {parent: exhibit, description: a small object shown in a display case}
  visitor: {description: a person visiting the museum}
  group: {parent: visitor, description: a group of visitors that takes tours together}
  alarm_zone: {description: a part of the museum with its own intruder alarm}
  item: {description: something the robot can carry}
  lost_item: {parent: item, description: something a visitor left behind}

predicates:
  robot_at: {args: [place], description: the robot is at the place}
  exhibit_in: {args: [exhibit, gallery], description: the exhibit is on show in the gallery}
  case_in: {args: [display_case, gallery], description: the display case stands in the gallery}
  in_case: {args: [exhibit, display_case], description: the exhibit is inside the display case}
  locked: {args: [display_case], description: the display case is locked}
  zone_covers: {args: [alarm_zone, gallery], description: the alarm zone covers the gallery}
  armed: {args: [alarm_zone], description: the alarm of the zone is armed}
  lights_on: {args: [gallery], description: the lights of the gallery are on}
  light_level: {args: [gallery, int], description: the lights of the gallery are at that many percent}
  visitor_at: {args: [visitor, place], description: the visitor is at the place}
  toured: {args: [group, gallery, text], description: the group has had a guided tour of the gallery in the language}
  described: {args: [exhibit, text], description: the robot has described the exhibit in the language}
  announced: {args: [text], description: the robot has made the announcement}
  item_at: {args: [item, place], description: the item lies at the place}
  holding: {args: [item], description: the robot holds the item}
  hands_free: {description: the robot holds nothing}
  has: {args: [visitor, item], description: the visitor has been handed the item}

constants:
  security_office: office
  lost_and_found: office

capabilities:
  - name: go_to
    description: Moves to a gallery, hall or office.
    parameters:
      destination: place
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), from != destination]
    effects: [robot_at(destination), not robot_at(from)]
    tags: [locomotion]
    invoke: {ros_action: museum/go_to}
    phrases: ["go to {destination}", "move to {destination}", "head to {destination}"]

  - name: guide_tour
    description: Leads a group from where it is to a gallery and gives a guided tour there in a language.
    parameters:
      group: group
      gallery: gallery
      language: {type: text, choices: [english, spanish, french, german], default: english, description: the language of the tour}
      from: {type: place, planning_only: true}
    preconditions: [robot_at(from), "visitor_at(group, from)", from != gallery]
    effects: [robot_at(gallery), not robot_at(from), "visitor_at(group, gallery)", "not visitor_at(group, from)", "toured(group, gallery, language)"]
    tags: [guiding]
    invoke: {ros_action: museum/guide_tour}
    phrases: ["give {group} a tour of {gallery}", "take {group} on a tour of {gallery}", "guide {group} through {gallery}"]

  - name: describe_exhibit
    description: Gives a spoken description of an exhibit in the gallery the robot is in.
    parameters:
      exhibit: exhibit
      language: {type: text, choices: [english, spanish, french, german], default: english, description: the language of the description}
      at: {type: gallery, planning_only: true}
    preconditions: [robot_at(at), "exhibit_in(exhibit, at)"]
    effects: ["described(exhibit, language)"]
    tags: [guiding]
    invoke: {ros_service: museum/describe_exhibit}

  - name: unlock_case
    description: Unlocks a display case in the robot's gallery; the alarm zone of the gallery must be disarmed.
    parameters:
      case: display_case
      room: {type: gallery, planning_only: true}
      zone: {type: alarm_zone, planning_only: true}
    preconditions: [robot_at(room), "case_in(case, room)", "zone_covers(zone, room)", not armed(zone), locked(case)]
    effects: [not locked(case)]
    tags: [security]
    invoke: {ros_service: museum/unlock_case}
    phrases: ["unlock {case}", "open {case}"]

  - name: lock_case
    description: Locks a display case in the robot's gallery.
    parameters:
      case: display_case
      room: {type: gallery, planning_only: true}
    preconditions: [robot_at(room), "case_in(case, room)", not locked(case)]
    effects: [locked(case)]
    tags: [security]
    invoke: {ros_service: museum/lock_case}
    phrases: ["lock {case}", "secure {case}"]

  - name: arm_alarm
    description: Arms the intruder alarm of a zone from the panel in the security office.
    parameters:
      zone: alarm_zone
    preconditions: [robot_at(security_office), not armed(zone)]
    effects: [armed(zone)]
    tags: [security]
    invoke: {ros_service: museum/arm_alarm}
    phrases: ["arm the alarm in {zone}", "arm {zone}"]

  - name: disarm_alarm
    description: Disarms the intruder alarm of a zone from the panel in the security office.
    parameters:
      zone: alarm_zone
    preconditions: [robot_at(security_office), armed(zone)]
    effects: [not armed(zone)]
    tags: [security]
    invoke: {ros_service: museum/disarm_alarm}
    phrases: ["disarm the alarm in {zone}", "disarm {zone}"]

  - name: set_lights
    description: Switches on the lights of a gallery at a brightness.
    parameters:
      gallery: gallery
      level: {type: int, min: 10, max: 100, description: brightness in percent}
    effects: [lights_on(gallery), "light_level(gallery, level)"]
    tags: [building]
    invoke: {ros_service: museum/set_lights}
    phrases: ["dim the lights in {gallery} to {level} percent", "set the lights in {gallery} to {level} percent"]

  - name: switch_off_lights
    description: Switches off the lights of a gallery.
    parameters:
      gallery: gallery
    preconditions: [lights_on(gallery)]
    effects: [not lights_on(gallery)]
    tags: [building]
    invoke: {ros_service: museum/switch_off_lights}
    phrases: ["switch off the lights in {gallery}", "turn off the lights in {gallery}"]

  - name: announce
    description: Makes an announcement over the museum's loudspeakers.
    parameters:
      message: {type: text, description: the announcement}
    effects: [announced(message)]
    tags: [service]
    invoke: {ros_service: museum/announce}
    phrases: ["announce {message}", "make an announcement {message}"]

  - name: pick_up
    description: Picks up an item at the robot's place.
    parameters:
      item: item
      at: {type: place, planning_only: true}
    preconditions: [robot_at(at), "item_at(item, at)", hands_free]
    effects: [holding(item), not hands_free, "not item_at(item, at)"]
    tags: [lost_property]
    invoke: {ros_action: museum/pick_up}
    phrases: ["pick up the {item}", "collect the {item}"]

  - name: return_item
    description: Hands the held item to a visitor at the robot's place.
    parameters:
      item: item
      visitor: visitor
      at: {type: place, planning_only: true}
    preconditions: [holding(item), robot_at(at), "visitor_at(visitor, at)"]
    effects: ["has(visitor, item)", hands_free, not holding(item)]
    tags: [lost_property]
    invoke: {ros_action: museum/return_item}
    phrases: ["give the {item} to {visitor}", "return the {item} to {visitor}"]

  - name: file_lost_item
    description: Puts the held item into the lost-and-found box and records it.
    parameters:
      item: item
    preconditions: [holding(item), robot_at(lost_and_found)]
    effects: ["item_at(item, lost_and_found)", hands_free, not holding(item)]
    tags: [lost_property]
    invoke: {ros_action: museum/file_lost_item}

world:
  objects:
    entrance_hall: {type: hall, aliases: [entrance, foyer, lobby]}
    security_office: {type: office, aliases: [control room, security]}
    lost_and_found: {type: office, aliases: [lost and found, lost property, lost property desk]}
    gallery_1: {type: gallery, aliases: [impressionist gallery], attributes: {theme: impressionism, floor: ground}}
    gallery_2: {type: gallery, aliases: [landscape gallery], attributes: {theme: 19th century landscapes, floor: ground}}
    gallery_3: {type: gallery, aliases: [sculpture gallery, sculpture hall], attributes: {theme: sculpture and antiquities, floor: first}}
    zone_a: {type: alarm_zone, aliases: [east wing]}
    zone_b: {type: alarm_zone, aliases: [west wing]}
    case_1: {type: display_case, aliases: [case, display case, vitrine], attributes: {material: glass, size: small}}
    case_2: {type: display_case, aliases: [case, display case, vitrine], attributes: {material: glass, size: large}}
    case_3: {type: display_case, aliases: [case, display case, vitrine], attributes: {material: glass, size: small}}
    water_lilies: {type: painting, aliases: [Monet, Water Lilies], attributes: {artist: Claude Monet, period: impressionism, year: "1906"}}
    ballet_class: {type: painting, aliases: [Degas, The Ballet Class], attributes: {artist: Edgar Degas, period: impressionism, year: "1874"}}
    haystacks: {type: painting, aliases: [Monet, Haystacks], attributes: {artist: Claude Monet, period: impressionism, year: "1891"}}
    fighting_temeraire: {type: painting, aliases: [Turner, The Fighting Temeraire], attributes: {artist: J. M. W. Turner, period: romanticism, year: "1839"}}
    the_thinker: {type: sculpture, aliases: [Rodin, The Thinker], attributes: {artist: Auguste Rodin, material: bronze}}
    little_dancer: {type: sculpture, aliases: [Degas, Little Dancer], attributes: {artist: Edgar Degas, material: bronze}}
    gold_coin: {type: artifact, aliases: [coin, Roman coin], attributes: {period: Roman, material: gold}}
    ming_vase: {type: artifact, aliases: [vase, Ming vase], attributes: {period: Ming dynasty, material: porcelain}}
    scarab: {type: artifact, aliases: [Egyptian scarab, amulet], attributes: {period: ancient Egypt, material: faience}}
    school_group: {type: group, aliases: [school group, group, class, schoolchildren]}
    senior_group: {type: group, aliases: [seniors, senior group, group]}
    mr_haddad: {type: visitor, aliases: [Mr. Haddad, Haddad]}
    ms_ito: {type: visitor, aliases: [Ms. Ito, Ito]}
    umbrella_1: {type: lost_item, aliases: [umbrella], attributes: {colour: black}}
    umbrella_2: {type: lost_item, aliases: [umbrella], attributes: {colour: yellow}}
    scarf: {type: lost_item, aliases: [silk scarf], attributes: {colour: red, owner: ms_ito}}
  facts:
    - robot_at(entrance_hall)
    - hands_free
    - "exhibit_in(water_lilies, gallery_1)"
    - "exhibit_in(ballet_class, gallery_1)"
    - "exhibit_in(haystacks, gallery_2)"
    - "exhibit_in(fighting_temeraire, gallery_2)"
    - "exhibit_in(gold_coin, gallery_2)"
    - "exhibit_in(the_thinker, gallery_3)"
    - "exhibit_in(little_dancer, gallery_3)"
    - "exhibit_in(ming_vase, gallery_3)"
    - "exhibit_in(scarab, gallery_3)"
    - "case_in(case_1, gallery_2)"
    - "case_in(case_2, gallery_3)"
    - "case_in(case_3, gallery_3)"
    - "in_case(gold_coin, case_1)"
    - "in_case(ming_vase, case_2)"
    - "in_case(scarab, case_3)"
    - locked(case_1)
    - locked(case_2)
    - "zone_covers(zone_a, gallery_1)"
    - "zone_covers(zone_a, gallery_2)"
    - "zone_covers(zone_b, gallery_3)"
    - armed(zone_b)
    - lights_on(gallery_1)
    - lights_on(gallery_2)
    - lights_on(gallery_3)
    - "visitor_at(school_group, entrance_hall)"
    - "visitor_at(senior_group, gallery_1)"
    - "visitor_at(mr_haddad, entrance_hall)"
    - "visitor_at(ms_ito, gallery_3)"
    - "item_at(umbrella_1, gallery_2)"
    - "item_at(umbrella_2, entrance_hall)"
    - "item_at(scarf, gallery_1)"
