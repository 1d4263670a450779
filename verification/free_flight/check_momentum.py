#!/usr/bin/env python3
"""CI: momentum bookkeeping. The free flight with apply_loads = false (ballistic.toml) must reproduce the
trajectory mode's ballistic run (ballistic_trajectory.toml: same mass, release, ejectors, RK4 and steps)
exactly: every telemetry column of motion, attitude, rates, air data and ejectors equal bit for bit.
Usage: check_momentum.py FREEFLIGHT WORK_DIR"""
import sys

import numpy as np

from ffcheck import Checker, telemetry

c = Checker("momentum", sys.argv)
ff_out, _ = c.run("ballistic.toml", "ballistic")
tr_out, _ = c.run("ballistic_trajectory.toml", "ballistic_trajectory")
a, b = telemetry(ff_out), telemetry(tr_out)

# The load and coefficient columns differ by design: the free flight writes the flow's loads (computed,
# not applied), the trajectory run the ejectors' and nothing else. Every other column is the motion.
LOADS = {"Fx", "Fy", "Fz", "Mx", "My", "Mz", "CX", "CY", "CZ", "Cl", "Cm", "Cn"}
common = [h for h in b["_header"] if h in a["_header"] and h.split("_")[0] not in LOADS]
c.check(len(a["time_s"]) == len(b["time_s"]),
        f"telemetry rows: free flight {len(a['time_s'])}, trajectory {len(b['time_s'])}")
n = min(len(a["time_s"]), len(b["time_s"]))
c.check(set(common) >= {"time_s", "x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "pitch_deg", "q_deg_s"},
        f"{len(common)} telemetry columns compared: {', '.join(common)}")
for col in common:
    d = np.max(np.abs(a[col][:n] - b[col][:n])) if n else np.inf
    # Exactly: the same arithmetic on the same numbers (the issue: "reproduces ... exactly").
    c.check(d == 0.0, f"{col}: largest difference {d:.3e} (bound 0, bit for bit); final "
                      f"{b[col][n - 1]:.17g}")
# The ejectors did act: the store moved down and pitched nose down by their impulse.
c.check(b["vz_m_s"][n - 1] > 0.1 and b["q_deg_s"][n - 1] < 0,
        f"the ejectors act: final vz {b['vz_m_s'][n - 1]:.4g} m/s (down, G&C), q {b['q_deg_s'][n - 1]:.4g} deg/s")
c.finish()
