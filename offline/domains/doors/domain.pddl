; Doors navigation domain: the paper's (goto door1 door2) example (section III.A),
; which becomes gotoPose(x=2.68, y=2.12, ..., xg=4.17, yg=3.40, ...) after anchoring.
; The door poses are symbols; their coordinates come from anchoring, not from PDDL.
(define (domain doors)
  (:requirements :strips :typing :negative-preconditions)
  (:types door)
  (:predicates
    (at ?d - door)                 ; the robot stands at door ?d
    (connected ?a ?b - door)       ; a free corridor leads from ?a to ?b (static)
    (locked ?d - door))            ; door ?d cannot be passed

  (:action goto
    :parameters (?from ?to - door)
    :precondition (and (at ?from) (connected ?from ?to) (not (locked ?to)))
    :effect (and (at ?to) (not (at ?from)))))
