(define (domain drone)
  (:requirements :strips :typing :equality)
  (:types
    waypoint - object
    base - waypoint
    target - object
    level - object
  )
  (:constants full - level)
  (:predicates
    (drone_at ?a0 - waypoint)
    (flying)
    (landed)
    (battery ?a0 - level)
    (next_level ?a0 ?a1 - level)
    (target_at ?a0 - target ?a1 - waypoint)
    (inspected ?a0 - target)
  )
  (:action takeoff
    :parameters ()
    :precondition (and (landed))
    :effect (and (flying) (not (landed))))
  (:action fly_to
    :parameters (?waypoint ?from - waypoint ?level ?lower - level)
    :precondition (and (flying) (drone_at ?from) (battery ?level) (next_level ?lower ?level) (not (= ?from ?waypoint)))
    :effect (and (drone_at ?waypoint) (battery ?lower) (not (drone_at ?from)) (not (battery ?level))))
  (:action inspect
    :parameters (?target - target ?at - waypoint)
    :precondition (and (flying) (drone_at ?at) (target_at ?target ?at))
    :effect (and (inspected ?target)))
  (:action land
    :parameters (?at - waypoint)
    :precondition (and (flying) (drone_at ?at))
    :effect (and (landed) (not (flying))))
  (:action recharge
    :parameters (?at - base ?level - level)
    :precondition (and (landed) (drone_at ?at) (battery ?level) (not (= ?level full)))
    :effect (and (battery full) (not (battery ?level))))
)
