#!/usr/bin/env python3
"""make verify: the extended free flights of examples/mk84-extended (issue 11, thesis §4.2.3).

mk84-extended: the MK-84-class store released at Mach 0.6 at sea level and flown for 135 s in the pinned
mode in Beggar's constant atmosphere. The run is killed (SIGKILL: no checkpoint of its own, no warning) once
its motion history has passed KILL_ROWS rows, and continued from the last periodic checkpoint: it must
finish the 135 s, and the rows up to that checkpoint must be the killed run's byte for byte. Reported
against the thesis (Figures 29-36): where the store turns supersonic (31 s), its Mach number (1.47) and
fall (167,000 ft) at 135 s, its final pitch (86.2 deg nose down). Checked: it turns supersonic, it does not
depart after the release transient, and it ends in a steady trim (the preset's static margin on these
grids is about zero at 3 deg of incidence: it trims there, where the thesis's store settled along its
path).

mk84-20kft: the same store from Mach 0.6 at 20,000 ft to the ground (about 36 s), once in the US 1976
atmosphere and once in the release air. Checked: each reaches the ground without departing, the far
field of the 1976 run is the 1976 air at every row's altitude (rho_inf, p_inf), the constant run's is the
release air; the 1976 run, in ever denser and warmer air, is slower in Mach number at the ground and
gets there later.

Usage: check_extended.py FREEFLIGHT WORK_DIR CASE   (CASE: mk84-extended, mk84-20kft)"""
import os
import signal
import subprocess
import sys
import time

import numpy as np

from ffcheck import HERE, Checker, checkpoint, free_rows, motion, telemetry

EXAMPLES = os.path.normpath(os.path.join(HERE, "..", "..", "examples", "mk84-extended"))
KILL_ROWS = 1000  # about 14 s of flight (300 rows of captive phase and short steps, then 20 ms a row)
THESIS = {"supersonic_s": 31.0, "mach_end": 1.47, "fall_ft": 167000.0, "pitch_end_deg": -86.2}
FT = 0.3048


def us1976_troposphere(z):
    """US Standard Atmosphere 1976 below 11 km geopotential (the fall from 20,000 ft stays there): density
    (kg/m^3) and pressure (Pa) at geometric altitude z (m)."""
    r0, g0, rgas, lapse, t0, p0 = 6356766.0, 9.80665, 287.05287, -0.0065, 288.15, 101325.0
    h = r0 * z / (r0 + z)
    t = t0 + lapse * h
    p = p0 * (t / t0) ** (-g0 / (rgas * lapse))
    return p / (rgas * t), p


def deck(name):
    return os.path.relpath(os.path.join(EXAMPLES, name), HERE)


