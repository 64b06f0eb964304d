; The paper's soccer task: approach the ball, then dribble it in front of the goal.
(define (problem dribble)
  (:domain soccer)
  (:objects startpose ballpos goalpose - pose)
  (:init (at startpose) (ball-at ballpos))
  (:goal (and (ball-at goalpose) (at goalpose))))
