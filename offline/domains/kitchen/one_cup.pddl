; Scenario 1 of the paper (Figure 5): carry a cup from one table to the other.
(define (problem one-cup)
  (:domain kitchen)
  (:objects start place1 place2 - place
            table1 table2 - table
            cup1 - cup)
  (:init (at start)
         (reaches place1 table1) (reaches place2 table2)
         (on cup1 table1))
  (:goal (on cup1 table2)))
