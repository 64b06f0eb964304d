"""From a PDDL problem to an executable chain: PDDL reading, the planner (Fast Downward as a
process), causal links, anchoring, binding tables, and the planner node that serves plans
over LCM."""
