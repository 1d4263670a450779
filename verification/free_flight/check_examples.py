#!/usr/bin/env python3
"""make verify: the examples' pinned and translating runs against each other, at the end of the flight,
as the thesis's Tables 10-11 (MK-84, Mach 0.6 at 20,000 ft), 13-14 (Mach 0.9 at 10,000 ft) and 18-19
(generic store with fins): the percent difference (the difference over the mean of the two, thesis
§4.2.2) of the CG translation (G&C, ft), the attitude (deg), the CG velocity (CFD frame, ft/s) and the
body rates. Each must be below the thesis's own difference in that column (issue 11), as a percentage,
or for a column that symmetry keeps near zero (OUT_OF_PLANE, below) as a percentage or in its own unit;
the issue's aims (0.1 % for the MK-84, 0.5 % for the generic store) are reported.
Usage: check_examples.py FREEFLIGHT WORK_DIR CASE   (CASE: mk84-m06, mk84-m09, generic-store)"""
import glob
import os
import shutil
import subprocess
import sys

import numpy as np

from ffcheck import HERE, Checker, motion, percent_diff, read_csv, telemetry

EXAMPLES = os.path.normpath(os.path.join(HERE, "..", "..", "examples"))
CASES = {
    # decks, body, flight time, aim (%), and the thesis's (translating, pinned) values at the end
    "mk84-m06": (("mk84-pinned/mk84-pinned.toml", "mk84-translating/mk84-translating.toml"), "mk84", 2.3, 0.1,
                 {"x": (-2.1584, -2.1318), "y": (-0.0481, -0.0443), "z": (89.2929, 89.3350),
                  "yaw": (-0.00403, -0.04256), "pitch": (-7.1293, -7.1515), "roll": (686.712, 688.159),
                  "u": (1.8347, 1.8029), "v": (-75.6352, -75.6842), "w": (5.85e-4, 2.55e-3),
                  "rates": ((-7.8349, -7.8669), (0.0463, 0.0456), (0.0537, 0.0493))}),
    "mk84-m09": (("mk84-pinned/mk84-pinned-m09.toml", "mk84-translating/mk84-translating-m09.toml"), "mk84", 2.3,
                 0.1,
                 {"x": (-6.8403, -6.7927), "y": (-0.0047, 0.0176), "z": (82.3965, 82.7352),
                  "yaw": (0.07656, 0.06802), "pitch": (-4.1965, -4.1970), "roll": (1586.81, 1588.1415),
                  "u": (6.0640, 6.0037), "v": (-72.5411, -72.7319), "w": (-3.81e-2, -4.73e-2),
                  "rates": ((-15.2003, -15.2012), (-0.0439, -0.0139), (-0.0144, -0.0439))}),
    "generic-store": (("generic-store-fins/generic-store-pinned.toml",
                       "generic-store-fins/generic-store-translating.toml"), "store", 1.4, 0.5,
                      {"x": (-9.1565, -9.7397), "y": (-0.0364, -0.0257), "z": (29.7614, 29.7878),
                       "yaw": (0.16547, 0.16736), "pitch": (-4.0257, -3.8951), "roll": (-30.8461, -34.6990),
                       "u": (13.1663, 13.9865), "v": (-43.4651, -43.4421), "w": (-3.08e-2, -4.59e-2),
                       "rates": ((0.3391, 0.4219), (0.0321, 0.0329), (0.0244, 0.0222))}),
}

if len(sys.argv) < 4 or sys.argv[3] not in CASES:
    sys.exit(__doc__)
case = sys.argv[3]
decks, body, flight, aim, thesis = CASES[case]
# The columns that our stores, released wings level at zero sideslip with uncanted fins, keep near zero
# by symmetry: their values (of order 1e-2 in ft, deg, ft/s, deg/s) come from how the two runs break that
# symmetry, so a percentage of their mean is noise. The thesis's stores rolled (688 deg by 2.3 s at Mach
# 0.6) and moved out of plane with it. Such a column passes if its percent difference or its difference
# itself (in the column's unit) is below the thesis's; the in-plane columns must beat the percentage.
OUT_OF_PLANE = ("y", "yaw", "roll", "w", "roll rate", "yaw rate")
c = Checker(f"examples_{case}", sys.argv)
outs, walls = [], []
for deck in decks:
    out, wall = c.run(os.path.relpath(os.path.join(EXAMPLES, deck), HERE), os.path.basename(deck)[:-5],
                      timeout=40000)
    outs.append(out)
    walls.append(wall)
pin_t, tr_t = telemetry(outs[0], body), telemetry(outs[1], body)
pin_m, tr_m = motion(outs[0], body), motion(outs[1], body)
for m, name in ((pin_m, "pinned"), (tr_m, "translating")):
    # The run ends at the first step at or past end_time (a step is under 2 ms).
    c.check(flight - 1e-9 <= m["flight_time_s"][-1] < flight + 2e-3,
            f"{name}: flew {m['flight_time_s'][-1]:.4f} s of {flight}")

