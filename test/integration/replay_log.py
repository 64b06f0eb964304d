"""Replay an LCM log with lcm-logplayer and count the SR_EXEC events heard (run in a netns)."""
import json
import subprocess
import sys
import time

import lcm

from seamless.native import import_lcm_types

sr = import_lcm_types()
log = sys.argv[1]
lc = lcm.LCM("udpm://239.255.76.67:7667?ttl=0")
heard = []
lc.subscribe("SR_EXEC", lambda c, d: heard.append(sr.exec_event_t.decode(d).name))
player = subprocess.Popen(["/usr/bin/lcm-logplayer", "--speed=20", log])
end = time.monotonic() + 20
while time.monotonic() < end and (player.poll() is None or not heard):
    lc.handle_timeout(20)
for _ in range(10):
    lc.handle_timeout(10)
if player.poll() is None:
    player.kill()
print(json.dumps({"names": heard, "player_rc": player.wait()}))
