#!/usr/bin/env python3
"""make verify: a free flight killed by SIGTERM (as `timeout` sends it) during its flight and restarted
from its checkpoint ends with the same histories, bit for bit, as the uninterrupted run.
Usage: check_restart.py FREEFLIGHT WORK_DIR"""
import os
import signal
import subprocess
import sys
import time

from ffcheck import HERE, Checker, checkpoint, free_rows, motion

c = Checker("restart", sys.argv)
deck = "revolution_pinned.toml"
ref, _ = c.run(deck, "restart_reference")
ref_motion = motion(ref)
captive = int(sum(ref_motion["phase"] == 0))

# Kill once the flight has begun and gone a few steps (the motion history has the rows), so the
# checkpoint holds a released store: the captive phase, release and flight all cross the restart.
out = os.path.join(c.work, "restart_killed")
p = subprocess.Popen([c.ff, "-q", "run", os.path.join(HERE, deck), "--output", out, "--force"],
                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
target = captive + 8
history = os.path.join(out, "motion_mk84.csv")
while p.poll() is None:
    try:
        with open(history) as f:
            if sum(1 for _ in f) - 1 >= target:
                break
    except FileNotFoundError:
        pass
    time.sleep(0.05)
p.send_signal(signal.SIGTERM)
_, err = p.communicate(timeout=600)
c.check(p.returncode == 143, f"stopped by SIGTERM after step {target} or so: exit {p.returncode} (expected 143)")
ck = checkpoint(out)
c.check(ck is not None, f"checkpoint kept: {ck}")
if ck is None:
    c.finish()
killed_rows = sum(1 for _ in open(history)) - 1
r = subprocess.run([c.ff, "-q", "run", os.path.join(HERE, deck), "--output", out, "--restart", ck],
                   capture_output=True, text=True, timeout=3600)
c.check(r.returncode == 0, f"restart from step {killed_rows}: exit {r.returncode} {r.stderr.strip()[-300:]}")
for name in ("motion_mk84.csv", "telemetry_mk84.csv", "loads_mk84.csv"):
    a, b = os.path.join(ref, name), os.path.join(out, name)
    same = os.path.exists(b) and open(a, "rb").read() == open(b, "rb").read()
    c.check(same, f"{name}: identical to the uninterrupted run's byte for byte")
c.check(len(free_rows(ref_motion)) > 0, f"the reference flew ({len(free_rows(ref_motion))} steps after "
                                        f"{captive} captive)")
c.finish()
