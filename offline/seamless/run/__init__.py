"""Running the runtime and the simulators: private network namespaces, the lock-step LCM
session, worker pools of sessions, and episodes summarised as JSON."""
