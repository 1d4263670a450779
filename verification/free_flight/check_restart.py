#!/usr/bin/env python3
"""make verify: a free flight stopped during its flight and restarted from its checkpoint ends with the
same histories, byte for byte, as the uninterrupted run: (1) stopped by its step limit at step 36
(restart_part1.toml: 28 captive steps and 8 of flight), (2) killed by SIGTERM (as `timeout` sends it)
half-way through its wall time. Usage: check_restart.py FREEFLIGHT WORK_DIR"""
import os
import signal
import subprocess
import sys
import time

from ffcheck import HERE, Checker, checkpoint, free_rows, motion

c = Checker("restart", sys.argv)
deck = "revolution_pinned.toml"
ref, ref_wall = c.run(deck, "restart_reference")
ref_motion = motion(ref)
c.check(len(free_rows(ref_motion)) > 0,
        f"the reference flew ({len(free_rows(ref_motion))} steps after {int(sum(ref_motion['phase'] == 0))} captive)")
FILES = ("motion_mk84.csv", "telemetry_mk84.csv", "loads_mk84.csv")


def restart_and_compare(out, what):
    ck = checkpoint(out)
    c.check(ck is not None, f"{what}: checkpoint kept ({ck})")
    if ck is None:
        return
    r = subprocess.run([c.ff, "-q", "run", os.path.join(HERE, deck), "--output", out, "--restart", ck],
                       capture_output=True, text=True, timeout=3600)
    c.check(r.returncode == 0, f"{what}: the restart ran to the end: exit {r.returncode} {r.stderr.strip()[-300:]}")
    for name in FILES:
        a, b = os.path.join(ref, name), os.path.join(out, name)
        same = os.path.exists(b) and open(a, "rb").read() == open(b, "rb").read()
        c.check(same, f"{what}: {name} identical to the uninterrupted run's byte for byte")


# (1) Stopped by the step limit: deterministic, in flight.
out1, _ = c.run("restart_part1.toml", "restart_stopped")
rows = len(motion(out1)["step"])
c.check(rows < len(ref_motion["step"]), f"stopped at the step limit: {rows} of {len(ref_motion['step'])} rows")
restart_and_compare(out1, "stopped at step 36")

# (2) SIGTERM half-way through the reference's wall time: the current step is finished and checkpointed,
# exit 143. On a machine much busier than during the reference the kill may land in the captive phase,
# which the restart must continue as well.
out2 = os.path.join(c.work, "restart_killed")
p = subprocess.Popen([c.ff, "-q", "run", os.path.join(HERE, deck), "--output", out2, "--force"],
                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
time.sleep(0.5 * ref_wall)
p.send_signal(signal.SIGTERM)
_, err = p.communicate(timeout=600)
c.check(p.returncode == 143, f"SIGTERM after {0.5 * ref_wall:.1f} s: exit {p.returncode} (expected 143: stopped "
                             f"with a checkpoint)")
if p.returncode == 143:
    killed_rows = len(motion(out2)["step"])
    c.note(f"killed after {killed_rows} rows of {len(ref_motion['step'])}")
    restart_and_compare(out2, "killed by SIGTERM")
c.finish()
