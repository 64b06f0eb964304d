; A corridor where the short way (through door3) is locked, so the robot goes round.
;   door1 - door3(locked) - door5
;     |                       |
;   door2 ----- door4 --------+
(define (problem corridor)
  (:domain doors)
  (:objects door1 door2 door3 door4 door5 - door)
  (:init (at door1) (locked door3)
         (connected door1 door3) (connected door3 door1)
         (connected door3 door5) (connected door5 door3)
         (connected door1 door2) (connected door2 door1)
         (connected door2 door4) (connected door4 door2)
         (connected door4 door5) (connected door5 door4))
  (:goal (at door5)))
