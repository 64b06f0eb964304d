"""What the project measures: the Table II experiments (soccer and the arm), the simulated
oracle, the paired statistics, the figures, the demo, the feature study and benchmarks."""
