"""Each Python copy of a fact the C runtime defines equals the runtime's own value
(sr_limit through ctypes), and the enumerations the toolchain reads from the generated LCM
classes are the runtime's."""
import ctypes

import pytest

from seamless import native
from seamless.domain import arm, letters, soccer
from seamless.learn import features, modeltree, predict, synthetic, train
from seamless.plan import bindings
from seamless.run import session
from seamless_codegen import bindings as codegen_bindings, models as codegen_models

COPIES = [
    ("max_params_per_action", predict.N_PARAMS),
    ("actions_n_params", len(soccer.PARAMS)),
    ("actions_n_start", soccer.N_START),
    ("max_actions", letters.MAX_POINTS - 1),       # a letter is one chain of reach actions
    ("plan_abi", codegen_bindings.PLAN_ABI),
    ("plan_max_symbols", codegen_bindings.MAX_SYMBOLS),
    ("plan_max_steps", codegen_bindings.MAX_STEPS),
    ("plan_max_args", codegen_bindings.MAX_ARGS),
    ("plan_max_links", codegen_bindings.MAX_LINKS),
    ("plan_max_ranges", codegen_bindings.MAX_RANGES),
    ("plan_max_shared", codegen_bindings.MAX_SHARED),
    ("plan_n_coords", len(bindings.COORDS)),
    ("plan_src_measured", bindings.SRC_MEASURED),
    ("plan_src_arg", bindings.SRC_ARG),
    ("plan_src_free", bindings.SRC_FREE),
    ("plan_src_const", bindings.SRC_CONST),
    ("model_abi", codegen_models.MODEL_ABI),
    ("model_max_types", predict.SR_MODEL_MAX_TYPES),
    ("model_leaf", modeltree.LEAF),
    ("model_nan_duration", train.NAN_DURATION),
    ("model_registry_size", ctypes.sizeof(predict._Registry)),   # ctypes reads its fields
    ("robot_roller", soccer.ROBOTS["roller"]),
    ("action_time_limit", soccer.ACTION_TIME_LIMIT["roller"]),
    ("guide_action_time_limit", soccer.ACTION_TIME_LIMIT["guide"]),
    ("robot_guide", soccer.ROBOTS["guide"]),
    ("features_max", features.FEATURES_MAX),
    ("control_period", session.CONTROL_PERIOD),
    ("control_period", synthetic.DT),
    ("action_time_limit", synthetic.TIME_LIMIT),
    ("dribbler_offset", soccer.DRIBBLER_OFFSET),
    ("ball_radius", soccer.BALL_RADIUS),
    ("robot_v_max", soccer.ROBOT_SPEED[1]),
    ("robot_v_max", synthetic.V_MAX),
    ("robot_accel_max", synthetic.ACCEL),
    ("robot_decel_max", synthetic.DECEL),
    ("robot_omega_max", synthetic.OMEGA_MAX),
    ("robot_alpha_max", synthetic.ALPHA_MAX),
    ("tol_pos", synthetic.TOL_POS),
    ("tol_phi", synthetic.TOL_PHI),
    ("tol_v", synthetic.TOL_V),
    ("reach_v_max", arm.V_MAX),
    ("reach_accel", arm.ACCEL),
]


@pytest.mark.parametrize("name,value", COPIES, ids=[f"{n}={v}" for n, v in COPIES])
def test_python_copy_equals_the_runtime(name, value):
    assert native.limit(name) == value


def test_every_name_is_known_and_an_unknown_one_is_refused():
    names = native.limit_names()
    assert {n for n, _ in COPIES} <= set(names)
    with pytest.raises(KeyError, match="no limit 'warp_speed'"):
        native.limit("warp_speed")


def test_modes_and_action_types_of_the_lcm_classes_are_the_runtimes():
    assert native.modes() == {m: native.limit(f"chain_mode_{m}") for m in
                              ("default", "greedy", "refined")}
    assert native.mode_names() == ("default", "greedy", "refined")
    want = {"goToPose": "action_goto_pose", "approachBall": "action_approach_ball",
            "dribbleBall": "action_dribble_ball", "reach": "action_reach"}
    assert native.action_types() == {a: native.limit(n) for a, n in want.items()}
    assert set(soccer.ACTIONS) | {"reach"} == set(native.action_types())
    assert [features.ACTIONS[a].type for a in features.ACTIONS] == \
        [native.action_types()[a] for a in features.ACTIONS]
    with pytest.raises(KeyError, match="no action 'fly'"):
        native.action_type("fly")
