# Bring the red cup to the user, then wait ten seconds.
objects:
  kitchen: place
  living_room: place
  bedroom: place
  table: place
  shelf: place
  coffee_table: place
  counter: place
  user: place
  red_cup: {type: item, attributes: {colour: red, kind: cup}}
  white_cup: {type: item, attributes: {colour: white, kind: cup}}
  blue_book: {type: item, attributes: {colour: blue, kind: book}}
  green_bottle: {type: item, attributes: {colour: green, kind: bottle}}
facts:
  - robot_at(living_room)
  - hand_empty
  - "item_at(red_cup, coffee_table)"
  - "item_at(white_cup, counter)"
  - "item_at(blue_book, shelf)"
  - "item_at(green_bottle, living_room)"
goal:
  - ["item_at(red_cup, user)"]
  - ["waited(10)"]
