; The paper's one-step example: (goto door1 door2).
(define (problem door1-door2)
  (:domain doors)
  (:objects door1 door2 - door)
  (:init (at door1) (connected door1 door2) (connected door2 door1))
  (:goal (at door2)))
