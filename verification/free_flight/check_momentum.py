#!/usr/bin/env python3
"""CI: momentum bookkeeping. The free flight with apply_loads = false (ballistic.toml) must reproduce the
trajectory mode's ballistic run (ballistic_trajectory.toml: same mass, release, ejectors, RK4 and steps):
every telemetry column of motion, attitude, rates, air data and ejectors equal to the last few bits.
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
# Bound: 1e-13 of each column's largest magnitude (450 times the double's epsilon). Not bit for bit: the
# free flight steps in flow time, its dt the deck's 0.1 ms divided by the time unit L_ref / a_inf and
# multiplied back, which changes the step in its last bit (the flight time after 40 steps differs by
# 1.7e-18 s); RK4 carries that into the state, 1 to 12 units in the last place after 40 steps (measured:
# largest 2.8e-15 of the pitch rate). Columns equal bit for bit are counted.
REL = 1e-13
exact = 0
for col in common:
    scale = max(np.max(np.abs(b[col][:n])), np.finfo(float).tiny) if n else 1.0
    d = np.max(np.abs(a[col][:n] - b[col][:n])) if n else np.inf
    exact += d == 0.0
    c.check(d <= REL * scale, f"{col}: largest difference {d:.3e}, {d / scale:.2e} of its largest magnitude "
                              f"{scale:.6g} (bound {REL:g}); final {b[col][n - 1]:.17g}")
c.note(f"{exact} of {len(common)} columns equal bit for bit")
# The ejectors did act: the store moved down and pitched nose down by their impulse.
c.check(b["vz_m_s"][n - 1] > 0.1 and b["q_deg_s"][n - 1] < 0,
        f"the ejectors act: final vz {b['vz_m_s'][n - 1]:.4g} m/s (down, G&C), q {b['q_deg_s'][n - 1]:.4g} deg/s")
c.finish()
