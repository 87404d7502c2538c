# The AMR starts on a low battery: it has to charge before it can deliver two totes.
objects:
  shelf_a: shelf
  shelf_b: shelf
  shelf_c: shelf
  station_1: station
  station_2: station
  dock: charger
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
  - battery(low)
  - cargo_empty
  - "tote_at(tote_1, shelf_a)"
  - "tote_at(tote_2, shelf_b)"
  - "tote_at(tote_3, shelf_c)"
  - "next_level(empty, low)"
  - "next_level(low, medium)"
  - "next_level(medium, high)"
  - "next_level(high, full)"
goal: ["tote_at(tote_1, station_1)", "tote_at(tote_2, station_2)"]
