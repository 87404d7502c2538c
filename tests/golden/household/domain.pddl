(define (domain household)
  (:requirements :strips :typing)
  (:types
    place - object
    item - object
    float - object
    text - object
  )
  (:predicates
    (robot_at ?a0 - place)
    (item_at ?a0 - item ?a1 - place)
    (seen ?a0 - item)
    (holding ?a0 - item)
    (hand_empty)
    (spoken ?a0 - text)
    (waited ?a0 - float)
  )
  (:action navigate_to
    :parameters (?location ?from - place)
    :precondition (and (robot_at ?from))
    :effect (and (robot_at ?location) (not (robot_at ?from))))
  (:action look_at
    :parameters (?object-v - item ?at - place)
    :precondition (and (robot_at ?at) (item_at ?object-v ?at))
    :effect (and (seen ?object-v)))
  (:action pick_up
    :parameters (?object-v - item ?at - place)
    :precondition (and (robot_at ?at) (item_at ?object-v ?at) (seen ?object-v) (hand_empty))
    :effect (and (holding ?object-v) (not (hand_empty)) (not (item_at ?object-v ?at))))
  (:action place
    :parameters (?object-v - item ?location - place)
    :precondition (and (holding ?object-v) (robot_at ?location))
    :effect (and (item_at ?object-v ?location) (hand_empty) (not (holding ?object-v))))
  (:action speak
    :parameters (?text - text)
    :precondition (and)
    :effect (and (spoken ?text)))
  (:action wait
    :parameters (?duration - float)
    :precondition (and)
    :effect (and (waited ?duration)))
)
