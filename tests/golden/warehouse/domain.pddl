(define (domain warehouse)
  (:requirements :strips :typing :equality :action-costs)
  (:types
    location - object
    shelf - location
    station - location
    charger - location
    tote - object
    level - object
  )
  (:constants full - level)
  (:predicates
    (robot_at ?a0 - location)
    (tote_at ?a0 - tote ?a1 - location)
    (carrying ?a0 - tote)
    (cargo_empty)
    (battery ?a0 - level)
    (next_level ?a0 ?a1 - level)
  )
  (:functions (total-cost) - number)
  (:action drive_to
    :parameters (?destination ?from - location ?level ?lower - level)
    :precondition (and (robot_at ?from) (battery ?level) (next_level ?lower ?level) (not (= ?from ?destination)))
    :effect (and (robot_at ?destination) (battery ?lower) (not (robot_at ?from)) (not (battery ?level)) (increase (total-cost) 2)))
  (:action pick_tote
    :parameters (?tote - tote ?at - location)
    :precondition (and (robot_at ?at) (tote_at ?tote ?at) (cargo_empty))
    :effect (and (carrying ?tote) (not (cargo_empty)) (not (tote_at ?tote ?at)) (increase (total-cost) 1)))
  (:action drop_tote
    :parameters (?tote - tote ?at - location)
    :precondition (and (carrying ?tote) (robot_at ?at))
    :effect (and (tote_at ?tote ?at) (cargo_empty) (not (carrying ?tote)) (increase (total-cost) 1)))
  (:action charge
    :parameters (?at - charger ?level - level)
    :precondition (and (robot_at ?at) (battery ?level) (not (= ?level full)))
    :effect (and (battery full) (not (battery ?level)) (increase (total-cost) 1)))
)
