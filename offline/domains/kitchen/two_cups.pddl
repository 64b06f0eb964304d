; Scenario 2 of the paper: as scenario 1, but two cups are delivered (one gripper).
(define (problem two-cups)
  (:domain kitchen)
  (:objects start place1 place2 - place
            table1 table2 - table
            cup1 cup2 - cup)
  (:init (at start)
         (reaches place1 table1) (reaches place2 table2)
         (on cup1 table1) (on cup2 table1))
  (:goal (and (on cup1 table2) (on cup2 table2))))
