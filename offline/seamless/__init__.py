"""seamless: subgoal refinement for robot action chains, the offline toolchain.

The package is grouped by the stage of the data flow; a module imports only from its own
layer or the layers below it (offline/.importlinter, checked by make test):

    cli       the command line (`seamless --help`)
    study     experiments, the oracle, statistics, figures, the demo, benchmarks
    learn     babbling, execution logs, feature transforms, model trees, training
    run       private network namespaces, the LCM session, worker pools, episodes
    plan      PDDL, the planner, causal links, anchoring, binding tables, the planner node
    domain    the robots' tasks and file formats: soccer, the arm, letters, scenarios
    native    the generated LCM classes and the C libraries, loaded once
    paths     where the project's files are

The code generators that emit C (model and binding tables) are the package
seamless_codegen, in the top-level folder codegen/.
"""
