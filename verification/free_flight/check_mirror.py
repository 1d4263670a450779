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
# The mirror is exact but for the solver's own asymmetry: the lexicographic Gauss-Seidel sweeps (i fastest,
# then j, then k) are not mirror-symmetric in k, and each step's implicit system is solved to 2 Newton x 4
# sweeps, so its unconverged part differs between the two runs, as in the symmetry check of
# check_pinned_translating.py. Differences are measured against the in-plane scale of their kind (the
# lateral ones being small themselves): the largest displacement, velocity, pitch angle, pitch rate, drag or
# pitching moment. Measured (docs/verification-free-flight.md): the kinematics within 6.4e-6 (yaw), the
# loads within 1.3e-3 (the pitching moment: 0.11 N m of 85) and 3.3e-4 (My). Bounds: 2e-5 and 5e-3.
TOL = {"kinematics": 2e-5, "loads": 5e-3}
IN_PLANE = {"x_m": ("x_m", "y_m"), "y_m": ("x_m", "y_m"), "z_m": ("x_m", "y_m"),
            "vx_m_s": ("vx_m_s", "vy_m_s"), "vy_m_s": ("vx_m_s", "vy_m_s"), "vz_m_s": ("vx_m_s", "vy_m_s"),
            "phi_deg": ("theta_deg",), "theta_deg": ("theta_deg",), "psi_deg": ("theta_deg",),
            "p_deg_s": ("r_deg_s",), "q_deg_s": ("r_deg_s",), "r_deg_s": ("r_deg_s",),
            "Fx_N": ("Fx_N", "Fy_N"), "Fy_N": ("Fx_N", "Fy_N"), "Fz_N": ("Fx_N", "Fy_N"),
            "Mx_N_m": ("Mz_N_m",), "My_N_m": ("Mz_N_m",), "Mz_N_m": ("Mz_N_m",)}


def history(m, col):
    v = m[col][rows]
    return v - v[0] if col.endswith("_m") else v


for col, sign in (("x_m", 1), ("y_m", 1), ("z_m", -1), ("vx_m_s", 1), ("vy_m_s", 1), ("vz_m_s", -1),
                  ("phi_deg", -1), ("theta_deg", 1), ("psi_deg", -1), ("p_deg_s", -1), ("q_deg_s", -1),
                  ("r_deg_s", 1), ("Fx_N", 1), ("Fy_N", 1), ("Fz_N", -1), ("Mx_N_m", -1), ("My_N_m", -1),
                  ("Mz_N_m", 1)):
    a, b = history(plus, col), sign * history(minus, col)
    scale = max(np.max(np.abs(history(plus, k))) for k in IN_PLANE[col])
    d = np.max(np.abs(a - b)) / scale
    tol = TOL["loads" if col[0] in "FM" else "kinematics"]
    c.check(d <= tol, f"{col} ({'-' if sign < 0 else '+'}mirrored): largest difference "
                      f"{np.max(np.abs(a - b)):.3e}, {d:.2e} of the in-plane scale {scale:.6g} (bound {tol:g}); "
                      f"at the end {a[-1]:.6g} and {b[-1]:.6g}")
# The sideslip did make a lateral motion to mirror.
c.check(abs(plus["Fz_N"][rows]).max() > 1.0, f"a side force to mirror: {abs(plus['Fz_N'][rows]).max():.4g} N")
c.finish()
