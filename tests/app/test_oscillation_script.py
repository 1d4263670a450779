#!/usr/bin/env python3
"""scripts/oscillation_derivatives.py on a loads history with a known answer: a moment coefficient
C = 0.01 - 1.2 sin(w t) - 0.03 cos(w t) under theta = A sin(w t) must give C_theta = -1.2 / A and
C_rate = -0.03 / (A w L / U); a missing column exits 2."""
import math
import os
import subprocess
import sys
import tempfile

script = sys.argv[1]
A, w, U, L = math.radians(0.5), 0.4, 2.0, 1.0
with tempfile.TemporaryDirectory() as d:
    f = os.path.join(d, "loads_plate.csv")
    with open(f, "w") as out:
        out.write("step,time,Cm,Cn\n")
        for n in range(1, 241):
            t = n * 2 * math.pi / w / 80
            c = 0.01 + A * (-1.2 * math.sin(w * t)) + A * w * L / U * (-0.5 * math.cos(w * t))
            out.write(f"{n},{t!r},0,{c!r}\n")
    r = subprocess.run([sys.executable, script, f, "--column", "Cn", "--amplitude", "0.5 deg", "--omega", str(w),
                        "--speed", str(U), "--length", str(L)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    lines = dict(l.split(": ", 1) for l in r.stdout.splitlines() if ": " in l)
    assert abs(float(lines["in-phase derivative (per rad)"]) + 1.2) < 1e-9, r.stdout
    assert abs(float(lines["out-of-phase derivative (per theta_dot L / U)"]) + 0.5) < 1e-9, r.stdout
    bad = subprocess.run([sys.executable, script, f, "--column", "Cx", "--amplitude", "0.5 deg", "--omega", "0.4",
                          "--speed", "2", "--length", "1"], capture_output=True, text=True)
    assert bad.returncode == 2 and "Cx" in bad.stderr, bad
    bad = subprocess.run([sys.executable, script, f, "--amplitude", "0.5", "--omega", "0.4", "--speed", "2",
                          "--length", "1"], capture_output=True, text=True)
    assert bad.returncode == 2, bad
print("ok")
