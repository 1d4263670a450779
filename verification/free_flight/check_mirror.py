#!/usr/bin/env python3
"""make verify: the mirror image. The pinned CI case at sideslip +2 deg (mirror_plus.toml) and -2 deg
(mirror_minus.toml) are each other's image through the CFD frame's x-y plane: z, vz, Fz, Mx, My, roll,
yaw, p and q change sign, x, y, vx, vy, Fx, Fy, Mz, pitch and r are equal.
Usage: check_mirror.py FREEFLIGHT WORK_DIR"""
import sys

import numpy as np

from ffcheck import Checker, free_rows, motion

c = Checker("mirror", sys.argv)
plus = motion(c.run("mirror_plus.toml", "mirror_plus")[0])
minus = motion(c.run("mirror_minus.toml", "mirror_minus")[0])
c.check(len(plus["step"]) == len(minus["step"]) and np.array_equal(plus["phase"], minus["phase"]),
        f"the same steps and phases ({len(plus['step'])} rows, {len(free_rows(plus))} of flight)")
n = min(len(plus["step"]), len(minus["step"]))
rows = free_rows(plus)
rows = rows[rows < n]
# Bound: the mirror is exact but for the sweeps' order (lexicographic Gauss-Seidel, i fastest then j then
# k: not mirror-symmetric in k) acting on each step's unconverged implicit residual, as in the symmetry
# check of check_pinned_translating.py; 1e-5 of each history's largest value.
TOL = 1e-5
for col, sign in (("x_m", 1), ("y_m", 1), ("z_m", -1), ("vx_m_s", 1), ("vy_m_s", 1), ("vz_m_s", -1),
                  ("phi_deg", -1), ("theta_deg", 1), ("psi_deg", -1), ("p_deg_s", -1), ("q_deg_s", -1),
                  ("r_deg_s", 1), ("Fx_N", 1), ("Fy_N", 1), ("Fz_N", -1), ("Mx_N_m", -1), ("My_N_m", -1),
                  ("Mz_N_m", 1)):
    a, b = plus[col][rows], sign * minus[col][rows]
    if col.endswith("_m"):
        a, b = a - a[0], b - b[0]
    scale = np.max(np.abs(a))
    d = np.max(np.abs(a - b)) / scale if scale > 0 else np.max(np.abs(a - b))
    c.check(d <= TOL, f"{col} ({'-' if sign < 0 else '+'}mirrored): largest difference {d:.2e} of the "
                      f"history's largest value {scale:.6g} (bound {TOL:g})")
# The sideslip did make a lateral motion to mirror.
c.check(abs(plus["Fz_N"][rows]).max() > 1.0, f"a side force to mirror: {abs(plus['Fz_N'][rows]).max():.4g} N")
c.finish()
