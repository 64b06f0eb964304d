"""Soccer states as a plant sends them (plant time: tick control periods), and the waiting
for and stopping of the runtime process, for the scripts that feed sr_runtime without a
simulator (runtime_inputs.py, runtime_robot.py, garbage_burst.py)."""
import subprocess
import time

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


def wait(lc, proc, cond, seconds, what):
    """Handle lc's messages until cond() holds; SystemExit naming `what` (a string or a
    callable giving one) after `seconds`, or at once if the runtime process has ended."""
    end = time.monotonic() + seconds
    while not cond():
        if time.monotonic() > end or proc.poll() is not None:
            what = what() if callable(what) else what
            raise SystemExit(f"timed out waiting for {what} (runtime rc={proc.poll()})")
        lc.handle_timeout(5)


def stop_runtime(proc):
    """SIGTERM the runtime process, SIGKILL it if it has not ended within 3 s."""
    proc.terminate()
    try:
        proc.wait(timeout=3)
    except subprocess.TimeoutExpired:
        proc.kill()
