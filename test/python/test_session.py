"""Pieces of the LCM session that need no processes."""
from seamless.native import import_lcm_types
from seamless.run.session import state_epoch


def test_state_epoch_reads_the_encoded_field():
    sr = import_lcm_types()
    for epoch in (0, 1, 7, -3, 2**31 - 1):
        s = sr.state_t()
        s.utime, s.tick, s.epoch, s.robot_x = 123456789, 98765, epoch, 1.5
        assert state_epoch(s.encode()) == epoch
