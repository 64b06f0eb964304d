; Soccer domain of Stulp & Beetz (ICRA 2007), section III.B and Figure 1:
;   1: (approachBall startpose ballpos)
;   2: (dribbleBall ballpos goalpose)
; Poses are symbols made by anchoring; the numeric conditions (for example the
; dribbling speed [0, 0.3] m/s that dribbleBall needs at the ball) are not PDDL:
; they live in the domain's binding table, keyed by (consumer action, precondition).
(define (domain soccer)
  (:requirements :strips :typing :negative-preconditions)
  (:types pose)
  (:predicates
    (at ?p - pose)          ; the robot is at pose ?p
    (ball-at ?p - pose))    ; the ball is at pose ?p

  ; Drive to the ball and arrive there able to dribble it.
  (:action approachBall
    :parameters (?from ?to - pose)
    :precondition (and (at ?from) (ball-at ?to) (not (at ?to)))
    :effect (and (at ?to) (not (at ?from))))

  ; Push the ball from ?from to ?to, keeping it in front of the robot.
  (:action dribbleBall
    :parameters (?from ?to - pose)
    :precondition (and (at ?from) (ball-at ?from) (not (ball-at ?to)))
    :effect (and (at ?to) (ball-at ?to) (not (at ?from)) (not (ball-at ?from)))))
