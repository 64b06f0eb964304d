; Kitchen domain of Stulp & Beetz (ICRA 2007), section IV-B: goToPose, grip, put.
; A place is a robot pose from which a table can be reached. The numeric conditions
; (the robot must be 40 to 80 cm from the table to grip a cup) are not PDDL: they live
; in the domain's binding table, keyed by (consumer action, precondition).
(define (domain kitchen)
  (:requirements :strips :typing :negative-preconditions)
  (:types place table cup)
  (:predicates
    (at ?p - place)                 ; the robot is at place ?p
    (reaches ?p - place ?t - table) ; from place ?p the arm reaches table ?t (static)
    (on ?c - cup ?t - table)        ; cup ?c stands on table ?t
    (holding ?c - cup)              ; the gripper holds cup ?c
    (gripper-full))                 ; the gripper holds some cup

  (:action goToPose
    :parameters (?from ?to - place)
    :precondition (and (at ?from) (not (at ?to)))
    :effect (and (at ?to) (not (at ?from))))

  (:action grip
    :parameters (?c - cup ?t - table ?p - place)
    :precondition (and (at ?p) (reaches ?p ?t) (on ?c ?t) (not (gripper-full)))
    :effect (and (holding ?c) (gripper-full) (not (on ?c ?t))))

  (:action put
    :parameters (?c - cup ?t - table ?p - place)
    :precondition (and (at ?p) (reaches ?p ?t) (holding ?c))
    :effect (and (on ?c ?t) (not (holding ?c)) (not (gripper-full)))))
