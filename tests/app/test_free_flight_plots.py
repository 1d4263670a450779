#!/usr/bin/python3
"""`freeflight plot` on free-flight results folders and `freeflight compare`, on synthetic folders whose
answers are known (the coupled solver is not needed: the histories are written here, the field snapshot by
freeflight's own VTK writer, tests/app/snapshot/write_test_snapshot.cpp).

    test_free_flight_plots.py FREEFLIGHT WRITE_TEST_SNAPSHOT SCRIPTS_DIR WORK

Run A ("pinned-results", SI): a captive phase then 2 s of flight, a hinged fin, two snapshots, a run log
with the scales. Run B ("translating-results", imperial): 1.9 s on a coarser, different time grid, each
quantity off A's by a known amount. The compare table must give those amounts at the last common time
(1.9 s), their percentages and the largest differences; the plot pages and the Mach cut must be there and
right; bad folders must give exit 2 and a clear message; nothing freeflight did not write is overwritten.
"""

import csv
import importlib.util
import math
import os
import shutil
import subprocess
import sys

FREEFLIGHT, WRITER, SCRIPTS, WORK = (os.path.abspath(a) for a in sys.argv[1:5])
FT = 0.3048  # m per ft
L_REF = 2.0  # m: the reference length in run A's log
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print(f"FAIL: {what}")


def close(a, b, rel, what):
    check(abs(a - b) <= rel * max(abs(a), abs(b), 1e-300), f"{what}: {a!r} vs {b!r} (relative {rel})")