def run_killed_and_continued(c, name):
    """Runs the deck, kills it with SIGKILL after KILL_ROWS motion rows, continues it from its checkpoint;
    returns (output dir, rows before the kill, total wall seconds)."""
    out = os.path.join(c.work, name)
    hist = os.path.join(out, "motion_mk84.csv")
    cmd = [c.ff, "-q", "run", os.path.join(HERE, deck(name + ".toml")), "--output", out]
    t0 = time.monotonic()
    p = subprocess.Popen(cmd + ["--force"], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    rows = 0
    while p.poll() is None:
        time.sleep(5)
        if os.path.exists(hist):
            with open(hist) as f:
                rows = sum(1 for _ in f) - 1
        if rows >= KILL_ROWS:
            p.send_signal(signal.SIGKILL)
            break
    p.wait()
    killed = [] if not os.path.exists(hist) else open(hist).read().splitlines()
    c.check(p.returncode == -signal.SIGKILL, f"killed by SIGKILL after {rows} motion rows (exit {p.returncode})")
    ck = checkpoint(out)
    c.check(ck is not None, f"a checkpoint was left by the periodic writes ({ck})")
    if ck is None:
        c.finish()
    r = subprocess.run(cmd + ["--restart", ck], capture_output=True, text=True)
    wall = time.monotonic() - t0
    c.check(r.returncode == 0, f"continued from {os.path.basename(ck)} to the end: exit {r.returncode} "
                               f"{r.stderr.strip()[-300:]}")
    done = open(hist).read().splitlines()
    # The restart truncated the history to the checkpoint's step and went on: the rows it kept are the
    # killed run's, and those after it were computed again.
    kept = 0
    while kept < min(len(killed), len(done)) and killed[kept] == done[kept]:
        kept += 1
    c.check(kept > 1 and kept <= len(killed),
            f"the continued history starts with {kept - 1} rows equal byte for byte to the killed run's "
            f"(of {len(killed) - 1} it had written)")
    return out, rows, wall


def extended(c):
    out, killed_at, wall = run_killed_and_continued(c, "mk84-extended")
    m, t = motion(out), telemetry(out)
    free = free_rows(m)
    tf, mach = m["flight_time_s"][free], m["mach"][free]
    c.check(abs(tf[-1] - 135.0) < 0.021, f"flew {tf[-1]:.3f} s of 135 (steps of 20 ms)")
    c.note(f"wall time of the whole flight, kill and restart included: {wall / 3600:.2f} h "
           f"(load {os.getloadavg()[0]:.1f}; issue 11 aims at 2 h on this 2-core machine)")
    above = np.nonzero(mach >= 1.0)[0]
    c.check(len(above) > 0, f"turns supersonic: largest Mach {mach.max():.3f}")
    if len(above):
        k = above[0]
        t1 = tf[k - 1] + (1.0 - mach[k - 1]) * (tf[k] - tf[k - 1]) / (mach[k] - mach[k - 1])
        c.note(f"Mach 1 at {t1:.1f} s of flight (thesis: {THESIS['supersonic_s']:.0f} s)")
    ft = t["time_s"]  # the telemetry's rows are the flight's, from release on
    alpha = t["alpha_total_deg"]
    for s in [x for x in (10, 20, 30, 40, 60, 80, 100, 120, 135) if x <= tf[-1] + 1e-9] + [tf[-1]]:
        i = min(np.searchsorted(tf, s - 1e-9), len(tf) - 1)
        j = min(np.searchsorted(ft, s - 1e-9), len(ft) - 1)
        c.note(f"  t {tf[i]:6.1f} s: Mach {mach[i]:.3f}, altitude {m['altitude_ft'][free][i]:9.0f} ft, "
               f"pitch {t['pitch_deg'][j]:7.2f} deg, total angle of attack {alpha[j]:6.2f} deg")
    fall = m["altitude_ft"][free][0] - m["altitude_ft"][free][-1]
    c.note(f"at {tf[-1]:.1f} s: Mach {mach[-1]:.3f} (thesis at 135 s {THESIS['mach_end']}), fall {fall:.0f} ft "
           f"(thesis {THESIS['fall_ft']:.0f}), pitch {t['pitch_deg'][-1]:.2f} deg (thesis {THESIS['pitch_end_deg']})")
    if tf[-1] < 135.0 - 0.021:
        return  # flew short (failed above): the rest is about the end of the 135 s
    # The thesis's store settled down its flight path (86.2 deg nose down at 135 s). This preset does not
    # and should not: its static pitching moment on these grids (flow decks held at incidence, Mach 0.6:
    # -0.013, -0.015, -0.005, +0.015 at 1, 2, 3, 4 deg, restoring positive) changes sign at about 3 deg,
    # and at Mach 1.4 and 3.1 deg at the attitude of the flight's end it is 0.00 to 0.01: a near-neutral
    # store trims on a cone of about 3 deg (examples/mk84-extended/README.md "Status"). So the checks are
    # what that physics implies: no departure after the release transient, and a steady trim at the end.
    after = alpha[ft >= 10.0]
    c.check(after.max() < 10.0, f"no departure: the largest total angle of attack after 10 s is "
                                f"{after.max():.2f} deg (the release transient's {alpha[(ft > 0.0) & (ft <= 10.0)].max():.2f} deg)")
    last = ft >= ft[-1] - 10.0
    rates = np.max(np.hypot(t["q_deg_s"][last], t["r_deg_s"][last]))
    c.check(np.ptp(alpha[last]) < 0.5 and rates < 1.0,
            f"a steady trim over the last 10 s: total angle of attack {alpha[last].min():.2f} to "
            f"{alpha[last].max():.2f} deg, pitch and yaw rates at most {rates:.2f} deg/s")
    c.note(f"the thesis's store ended along its flight path; this one trims at {alpha[-1]:.2f} deg")


def twenty_thousand_feet(c):
    runs = {}
    for atm in ("us1976", "constant"):
        name = f"mk84-20kft-{atm}"
        out, wall = c.run(deck(name + ".toml"), name, timeout=20000)
        runs[atm] = motion(out)
        m = runs[atm]
        free = free_rows(m)
        # stop_at_ground: the run ends at the first step whose CG is at or below altitude 0, about 36 s in.
        ft = m["flight_time_s"][free]
        c.check(m["altitude_ft"][-1] <= 0.0 < m["altitude_ft"][-2] and 30.0 < ft[-1] < 45.0,
                f"{atm}: reached the ground at {ft[-1]:.3f} s of flight ({m['altitude_ft'][-1]:.0f} ft), "
                f"Mach {m['mach'][-1]:.4f} ({wall / 60:.1f} min wall)")
        t = telemetry(out)
        after = t["alpha_total_deg"][t["time_s"] >= 10.0]
        c.check(after.max() < 10.0, f"{atm}: no departure: total angle of attack at most {after.max():.2f} deg "
                                    f"after 10 s")
    u, k = runs["us1976"], runs["constant"]
    slug, lbf = 14.593902937206364, 4.4482216152605
    air = np.array([us1976_troposphere(h * FT) for h in u["altitude_ft"]])  # rows of (density, pressure), SI
    rho_1976, p_1976 = air[:, 0] * FT ** 3 / slug, air[:, 1] * FT ** 2 / lbf
    err_rho = np.max(np.abs(u["rho_inf_slug_ft3"] / rho_1976 - 1.0))
    err_p = np.max(np.abs(u["p_inf_lbf_ft2"] / p_1976 - 1.0))
    # 1e-5: the flow takes its far field at each step's predicted poses, the row's altitude is the
    # corrected one (motion_update = "newton"): millimetres apart, 1e-7 of density per 4 mm at 9 km of
    # scale height (measured: 4.6e-7 and 6.2e-7).
    c.check(err_rho < 1e-5 and err_p < 1e-5,
            f"us1976: the far field is the 1976 air at each row's altitude: density within {err_rho:.1e}, "
            f"pressure within {err_p:.1e} (of {len(rho_1976)} rows)")
    ratio = u["rho_inf_slug_ft3"][-1] / u["rho_inf_slug_ft3"][0]
    c.note(f"us1976: the far-field density grew {ratio:.3f} times on the way down")
    spread = np.ptp(k["rho_inf_slug_ft3"]) / k["rho_inf_slug_ft3"][0]
    c.check(spread == 0.0, f"constant: the far field stays the release air (spread {spread:.1e})")
    c.check(u["mach"][-1] < k["mach"][-1] and u["flight_time_s"][-1] > k["flight_time_s"][-1],
            f"the denser, warmer air slows the store: Mach at the ground {u['mach'][-1]:.4f} (us1976) against "
            f"{k['mach'][-1]:.4f} (constant), reached at {u['flight_time_s'][-1]:.2f} s against "
            f"{k['flight_time_s'][-1]:.2f} s")


CASES = {"mk84-extended": extended, "mk84-20kft": twenty_thousand_feet}
if len(sys.argv) < 4 or sys.argv[3] not in CASES:
    sys.exit(__doc__)
checker = Checker(sys.argv[3], sys.argv)
CASES[sys.argv[3]](checker)
checker.finish()