# The captive flows the two flights start from: the loads' mean over the last 100 captive steps.
LOAD_COLS = ("Fx_C_N", "Fy_C_N", "Fz_C_N", "Mx_C_N_m", "My_C_N_m", "Mz_C_N_m")
c.note("")
c.note("| captive loads, mean of the last 100 steps | " + " | ".join(LOAD_COLS) + " |")
c.note("|---|" + "---|" * len(LOAD_COLS))
for out, m, name in ((outs[1], tr_m, "translating"), (outs[0], pin_m, "pinned")):
    loads = read_csv(os.path.join(out, f"loads_{body}.csv"))
    captive = set(m["step"][m["phase"] == 0].astype(int)) - {0}
    rows_c = np.array([i for i, s in enumerate(loads["step"].astype(int)) if s in captive])[-100:]
    c.note(f"| {name} ({len(captive)} steps) | " + " | ".join(f"{np.mean(loads[k][rows_c]):.3f}" for k in LOAD_COLS) + " |")

# Ours: the last row of each (the same flight time, within a step). The thesis's rate columns are labelled
# inconsistently (its roll rate is under phi-dot in Table 10 and under psi-dot in Table 13): its roll rate
# is taken as the largest in magnitude, and our pitch and yaw rates are each held to the smaller of the
# thesis's two other differences (the stricter reading).
by_size = sorted(thesis["rates"], key=lambda v: -abs(v[0]))
small = min(by_size[1:], key=lambda v: percent_diff(*v))
thesis_rates = [by_size[0], small, small]
rows = [("x", "x_ft", pin_t, tr_t, thesis["x"]), ("y", "y_ft", pin_t, tr_t, thesis["y"]),
        ("z", "z_ft", pin_t, tr_t, thesis["z"]), ("yaw", "yaw_deg", pin_t, tr_t, thesis["yaw"]),
        ("pitch", "pitch_deg", pin_t, tr_t, thesis["pitch"]), ("roll", "roll_deg", pin_t, tr_t, thesis["roll"]),
        ("u", "vx_ft_s", pin_m, tr_m, thesis["u"]), ("v", "vy_ft_s", pin_m, tr_m, thesis["v"]),
        ("w", "vz_ft_s", pin_m, tr_m, thesis["w"]), ("roll rate", "p_deg_s", pin_m, tr_m, thesis_rates[0]),
        ("pitch rate", "r_deg_s", pin_m, tr_m, thesis_rates[1]), ("yaw rate", "q_deg_s", pin_m, tr_m, thesis_rates[2])]
c.note("")
c.note(f"| {case} at {flight} s | translating | pinned | difference (%) | thesis (%) | difference | thesis's | aim (%) |")
c.note("|---|---|---|---|---|---|---|---|")
for label, col, p, t, th in rows:
    a, b = t[col][-1], p[col][-1]
    ours, theirs = percent_diff(a, b), percent_diff(*th)
    # The thesis's rates are in rad/s (Tables 10, 13, 18), ours in deg/s.
    ours_abs, theirs_abs = abs(a - b), abs(th[0] - th[1]) * (np.degrees(1.0) if col.endswith("_deg_s") else 1.0)
    c.note(f"| {label} ({col}) | {a:.6g} | {b:.6g} | {ours:.3g} | {theirs:.3g} | {ours_abs:.3g} | {theirs_abs:.3g} "
           f"| {aim:g} |")
    if label in OUT_OF_PLANE:
        c.check(ours < theirs or ours_abs < theirs_abs,
                f"{label}: {ours:.3g} % and {ours_abs:.3g} (the thesis's: {theirs:.3g} % and {theirs_abs:.3g}; "
                f"out of plane, either must be smaller)")
    else:
        c.check(ours < theirs, f"{label}: {ours:.3g} % (the thesis's: {theirs:.3g} %; aim {aim:g} %)")
# The histories side by side: `freeflight compare` (translating as the reference) writes its table and
# the displacement, velocity, attitude and rate plots; the report links them from the build folder, where
# scripts/verify-report writes verification-report.md.
compare_dir = os.path.join(c.work, "compare")
shutil.rmtree(compare_dir, ignore_errors=True)  # the checker's own folder: a rerun's compare writes it anew
p = subprocess.run([c.ff, "-q", "compare", outs[1], outs[0], "--output", compare_dir], capture_output=True,
                   text=True)
c.check(p.returncode == 0, f"freeflight compare: exit {p.returncode}" + (f" ({p.stderr.strip()})" if p.stderr.strip() else ""))
build = os.path.normpath(os.path.join(c.work, "..", "..", ".."))
c.note("")
for png in sorted(glob.glob(os.path.join(compare_dir, "*.png"))):
    c.note(f"![{os.path.basename(png)[:-4]}]({os.path.relpath(png, build)})")
c.note("")
c.note(f"wall time: pinned {walls[0]:.0f} s, translating {walls[1]:.0f} s "
       f"(pinned {100 * (1 - walls[0] / walls[1]):.0f} % lower; thesis 17 %, issue: at least 50 %)")
c.finish()