def load(name):
    spec = importlib.util.spec_from_file_location(name, os.path.join(SCRIPTS, name + ".py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


sys.path.insert(0, SCRIPTS)
plot = load("freeflight_plot")
snap = load("freeflight_snapshot")


def wrap(deg):
    return (deg + 180.0) % 360.0 - 180.0


# The two runs' motion, SI and deg, per flight time t. B's differences from A are linear in t, so
# interpolating B is exact wherever B itself is linear (all but y, whose error is bounded below).
def motion_a(t):
    return dict(x=10 * t, y=-4.9 * t * t, z=0.01 * t, vx=10.0, vy=-9.8 * t, vz=0.01, phi=30 * t, theta=5 * t,
                psi=wrap(175 + 20 * t), p=30 - 2 * t, q=5 + t, r=20.0, fin=10 * t, mach=0.9 + 0.1 * t)


def motion_b(t):
    return dict(x=10.2 * t, y=-4.9 * t * t - 0.05 * t, z=0.012 * t, vx=10.2, vy=-9.8 * t - 0.05, vz=0.012,
                phi=30.3 * t, theta=5.1 * t, psi=wrap(175 + 20.4 * t), p=30.3 - 2 * t, q=5.1 + t, r=20.2,
                fin=10.1 * t, mach=0.9 + 0.1 * t)


def motion_columns(imperial, hinges):
    L, V, F, M = ("ft", "ft_s", "lbf", "ft_lbf") if imperial else ("m", "m_s", "N", "N_m")
    c = ["step", "time_s", "flight_time_s", f"x_{L}", f"y_{L}", f"z_{L}", f"vx_{V}", f"vy_{V}", f"vz_{V}",
         "phi_deg", "theta_deg", "psi_deg", "p_deg_s", "q_deg_s", "r_deg_s", f"XC_{L}", f"YC_{L}", f"ZC_{L}",
         f"VCx_{V}", f"VCy_{V}", f"VCz_{V}", f"Fx_{F}", f"Fy_{F}", f"Fz_{F}", f"Mx_{M}", f"My_{M}", f"Mz_{M}",
         "mach", f"altitude_{L}", "phase"]
    for h in hinges:
        c += [f"hinge_{h}_deg", f"hinge_{h}_rate_deg_s", f"hinge_{h}_moment_{M}"]
    return c


def write_csv(path, columns, rows):
    with open(path, "w") as f:
        f.write(",".join(columns) + "\n")
        for r in rows:
            f.write(",".join(f"{v:.17g}" for v in r) + "\n")


def write_motion(path, times, motion, imperial, step0=1, captive=0):
    """`captive` rows at flight time 0 (phase 0, held at the t = 0 pose, as free_flight_run.cpp writes
    them) then rows at `times` (phase 2). The frame C follows the CG in x and y; its z sits 0.5 m below
    the CG's (the cut plane: z = 0.25 flow units)."""
    k = FT if imperial else 1.0
    rows = []
    for n, (t, phase) in enumerate([(0.0, 0)] * captive + [(t, 2) for t in times]):
        m = motion(max(t, 0.0))
        pos = [m["x"] / k, m["y"] / k, m["z"] / k]
        rows.append([step0 + n, 0.1 + t, t] + pos + [m["vx"] / k, m["vy"] / k, m["vz"] / k, m["phi"], m["theta"],
                    m["psi"], m["p"], m["q"], m["r"], pos[0], pos[1], pos[2] - 0.5 / k, m["vx"] / k, m["vy"] / k,
                    m["vz"] / k, 100.0 + t, -50.0, 1.0, 2.0, 30.0 * t, 0.5, m["mach"], (6000 - 4.9 * t * t) / k,
                    phase, m["fin"], 10.0, -3.0 * t])
    write_csv(path, motion_columns(imperial, ["fin1"]), rows)
    return rows


TELEMETRY_SI = ["time_s", "x_m", "y_m", "z_m", "yaw_deg", "pitch_deg", "roll_deg", "u_m_s", "v_m_s", "w_m_s",
                "vx_m_s", "vy_m_s", "vz_m_s", "p_deg_s", "q_deg_s", "r_deg_s", "mach", "altitude_m", "qbar_Pa",
                "alpha_deg", "beta_deg", "alpha_total_deg", "Fx_N", "Fy_N", "Fz_N", "Mx_N_m", "My_N_m",
                "Mz_N_m", "CX", "CY", "CZ", "Cl", "Cm", "Cn", "hinge_fin1_deg"]


def write_telemetry(path, times, mach_at_release=0.9, speed=300.0):
    rows = []
    for t in times:
        m = motion_a(t)
        rows.append([t, m["x"], 0.0, 4.9 * t * t, 0.0, -m["theta"], m["phi"], speed, 0.0, 9.8 * t, m["vx"], 0.0,
                     -m["vy"], m["p"], m["q"], m["r"], mach_at_release, 6000 - 4.9 * t * t, 20000.0, 2.0, 0.0, 2.0,
                     -100.0, 0.0, 50.0, 0.0, 30.0 * t, 0.0, -0.1, 0.0, 0.05, 0.0, 0.01 * t, 0.0, m["fin"]])
    write_csv(path, TELEMETRY_SI, rows)


def write_marker(run_dir):
    """The marker freeflight leaves (app/results_marker.hpp), listing every file there."""
    entries = []
    for root, dirs, files in os.walk(run_dir):
        rel = os.path.relpath(root, run_dir)
        if rel != ".":
            entries.append(f"folder {rel}")
        entries += [f"file {os.path.normpath(os.path.join(rel, f))}" for f in sorted(files)]
    with open(os.path.join(run_dir, "freeflight-run.txt"), "w") as f:
        f.write("freeflight results folder, marker format 2\n# run of synthetic.toml at 2026-12-24 03:00:00 UTC\n")
        f.write("\n".join(entries) + "\n")


def grid(t0, t1, h):
    n = int(round((t1 - t0) / h))
    return [round(t0 + i * h, 10) for i in range(n + 1)]


def run(*args, expect):
    p = subprocess.run([FREEFLIGHT, *args], cwd=WORK, capture_output=True, text=True)
    check(p.returncode == expect, f"`freeflight {' '.join(args)}` exited {p.returncode}, expected {expect}\n"
          f"stdout: {p.stdout}\nstderr: {p.stderr}")
    return p


def marker_entries(run_dir):
    with open(os.path.join(run_dir, "freeflight-run.txt")) as f:
        return set(line.strip() for line in f if line.startswith(("file ", "folder ")))


shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
A = os.path.join(WORK, "pinned-results")
B = os.path.join(WORK, "translating-results")
for d in (A, B):
    os.makedirs(d)

# ---- Run A: SI, captive rows first, snapshots at steps 55 (t = 0.5) and 205 (t = 2) ------------------
# A's flight rows start one step after release (0.01 s); the release state is the last captive row.
times_a = grid(0.0, 2.0, 0.01)[1:]
rows_a = write_motion(os.path.join(A, "motion_store.csv"), times_a, motion_a, False, captive=5)
write_motion(os.path.join(A, "motion_decoy.csv"), times_a, motion_a, False, captive=5)  # a body only A has
write_telemetry(os.path.join(A, "telemetry_store.csv"), times_a)
with open(os.path.join(A, "run.log"), "w") as f:
    f.write("scales: rho_inf 0.653 kg/m^3, a_inf 316.1 m/s, p_inf 46560 Pa, T_inf 248.7 K, L_ref 2 m, q_inf "
            "11730 Pa, free-stream velocity 189.7 m/s, time unit L_ref/a_inf 0.006327 s; grid unit 1 m\n")
step_of = {t: r[0] for r, t in zip(rows_a[5:], times_a)}
for t in (0.5, 2.0):
    step = int(step_of[t])
    subprocess.run([WRITER, os.path.join(A, f"flow_{step:06d}.vtm"), repr((0.1 + t) / 0.006327),
                    os.path.join(A, f"flow_surface_{step:06d}.vtp")], check=True)
write_marker(A)

# ---- Run B: imperial, t = 0 .. 1.9 every 0.02 s ------------------------------------------------------
times_b = grid(0.0, 1.9, 0.02)
write_motion(os.path.join(B, "motion_store.csv"), times_b, motion_b, True)
write_motion(os.path.join(B, "motion_extra.csv"), times_b, motion_b, True)
write_marker(B)

# ---- The snapshot reader and the cut ------------------------------------------------------------------
shots = snap.snapshots(A)
check(sorted(shots) == [55, 205], f"snapshots found: {sorted(shots)}")
blocks = snap.read_vtm(shots[205])
check([b.name for b in blocks] == ["background", "store.body"], f"block names {[b.name for b in blocks]}")
check(blocks[0].cells == (16, 12, 8) and blocks[1].cells == (12, 8, 8), "block sizes")
check(set(blocks[0].fields) >= {"density", "velocity", "mach_relative", "mach", "iblank"}, "fields read")
close(blocks[0].time, 2.1 / 0.006327, 1e-15, "TimeValue")  # written with 17 digits: read back exactly
# The plane z = 0.25 of run A's last step: CG z 0.5 m above frame C's, over L_ref = 2 m.
l_ref, a_inf = plot.flow_scales(A, [])
check((l_ref, a_inf) == (2.0, 316.1), f"scales from the run log: {l_ref}, {a_inf}")
place = plot.CutPlace(plot.flight_rows(plot.Table(os.path.join(A, "motion_store.csv"))), 205, l_ref, a_inf)
check(place.cg is not None, "the CG in frame C (L_ref from the run log)")
if place.cg:
    # Positions pass through (x - X_C) / L_ref: exact here but for the rounding of z - 0.5 (1e-15 of 19).
    for got, want, axis in zip(place.cg, (0.0, 0.0, 0.25), "xyz"):
        check(abs(got - want) < 1e-12, f"CG {axis} in C: {got}")
    close(place.flight_time, 2.0, 1e-15, "the snapshot's flight time")
    m = motion_a(2.0)
    for got, want, axis in zip(place.v_cg, (m["vx"] / 316.1, m["vy"] / 316.1, m["vz"] / 316.1), "xyz"):
        close(got, want, 1e-15, f"CG velocity {axis} in units of a_inf")
# Mach relative to a moving body: the snapshot's velocity is (M + 0.1, 0, 0) with Mach M + 0.1 (a = 1), so
# relative to (0.1, 0, 0) it is M, the mach_relative field; a vertical velocity adds in quadrature.
rel = snap.mach_relative_to(blocks[0], (0.1, 0.0, 0.0))
check(abs(rel - blocks[0].fields["mach_relative"]).max() < 1e-14, "Mach relative to a body moving along x")
rel = snap.mach_relative_to(blocks[1], (1.0, 0.3, 0.4))
check(abs(rel - 0.5).max() < 1e-14, "Mach relative to a body moving at (1, 0.3, 0.4)")  # |(0, -0.3, -0.4)|
polys, values = snap.cut_block(blocks[0], 0.25, "mach_relative")
# Background: 16 x 12 cells of 0.25 on the plane, less the 4 x 2 holes (iblank 0) around the store.
close(float(snap.polygon_areas(polys).sum()), 48.0 - 8 * 0.25, 1e-12, "background cut area (holes left out)")
check(len(values) == 16 * 12 - 8, f"background cut cells: {len(values)}")
every, iblank = snap.cut_block(blocks[0], 0.25, "iblank", skip_blanked=False)  # the holes, drawn blank
check(len(iblank) == 16 * 12 and sum(iblank == 0) == 8, f"background holes on the plane: {sum(iblank == 0)}")
mid_x = 0.5 * (polys[..., 0].min(axis=1) + polys[..., 0].max(axis=1))
check(max(abs(v - (0.6 + 0.05 * x)) for v, x in zip(values, mid_x)) < 1e-12, "cut values are the cells' own")
# The store block has vertices on z = 0.25: the plane is nudged to cut the cells above, not touch both.
polys, values = snap.cut_block(blocks[1], 0.25, "mach_relative")
close(float(snap.polygon_areas(polys).sum()), 6.0, 1e-9, "store cut area, plane along grid faces")
check(len(values) == 12 * 8, f"store cut cells (fringes kept): {len(values)}")
polys, values = snap.cut_block(blocks[1], 5.0, "mach_relative")
check(len(values) == 0, "a plane outside the block cuts nothing")
# The wall surface: the closed box's section a closed 1 x 0.5 rectangle, the open fin plate's a segment.
surface = snap.surface_file(shots[205])
check(os.path.basename(surface) == "flow_surface_000205.vtp", f"the snapshot's surface: {surface}")
chains = snap.cut_surface(*snap.read_vtp(surface), 0.25)
closed = [xy for c, xy in chains if c]
opened = [xy for c, xy in chains if not c]
check(len(closed) == 1 and len(opened) == 1, f"surface sections: {len(closed)} closed, {len(opened)} open")
if closed:
    close(float(snap.polygon_areas(closed[0][None])[0]), 0.5, 1e-12, "the body's section")
if opened:
    check(len(opened[0]) == 2 and abs(abs(opened[0][1][0] - opened[0][0][0]) - 0.4) < 1e-12, "the fin's segment")
check(snap.cut_surface(*snap.read_vtp(surface), 2.0) == [], "a plane above the surface cuts nothing")

# L_ref without a run log: a_inf (|u, v, w| / mach of the first telemetry row) times the time unit
# (time_s / time of a loads history): 300 / 0.75 * 0.005 = 2 m.
F = os.path.join(WORK, "no-log")
os.makedirs(F)
write_csv(os.path.join(F, "loads_store.csv"), ["step", "time", "time_s"], [[1, 10.0, 0.05], [2, 20.0, 0.1]])
write_telemetry(os.path.join(F, "telemetry_store.csv"), [0.0, 0.1], mach_at_release=0.75)
l_ref = plot.reference_length(F, [], [("store", plot.Table(os.path.join(F, "telemetry_store.csv")))])
check(l_ref is not None and abs(l_ref - 2.0) < 1e-12, f"L_ref from the histories: {l_ref}")
# The flight rows: the last captive row (the state at release, flight time 0) and the 200 flown.
tab = plot.flight_rows(plot.Table(os.path.join(A, "motion_store.csv")))
check(len(tab) == 201 and tab.col("phase")[0] == 0 and tab.col("flight_time_s")[0] == 0.0
      and tab.col("step")[0] == 5, f"flight rows: {len(tab)}, from step {tab.col('step')[0]}")
# Run A's Mach goes 0.9 + 0.1 t: supersonic at t = 1 s.
tab = plot.flight_rows(plot.Table(os.path.join(A, "motion_store.csv")))
crossing = plot.supersonic_time(tab.col("flight_time_s"), tab.col("mach"))
check(crossing is not None and abs(crossing - 1.0) < 1e-9, f"supersonic at {crossing}")

# ---- freeflight plot -----------------------------------------------------------------------------------
run("plot", A, "--at", "0.45", "--quiet", expect=0)
# Two stores (store, decoy): a Mach cut through each one's CG, at the last snapshot and the one nearest 0.45 s.
pages = ["cfd_trajectory", "cfd_velocity", "cfd_attitude", "cfd_rates", "cfd_loads", "fins", "mach_history",
         "mach_cut_000205_store", "mach_cut_000055_store", "mach_cut_000205_decoy", "mach_cut_000055_decoy",
         "coefficients", "attitude", "loads"]
for page in pages:
    path = os.path.join(A, "plots", page + ".png")
    check(os.path.isfile(path) and os.path.getsize(path) > 10000, f"plot page {page}.png")
entries = marker_entries(A)
check("folder plots" in entries and "file plots/mach_cut_000205_store.png" in entries, "the pages in A's marker")
run("plot", B, expect=0)  # imperial, no snapshot, no telemetry
for page in ["cfd_trajectory", "cfd_attitude", "cfd_rates", "cfd_loads", "fins", "mach_history"]:
    check(os.path.isfile(os.path.join(B, "plots", page + ".png")), f"imperial run: {page}.png")
check(not any(f.startswith("mach_cut") for f in os.listdir(os.path.join(B, "plots"))), "no snapshot, no cut")
run("plot", A, "--at", "soon", expect=2)

# ---- freeflight compare --------------------------------------------------------------------------------
p = run("compare", "--help", expect=0)
check("--output" in p.stdout and "run_b" in p.stdout, "compare --help")
run("compare", A, expect=2)  # RUN_B missing: a usage error
p = run("compare", A, B, expect=0)
check("CG displacement x" in p.stdout and "% of A" in p.stdout, "the table printed")
out = os.path.join(B, "compare-pinned-results")
made = ["compare_store.csv", "compare_store.md"] + [f"compare_store_{g}.png" for g in
                                                    ("displacement", "velocity", "attitude", "rates", "hinges")]
for f in made:
    check(os.path.isfile(os.path.join(out, f)), f"compare wrote {f}")
check(not os.path.exists(os.path.join(out, "compare_decoy.csv")), "only bodies both runs have")
entries = marker_entries(B)
check("folder compare-pinned-results" in entries and all(f"file compare-pinned-results/{f}" in entries
                                                          for f in made), "compare's files in B's marker")
with open(os.path.join(out, "compare_store.csv")) as f:
    table = {r["quantity"]: r for r in csv.DictReader(f)}
T = 1.9  # the last common time
a, b = motion_a(T), motion_b(T)
unwrapped = {"psi": (175 + 20 * T, 175 + 20.4 * T)}
# (quantity, A, B, the basis of its percentage)
expected = [("CG displacement x", a["x"], b["x"], a["x"]), ("CG displacement y", a["y"], b["y"], a["y"]),
            ("CG displacement z", a["z"], b["z"], a["z"]), ("velocity vx", 10.0, 10.2, 10.0),
            ("velocity vy", a["vy"], b["vy"], 9.8 * T), ("velocity vz", 0.01, 0.012, 0.01),
            ("roll phi", a["phi"], b["phi"], a["phi"]), ("pitch theta", a["theta"], b["theta"], a["theta"]),
            ("yaw psi", unwrapped["psi"][0], unwrapped["psi"][1], 20 * T), ("rate p", a["p"], b["p"], 30.0),
            ("rate q", a["q"], b["q"], a["q"]), ("rate r", 20.0, 20.2, 20.0),
            ("hinge fin1", a["fin"], b["fin"], a["fin"])]
da = math.sqrt(a["x"] ** 2 + a["y"] ** 2 + a["z"] ** 2)
db = math.sqrt(b["x"] ** 2 + b["y"] ** 2 + b["z"] ** 2)
expected.append(("CG displacement magnitude", da, db, da))
for name, va, vb, basis in expected:
    r = table.get(name)
    check(r is not None, f"compare row {name}")
    if r is None:
        continue
    # B's values are read from ft and converted (17 digits each way) and interpolated at a node of B's
    # grid: exact to a few ulps of the largest value that enters (19 m, 213 deg): 1e-12 relative is ample.
    close(float(r["A_end"]), va, 1e-12, f"{name}: A")
    close(float(r["B_end"]), vb, 1e-12, f"{name}: B")
    check(abs(float(r["difference"]) - (vb - va)) <= 1e-12 * max(abs(va), abs(vb)), f"{name}: B - A")
    close(float(r["percent"]), 100 * abs(vb - va) / abs(basis), 1e-9, f"{name}: percent")
    # The differences of velocities and rates are constant, the others grow linearly in t, so the largest
    # is at the end; for y, B's quadratic term interpolated at the midpoints of its 0.02 s steps adds
    # 4.9 (0.01)^2 = 4.9e-4 m, which at 1.89 s still leaves |B - A| below the end's 0.095 m.
    close(float(r["max_abs_difference"]), abs(vb - va), 1e-9, f"{name}: largest difference")
    if not name.startswith(("velocity", "rate")):
        close(float(r["max_difference_time_s"]), T, 1e-12, f"{name}: when")
check(table["velocity vx"]["percent_of"] == "max |A|" and table["roll phi"]["percent_of"] ==
      "change since release", "what the percentages are of")
with open(os.path.join(out, "compare_store.md")) as f:
    md = f.read()
check("| CG displacement x | m |" in md and "2.000 %" in md, "the Markdown table")
run("compare", A, B, "--quiet", expect=0)  # again: its own files are replaced

# An output folder holding a compare_ file that freeflight did not write: refused, left as it was.
mine = os.path.join(WORK, "mine")
os.makedirs(mine)
with open(os.path.join(mine, "compare_store.csv"), "w") as f:
    f.write("my notes\n")
p = run("compare", A, B, "--output", mine, expect=2)
check("did not write it" in p.stderr, f"refusal names the reason: {p.stderr}")
with open(os.path.join(mine, "compare_store.csv")) as f:
    check(f.read() == "my notes\n", "the user's file untouched")
other = os.path.join(WORK, "elsewhere")
run("compare", A, B, "--output", other, "--quiet", expect=0)
check(os.path.isfile(os.path.join(other, "compare_store.csv")), "compare into a new folder elsewhere")

# Folders that cannot be compared: exit 2, a message saying why, nothing written.
C = os.path.join(WORK, "flow-results")
os.makedirs(C)
write_telemetry(os.path.join(C, "telemetry_store.csv"), [0.0, 0.1])
p = run("compare", A, C, expect=2)
check("not a free-flight results folder" in p.stderr, f"not free flight: {p.stderr}")
p = run("compare", os.path.join(WORK, "nowhere"), B, expect=2)
check("no such results folder" in p.stderr, f"missing folder: {p.stderr}")
D = os.path.join(WORK, "other-body")
os.makedirs(D)
write_motion(os.path.join(D, "motion_bomb.csv"), times_b, motion_b, True)
p = run("compare", A, D, expect=2)
check("share no body" in p.stderr, f"no shared body: {p.stderr}")
E = os.path.join(WORK, "later")
os.makedirs(E)
write_motion(os.path.join(E, "motion_store.csv"), grid(5.0, 6.0, 0.1), motion_b, False)
p = run("compare", A, E, expect=2)
check("share no flight time" in p.stderr, f"no common time: {p.stderr}")
for d in (C, D, E):
    check(not any(f.startswith("compare") for f in os.listdir(d)), f"nothing written into {d}")

if failures:
    print(f"{len(failures)} checks failed")
    sys.exit(1)
print("free-flight plots and compare: all checks passed")
