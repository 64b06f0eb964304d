"""Soccer states as a plant sends them (plant time: tick control periods), for the scripts
that feed sr_runtime without a simulator (runtime_inputs.py, garbage_burst.py)."""
from seamless.native import import_lcm_types


def state(tick, epoch, **over):
    """An srmsg.state_t of the robot at (0, 1) and the ball at (3, 1); `over` sets fields."""
    sr = import_lcm_types()
    s = sr.state_t()
    s.tick, s.epoch, s.utime, s.domain = tick, epoch, tick * 10000, sr.state_t.DOMAIN_SOCCER
    s.robot = sr.state_t.ROBOT_ROLLER
    s.robot_x, s.robot_y = 0.0, 1.0
    s.ball_x, s.ball_y = 3.0, 1.0
    for k, v in over.items():
        setattr(s, k, v)
    return s
