# The humanoid's bundled world, tidied: the cup and the book go to the table, then it says so.
objects:
  table: location
  door: location
  shelf: location
  charging_dock: location
  home: location
  kitchen: location
  window: location
  bottle: item
  cup: item
  book: item
  box: item
  tool: item
  phone: item
facts:
  - robot_at(charging_dock)
  - arm_is_free
  - "item_at(bottle, table)"
  - "item_at(cup, kitchen)"
  - "item_at(book, shelf)"
  - "item_at(box, door)"
  - "item_at(tool, kitchen)"
  - "item_at(phone, window)"
goal:
  - ["item_at(cup, table)", "item_at(book, table)"]
  - ["said(the table is tidy)"]
