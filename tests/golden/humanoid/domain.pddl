(define (domain humanoid)
  (:requirements :strips :typing)
  (:types
    location - object
    item - object
    text - object
  )
  (:constants home - location)
  (:predicates
    (robot_is_balanced)
    (robot_at ?a0 - location)
    (arm_is_free)
    (holding ?a0 - item)
    (item_at ?a0 - item ?a1 - location)
    (waved)
    (said ?a0 - text)
  )
  (:action stabilize_robot
    :parameters ()
    :precondition (and)
    :effect (and (robot_is_balanced)))
  (:action navigate_to_location
    :parameters (?location_name ?from - location)
    :precondition (and (robot_is_balanced) (robot_at ?from))
    :effect (and (robot_at ?location_name) (not (robot_at ?from))))
  (:action return_to_home
    :parameters (?from - location)
    :precondition (and (robot_is_balanced) (robot_at ?from))
    :effect (and (robot_at home) (not (robot_at ?from))))
  (:action pick_up_object
    :parameters (?object_name - item ?at - location)
    :precondition (and (robot_at ?at) (item_at ?object_name ?at) (arm_is_free))
    :effect (and (holding ?object_name) (not (arm_is_free)) (not (item_at ?object_name ?at))))
  (:action place_object
    :parameters (?surface_name - location ?object-v - item)
    :precondition (and (holding ?object-v) (robot_at ?surface_name))
    :effect (and (item_at ?object-v ?surface_name) (arm_is_free) (not (holding ?object-v))))
  (:action wave_hand
    :parameters ()
    :precondition (and (robot_is_balanced) (arm_is_free))
    :effect (and (waved)))
  (:action say
    :parameters (?message - text)
    :precondition (and)
    :effect (and (said ?message)))
)
