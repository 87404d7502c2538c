# Inspect every target and come back down at the base.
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
goal: ["inspected(tower)", "inspected(bridge)", "inspected(roof)", "landed", "drone_at(home_base)"]
