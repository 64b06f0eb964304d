"""Learning the action models: motor babbling, reading execution logs, feature transforms,
the model-tree learner, training, the shipped models, and the runtime's predictions."""
