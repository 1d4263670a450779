#!/usr/bin/env python3
"""CI: the pinned and the translating mode on the CI grids (revolution_pinned.toml,
revolution_translating.toml) give the same flight, and the body of revolution at zero incidence keeps
zero side force, yaw and roll in both. Usage: check_pinned_translating.py FREEFLIGHT WORK_DIR"""
import os
import sys

import numpy as np

from ffcheck import Checker, free_rows, motion, rel_history_diff

c = Checker("pinned_translating", sys.argv)
runs = {}
for mode in ("pinned", "translating"):
    out, wall = c.run(f"revolution_{mode}.toml", f"revolution_{mode}")
    runs[mode] = motion(out)
    m = runs[mode]
    free = free_rows(m)
    # The run ends at the first step at or past end_time (0.042 s, 60 steps of 0.7 ms).
    c.check(len(free) > 0 and 0.042 - 1e-9 <= m["flight_time_s"][-1] < 0.042 + 0.0007,
            f"{mode}: flew to {m['flight_time_s'][-1]:.6g} s ({len(free)} steps of flight after {int(np.sum(m['phase'] == 0))} "
            f"captive steps; {wall:.1f} s wall)")
    with open(os.path.join(out, "run.log")) as f:
        left = "has left its translating background's uniform core" in f.read()
    c.check(not left, f"{mode}: the store stays in its background's uniform core (no warning in run.log)")

# Flight histories on the pinned run's flight times (the captive phases may end a step apart).
p, t = runs["pinned"], runs["translating"]
fp, ft = free_rows(p), free_rows(t)
tp = p["flight_time_s"][fp]


def flight(m, rows, col):
    return np.interp(tp, m["flight_time_s"][rows], m[col][rows])


def displaced(m, rows, col):
    return flight(m, rows, col) - m[col][rows][0]


# Bounds. The near-body grids are the same; the backgrounds differ in where their cells are (22^3 cells
# of 100 in in the core here) and the pinned one sees the translation as grid speed, the translating one
# as the store's grids crossing the background's cells. Measured (docs/verification-free-flight.md, "CI:
# pinned vs translating"): the motion histories within 1.1e-4 of their largest values, the drag within
# 3.8e-4, the lift and pitching moment (which grow from 0 with the fall's incidence) within 4.7e-2 and
# 2.7e-2: the translating run's lift oscillates by a few newtons about the pinned one's as the store
# crosses the background's cells (the thesis's §4.2.2.1 saw the same), 0.6 % and 0.5 % apart at the end.
# Bounds: about ten times the motion's and twice the lift's.
MOTION_TOL = 1e-3  # of each history's largest value (displacement, velocity, pitch angle and rate)
for col, tol, kind in (("x_m", MOTION_TOL, "displacement"), ("y_m", MOTION_TOL, "displacement"),
                       ("vx_m_s", MOTION_TOL, "velocity"), ("vy_m_s", MOTION_TOL, "velocity"),
                       ("theta_deg", MOTION_TOL, "angle"), ("r_deg_s", MOTION_TOL, "rate"),
                       ("Fx_N", 5e-3, "load"), ("Fy_N", 0.1, "load"), ("Mz_N_m", 0.1, "load")):
    f = displaced if kind == "displacement" else flight
    a, b = f(p, fp, col), f(t, ft, col)
    d = rel_history_diff(a, b)
    c.check(d <= tol, f"pinned vs translating {col}: largest difference {d:.3e} of the largest value "
                      f"{np.max(np.abs(a)):.6g} (bound {tol:g}); at the end {a[-1]:.6g} vs {b[-1]:.6g}")

# Symmetry: nothing in the case leaves the x-y plane (zero incidence, gravity along -y, ejectors in the
# plane, grids mirror-symmetric in z), so z, vz, roll, yaw, p, q, Fz, Mx, My must stay at what the solver's
# asymmetries leave: the lexicographic Gauss-Seidel sweeps are not mirror-symmetric in k, so the
# unconverged part of each step's implicit system (2 Newton x 4 sweeps) is not either. Measured: the
# kinematics within 2.9e-6 of their in-plane scale (yaw; roll 2e-9), the side force within 5.2e-5 of the
# drag, Mx 2e-7 and My 1.8e-4 of the pitching moment, largest just after release and decaying. Bounds:
# 2e-5 for the kinematics, 1e-3 for the loads (about five times).
SYM_TOL = {"kinematics": 2e-5, "loads": 1e-3}
for mode, m in runs.items():
    rows = free_rows(m)

    def scale(*cols):
        return max(np.max(np.abs(m[k][rows] - (m[k][rows][0] if k.endswith("_m") else 0))) for k in cols)

    for col, ref in (("z_m", ("x_m", "y_m")), ("vz_m_s", ("vx_m_s", "vy_m_s")),
                     ("phi_deg", ("theta_deg",)), ("psi_deg", ("theta_deg",)), ("p_deg_s", ("r_deg_s",)),
                     ("q_deg_s", ("r_deg_s",)), ("Fz_N", ("Fx_N", "Fy_N")), ("Mx_N_m", ("Mz_N_m",)),
                     ("My_N_m", ("Mz_N_m",))):
        v = m[col][rows] - (m[col][rows][0] if col.endswith("_m") else 0)
        s = scale(*ref)
        worst = np.max(np.abs(v)) / s if s > 0 else np.max(np.abs(v))
        tol = SYM_TOL["loads" if col[0] in "FM" else "kinematics"]
        c.check(worst <= tol, f"{mode} symmetry {col}: largest {np.max(np.abs(v)):.3e}, {worst:.2e} of "
                              f"the in-plane {'/'.join(ref)} scale {s:.6g} (bound {tol:g})")
c.finish()
