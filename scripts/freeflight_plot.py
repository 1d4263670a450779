#!/usr/bin/python3
"""Plots a freeflight run: `freeflight plot RUN_DIR` calls this script.

    /usr/bin/python3 scripts/freeflight_plot.py RUN_DIR [--quiet]

Reads every telemetry_<body>.csv in RUN_DIR (columns named with their units, written by
src/coupling/telemetry_writer.cpp, SI or imperial) and residuals.csv when present (a `step` column and one
column per equation's L2 residual norm), and writes PNG files into RUN_DIR/plots/:

    trajectory_side.png    downrange vs height, relative to the release point (side view)
    trajectory_top.png     downrange vs cross range (view from above)
    attitude.png           yaw, pitch, roll vs time
    rates.png              body rates p, q, r vs time
    flight_conditions.png  Mach, altitude, dynamic pressure, angle of attack and sideslip vs time
    coefficients.png       body-axis force and moment coefficients vs time
    loads.png              body-axis forces and moments vs time
    separation.png         the first second: displacement, pitch, pitch rate, angle of attack, normal force
                           (runs longer than 3 s)
    hinges.png             hinge angles of moving components (when a body has any; zoomed on the motion
                           when it ends early in the run)
    convergence.png        residual norms vs step, each equation's normalised by its first value, and the
                           total (when residuals.csv is present)

A free-flight folder (it holds motion_<body>.csv, coupling/free_flight.hpp: the motion in the CFD frame)
adds, against flight time from the end of the captive phase:

    cfd_trajectory.png     CG x, y (up), z in the CFD inertial frame I, and altitude
    cfd_velocity.png       CG velocity vx, vy, vz in I
    cfd_attitude.png       roll φ, pitch θ, yaw ψ about the CFD axes
    cfd_rates.png          p, q, r in the CFD body axes
    cfd_loads.png          the flow loads Fx..Mz (I axes, about the CG)
    fins.png               hinge angles, rates and hinge moments (when a body has hinged components)
    mach_history.png       Mach vs flight time, with the time it turns supersonic
    mach_cut_<step>.png    Mach relative to the store (|V - v_CG| / a) on the plane z = z_CG through the
                           store's axis, cell by cell from the field snapshot <stem>_<step>.vtm (holes left
                           out, bodies grey from <stem>_surface_<step>.vtp): the last
                           snapshot's, and with --at T1,T2,... the snapshot nearest each flight time
                           (mach_cut_<step>_<body>.png, one per store, when there are several)

    /usr/bin/python3 scripts/freeflight_plot.py RUN_DIR [--at T1,T2,...] [--quiet]

Several bodies are drawn on the same axes, one colour each. Exit status: 0 on success; 2 when RUN_DIR is not
a folder or holds neither telemetry nor residuals (nothing to plot); 1 on any other failure.
"""

import argparse
import csv
import math
import os
import re
import sys

import matplotlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # freeflight_snapshot.py lies beside it
matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt  # noqa: E402  (after the backend choice)
import numpy as np  # noqa: E402

EXIT_BAD_INPUT = 2
LINE_STYLES = ["-", "--", ":", "-."]

# Column-name unit suffixes (telemetry_writer.cpp) and how to print them, longest first so that `_m_s`
# wins over `_s` and `_ft_lbf` over `_lbf`.
UNIT_SUFFIXES = [
    ("_lbf_ft2", "lbf/ft²"),
    ("_ft_lbf", "ft·lbf"),
    ("_deg_s", "deg/s"),
    ("_ft_s", "ft/s"),
    ("_m_s", "m/s"),
    ("_N_m", "N·m"),
    ("_lbf", "lbf"),
    ("_deg", "deg"),
    ("_Pa", "Pa"),
    ("_ft", "ft"),
    ("_m", "m"),
    ("_N", "N"),
    ("_s", "s"),
]

# The smallest span an axis shows, per unit. A quantity that varies by less is drawn as the flat line it
# is: a planar trajectory's round-off drift (1e-22 m of cross range, 1e-21 deg of yaw) would otherwise be
# magnified to fill the plot and read as motion.
MIN_SPAN = {
    "m": 1.0, "ft": 3.0, "deg": 1.0, "deg/s": 1.0, "m/s": 0.1, "ft/s": 0.3, "N": 10.0, "lbf": 2.0,
    "N·m": 10.0, "ft·lbf": 10.0, "Pa": 10.0, "lbf/ft²": 0.2, "s": 1e-3, "": 1e-3,
}


def readable_axis(ax, axis, unit):
    """Widens the axis to at least MIN_SPAN of its unit and writes plain tick labels, without the
    offset ("+6.096e3") or the multiplier ("1e-22") that matplotlib puts in the corner."""
    get, put = (ax.get_ylim, ax.set_ylim) if axis == "y" else (ax.get_xlim, ax.set_xlim)
    a, b = get()
    lo, hi = min(a, b), max(a, b)
    floor = max(MIN_SPAN.get(unit, 0.0), 1e-9 * max(abs(lo), abs(hi)))
    if hi - lo < floor:
        mid = 0.5 * (lo + hi)
        lo, hi = mid - 0.5 * floor, mid + 0.5 * floor
        put((lo, hi) if a <= b else (hi, lo))
    if (ax.get_yscale() if axis == "y" else ax.get_xscale()) == "linear":
        ax.ticklabel_format(axis=axis, style="plain", useOffset=False)


class Table:
    """A numeric CSV: column names and a 2-D array of rows. Rows that do not parse (a run still being
    written, a truncated last line) are skipped."""

    def __init__(self, path):
        self.path = path
        with open(path, newline="") as f:
            reader = csv.reader(f)
            try:
                self.columns = [c.strip() for c in next(reader)]
            except StopIteration:
                self.columns = []
            rows = []
            for cells in reader:
                if len(cells) != len(self.columns):
                    continue
                try:
                    rows.append([float(c) for c in cells])
                except ValueError:
                    continue
        self.data = np.array(rows, dtype=float).reshape(len(rows), len(self.columns))

    def __len__(self):
        return self.data.shape[0]

    def has(self, name):
        return name in self.columns

    def col(self, name):
        return self.data[:, self.columns.index(name)]

    def subset(self, rows):
        """A copy holding only `rows` (a boolean mask or indices)."""
        t = Table.__new__(Table)
        t.path, t.columns, t.data = self.path, self.columns, self.data[rows]
        return t

    def find(self, base):
        """The column `base_<unit>` (or plain `base`) and its printable unit, or (None, None)."""
        if base in self.columns:
            return base, ""
        for suffix, label in UNIT_SUFFIXES:
            if base + suffix in self.columns:
                return base + suffix, label
        return None, None


def body_name(path):
    name = os.path.basename(path)
    return re.sub(r"^telemetry_(.*)\.csv$", r"\1", name)


def with_unit(label, unit):
    return f"{label} [{unit}]" if unit else label


def new_figure(n_rows, title, height_per_row=2.6):
    fig, axes = plt.subplots(n_rows, 1, figsize=(10, max(4.0, height_per_row * n_rows + 1.0)), sharex=True,
                             squeeze=False)
    fig.suptitle(title, fontsize=14)
    return fig, [a[0] for a in axes]


def finish(fig, axes, path, written, legend=True):
    for ax in axes:
        ax.grid(True, alpha=0.4)
        if legend and ax.get_legend_handles_labels()[0]:
            ax.legend(loc="best", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    written.append(path)


def time_axis(tables, time_base="time"):
    for _, t in tables:
        name, unit = t.find(time_base)
        if name:
            return with_unit(time_base.replace("_", " "), unit)
    return f"{time_base.replace('_', ' ')} [s]"


def clip_short_peaks(ax, series):
    """Keeps brief peaks (an ejector stroke: 50 ms of a 40 s flight) from flattening the rest: when the
    full range is many times that of the 0.5th-99.5th percentiles, shows the latter and says so on the plot."""
    if not series:
        return
    y = np.concatenate(series)
    y = y[np.isfinite(y)]
    if y.size < 100:
        return
    lo, hi = np.percentile(y, [0.5, 99.5])
    full_lo, full_hi = y.min(), y.max()
    if hi - lo <= 0 or full_hi - full_lo < 4 * (hi - lo):
        return
    margin = 0.3 * (hi - lo)
    ax.set_ylim(lo - margin, hi + margin)
    ax.text(0.01, 0.97, f"brief peaks off scale (full range {full_lo:.4g} to {full_hi:.4g})",
            transform=ax.transAxes, va="top", fontsize=8, color="0.3")


def plot_time_series(tables, quantities, title, path, written, clip_peaks=False, end_time=None,
                     time_base="time"):
    """One subplot per (label, [column bases]) entry; each base drawn for each body. clip_peaks: see
    clip_short_peaks; end_time: draw only rows up to that time; time_base: the time column's base name
    (`flight_time` for a free flight's motion history)."""
    present = [(label, bases) for label, bases in quantities
               if any(t.find(b)[0] for _, t in tables for b in bases)]
    if not present:
        return
    fig, axes = new_figure(len(present), title)
    for ax, (label, bases) in zip(axes, present):
        unit = ""
        drawn = []
        for i_body, (body, t) in enumerate(tables):
            tname, _ = t.find(time_base)
            if tname is None:
                continue
            rows = t.col(tname) <= end_time if end_time is not None else slice(None)
            for i_base, base in enumerate(bases):
                name, u = t.find(base)
                if name is None:
                    continue
                unit = u
                # Several quantities on one axis: one colour per quantity, one line style per body;
                # one quantity: one colour per body.
                if len(bases) == 1:
                    tag = body if len(tables) > 1 else None
                    style = dict(color=f"C{i_body % 10}")
                else:
                    tag = base if len(tables) == 1 else f"{body}: {base}"
                    style = dict(color=f"C{i_base % 10}", linestyle=LINE_STYLES[i_body % len(LINE_STYLES)])
                ax.plot(t.col(tname)[rows], t.col(name)[rows], label=tag, **style)
                drawn.append(t.col(name)[rows])
        ax.set_ylabel(with_unit(label, unit))
        readable_axis(ax, "y", unit)
        if clip_peaks:
            clip_short_peaks(ax, drawn)
    axes[-1].set_xlabel(time_axis(tables, time_base))
    finish(fig, axes, path, written)


def plot_trajectory(tables, out_dir, written):
    # Side view: x forward (downrange, relative to the carriage aircraft) vs height above the release point
    # (-z, as z points down).
    fig, ax = plt.subplots(figsize=(10, 6))
    xlabel = ylabel = None
    for body, t in tables:
        x, ux = t.find("x")
        z, uz = t.find("z")
        if x is None or z is None:
            continue
        ax.plot(t.col(x), -t.col(z), label=body)
        ax.plot(t.col(x)[:1], -t.col(z)[:1], "o", color=ax.lines[-1].get_color())
        xlabel, ylabel = with_unit("x, forward of the release point", ux), with_unit(
            "height relative to the release point (−z)", uz)
    if xlabel:
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        readable_axis(ax, "x", ux)
        readable_axis(ax, "y", uz)
        ax.set_title("Trajectory, side view (G&C frame, relative to the carriage aircraft; ○ = release)")
        finish(fig, [ax], os.path.join(out_dir, "trajectory_side.png"), written)
    else:
        plt.close(fig)

    fig, ax = plt.subplots(figsize=(10, 6))
    xlabel = None
    for body, t in tables:
        x, ux = t.find("x")
        y, uy = t.find("y")
        if x is None or y is None:
            continue
        ax.plot(t.col(x), t.col(y), label=body)
        ax.plot(t.col(x)[:1], t.col(y)[:1], "o", color=ax.lines[-1].get_color())
        xlabel, ylabel = with_unit("x, forward of the release point", ux), with_unit("y, to the right", uy)
    if xlabel:
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        readable_axis(ax, "x", ux)
        readable_axis(ax, "y", uy)
        ax.invert_yaxis()  # seen from above with forward to the right, the right side is down the page
        ax.set_title("Trajectory, top view (seen from above, G&C frame, relative to the carriage aircraft; ○ = release)")
        finish(fig, [ax], os.path.join(out_dir, "trajectory_top.png"), written)
    else:
        plt.close(fig)


def plot_separation(tables, out_dir, written):
    """The first second after the start, where a store separates from its carriage: displacement, pitch,
    pitch rate, angle of attack and the normal load. Only for runs much longer than that."""
    run_end = max(t.col(t.find("time")[0])[-1] for _, t in tables if t.find("time")[0])
    if run_end < 3.0:
        return
    plot_time_series(tables, [("z, down from the release point", ["z"]), ("pitch θ", ["pitch"]),
                              ("pitch rate q", ["q"]), ("angle of attack α", ["alpha"]),
                              ("normal force Fz (body axes)", ["Fz"])],
                     "Separation: the first second (relative to the carriage aircraft)",
                     os.path.join(out_dir, "separation.png"), written, end_time=1.0)


def plot_hinges(tables, out_dir, written):
    with_hinges = [(body, t, [c for c in t.columns if c.startswith("hinge_")]) for body, t in tables]
    with_hinges = [h for h in with_hinges if h[2]]
    if not with_hinges:
        return
    fig, axes = new_figure(len(with_hinges), "Hinge angles of moving components")
    last_motion, run_end = 0.0, 0.0
    for ax, (body, t, cols) in zip(axes, with_hinges):
        tname, _ = t.find("time")
        time = t.col(tname)
        run_end = max(run_end, time[-1])
        for c in cols:
            m = re.match(r"^hinge_(.*?)(_deg)?$", c)
            a = t.col(c)
            ax.plot(time, a, label=m.group(1))
            moving = np.nonzero(np.abs(a - a[-1]) > 1e-6 * max(1.0, np.abs(a).max()))[0]
            if moving.size:
                last_motion = max(last_motion, time[min(moving[-1] + 1, len(time) - 1)])
        ax.set_ylabel(with_unit(f"{body}: hinge angle", "deg"))
        readable_axis(ax, "y", "deg")
    # Hinges that settle early in a long flight: show their motion, not a step at the left edge.
    if 0.0 < last_motion < 0.2 * run_end:
        axes[-1].set_xlim(0.0, 1.5 * last_motion)
        fig.suptitle(f"Hinge angles of moving components (first {1.5 * last_motion:.3g} s; constant after)",
                     fontsize=14)
    axes[-1].set_xlabel(time_axis(tables))
    finish(fig, axes, os.path.join(out_dir, "hinges.png"), written)


# Distinct colours (matplotlib's tab10 without grey), so no two curves of one plot look alike.
CURVE_COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown", "tab:pink",
                 "tab:olive", "tab:cyan"]
# With the colours, a dash pattern per curve: equations that converge alike overlap, and stay visible.
CURVE_DASHES = ["-", "--", "-.", ":", (0, (5, 1, 1, 1, 1, 1))]
EQUATION_LABELS = {"mass": "mass", "xmom": "x-momentum", "ymom": "y-momentum", "zmom": "z-momentum",
                   "energy": "energy"}


def convergence_curves(res):
    """(column, label) of the curves worth drawing: residuals.csv (coupling/flow_run.cpp) has each
    equation's norm twice, raw and divided by its first value, and the total normalised norm; the raw
    norms differ by orders of magnitude between equations, so the normalised ones and the total are
    drawn. Any other history: every column but the step and time counters."""
    normalised = [c for c in res.columns if re.match(r"^l2_(.+)_norm$", c)]
    if normalised:
        curves = [(c, EQUATION_LABELS.get(c[3:-5], c[3:-5])) for c in normalised]
        if res.has("l2_norm"):
            curves.append(("l2_norm", "all equations"))
        return curves
    skip = {"step", "iteration", "time_step", "time_s", "time", "newton", "subiteration", "inner"}
    return [(c, c) for c in res.columns if c not in skip]


def plot_convergence(res, out_dir, written):
    xname = next((c for c in ("step", "iteration", "time_step") if res.has(c)), None)
    curves = convergence_curves(res)
    if xname is None or not curves or len(res) == 0:
        return False
    fig, ax = plt.subplots(figsize=(10, 6))
    x = res.col(xname)
    for n, (c, label) in enumerate(curves):
        y = res.col(c)
        ok = y > 0  # a log axis shows positive norms only
        if not np.any(ok):
            continue
        if c == "l2_norm":  # the one that decides a residual target: black and thick
            ax.semilogy(x[ok], y[ok], color="black", linewidth=2.2, label=label)
        else:
            ax.semilogy(x[ok], y[ok], color=CURVE_COLOURS[n % len(CURVE_COLOURS)],
                        linestyle=CURVE_DASHES[n % len(CURVE_DASHES)], linewidth=1.4,
                        label=label)
    ax.set_xlabel(xname)
    normalised = any(c.endswith("_norm") for c, _ in curves)
    ax.set_ylabel("residual L2 norm / first step's" if normalised else "residual L2 norm")
    ax.set_title("Convergence: residual norm of each equation, normalised by its first value"
                 if normalised else "Convergence: residual norms")
    finish(fig, [ax], os.path.join(out_dir, "convergence.png"), written)
    return True


# ---- Free flight (a results folder with motion_<body>.csv: coupling/free_flight.hpp) -------------------

# Printable units to SI: the motion history is SI or imperial (TelemetryUnits), like the telemetry.
TO_SI = {"m": 1.0, "ft": 0.3048, "m/s": 1.0, "ft/s": 0.3048, "N": 1.0, "lbf": 4.4482216152605,
         "N·m": 1.0, "ft·lbf": 1.3558179483314004, "Pa": 1.0, "lbf/ft²": 47.880258980335840, "deg": 1.0,
         "deg/s": 1.0, "s": 1.0, "": 1.0}


def motion_body_name(path):
    return re.sub(r"^motion_(.*)\.csv$", r"\1", os.path.basename(path))


def read_motion_tables(run_dir):
    """[(body, Table)] of every motion_<body>.csv with rows, sorted by body."""
    tables = []
    for f in sorted(f for f in os.listdir(run_dir) if re.match(r"^motion_.+\.csv$", f)):
        t = Table(os.path.join(run_dir, f))
        if len(t) == 0:
            print(f"freeflight plot: {f} has no rows yet; skipped", file=sys.stderr)
            continue
        tables.append((motion_body_name(f), t))
    return tables


def flight_rows(t):
    """The rows of the flight: from the last row at flight time <= 0 (the end of the captive phase, whose
    rows all stand at flight time 0 (coupling/free_flight_run.cpp): the state at release) on, each later
    than the one before (a row repeated by a restart's overlap dropped)."""
    name, _ = t.find("flight_time")
    if name is None or len(t) == 0:
        return t
    started = np.nonzero(t.col(name) <= 0.0)[0]
    t = t.subset(slice(started[-1] if started.size else 0, None))
    time = t.col(name)
    return t.subset(np.concatenate([[True], time[1:] > np.maximum.accumulate(time)[:-1]]))


def plot_free_flight(motion, out_dir, written):
    """The motion history pages: the CFD frame's view of the flight (thesis Tables 10 and 13)."""
    tables = [(body, flight_rows(t)) for body, t in motion]
    series = dict(time_base="flight_time")
    plot_time_series(tables, [("CG x", ["x"]), ("CG y (up)", ["y"]), ("CG z", ["z"]), ("altitude", ["altitude"])],
                     "Trajectory: CG in the CFD inertial frame I, and altitude",
                     os.path.join(out_dir, "cfd_trajectory.png"), written, **series)
    plot_time_series(tables, [("CG velocity", ["vx", "vy", "vz"])], "CG velocity in the CFD inertial frame I",
                     os.path.join(out_dir, "cfd_velocity.png"), written, **series)
    plot_time_series(tables, [("roll φ", ["phi"]), ("pitch θ", ["theta"]), ("yaw ψ", ["psi"])],
                     "Attitude about the CFD axes (φ about x, θ about z, ψ about y)",
                     os.path.join(out_dir, "cfd_attitude.png"), written, **series)
    plot_time_series(tables, [("p (body x)", ["p"]), ("q (body y)", ["q"]), ("r (body z)", ["r"])],
                     "Angular rates, CFD body axes", os.path.join(out_dir, "cfd_rates.png"), written, **series)
    plot_time_series(tables, [("force", ["Fx", "Fy", "Fz"]), ("moment about the CG", ["Mx", "My", "Mz"])],
                     "Flow loads, CFD inertial axes (no gravity, no ejectors)",
                     os.path.join(out_dir, "cfd_loads.png"), written, **series)
    plot_fins(tables, out_dir, written)
    plot_mach_history(tables, out_dir, written)


def hinge_names(t):
    return [m.group(1) for c in t.columns for m in [re.match(r"^hinge_(.+)_deg$", c)] if m]


def plot_fins(tables, out_dir, written):
    """Per body with hinged components: hinge angles, rates and the flow's moments about the hinges."""
    rows = []
    for body, t in tables:
        names = hinge_names(t)
        if not names:
            continue
        rows.append((f"{body}: hinge angle", body, t, [f"hinge_{n}" for n in names]))
        if any(t.find(f"hinge_{n}_rate")[0] for n in names):
            rows.append((f"{body}: hinge rate", body, t, [f"hinge_{n}_rate" for n in names]))
        if any(t.find(f"hinge_{n}_moment")[0] for n in names):
            rows.append((f"{body}: hinge moment", body, t, [f"hinge_{n}_moment" for n in names]))
    if not rows:
        return
    fig, axes = new_figure(len(rows), "Fins: hinge angles, rates and the flow's moments about the hinges")
    for ax, (label, body, t, bases) in zip(axes, rows):
        tname, _ = t.find("flight_time")
        unit = ""
        for i, base in enumerate(bases):
            # `hinge_<name>` finds hinge_<name>_deg, not the rate or moment columns: exact names first.
            name, unit = (base + "_deg", "deg") if t.has(base + "_deg") else t.find(base)
            if name is None:
                continue
            fin = re.sub(r"^hinge_(.*?)(_rate|_moment)?$", r"\1", base)
            ax.plot(t.col(tname), t.col(name), color=f"C{i % 10}", label=fin)
        ax.set_ylabel(with_unit(label, unit))
        readable_axis(ax, "y", unit)
    axes[-1].set_xlabel(time_axis(tables, "flight_time"))
    finish(fig, axes, os.path.join(out_dir, "fins.png"), written)


def supersonic_time(time, mach):
    """The first time the Mach number reaches 1 (linear between rows), or None."""
    above = np.nonzero(mach >= 1.0)[0]
    if above.size == 0:
        return None
    i = above[0]
    if i == 0 or mach[i] == mach[i - 1]:
        return time[i]
    return time[i - 1] + (1.0 - mach[i - 1]) * (time[i] - time[i - 1]) / (mach[i] - mach[i - 1])


def plot_mach_history(tables, out_dir, written):
    drawn = [(body, t) for body, t in tables if t.has("mach")]
    if not drawn:
        return
    fig, ax = plt.subplots(figsize=(10, 5))
    notes = []
    for i, (body, t) in enumerate(drawn):
        time = t.col(t.find("flight_time")[0])
        mach = t.col("mach")
        ax.plot(time, mach, color=f"C{i % 10}", label=body)
        crossing = supersonic_time(time, mach)
        if crossing is not None:
            ax.axvline(crossing, color=f"C{i % 10}", linestyle=":")
            notes.append(f"{body} supersonic at {crossing:.4g} s")
    lo, hi = ax.get_ylim()
    if lo < 1.0 < hi:
        ax.axhline(1.0, color="0.5", linewidth=0.8, linestyle="--")
    ax.set_xlabel(time_axis(drawn, "flight_time"))
    ax.set_ylabel("Mach number (relative to the air)")
    readable_axis(ax, "y", "")
    title = "Mach history"
    if notes:
        title += ": " + "; ".join(notes)
    ax.set_title(title)
    finish(fig, [ax], os.path.join(out_dir, "mach_history.png"), written, legend=len(drawn) > 1)


def flow_scales(run_dir, telemetry):
    """(L_ref in m, a_inf in m/s): the flow's units of length (x* = x / L_ref: the snapshots' points) and
    speed (u* = u / a_inf), each None when not found. From the run log's `scales:` line, else from the
    histories: a_inf from the first telemetry row (|u, v, w| / mach at release, where the atmosphere is the
    deck's) and L_ref = a_inf * (L_ref / a_inf), the time unit from a loads history's time and time_s."""
    log = os.path.join(run_dir, "run.log")
    if os.path.isfile(log):
        with open(log, errors="replace") as f:
            m = re.search(r"scales:.*?a_inf ([-+0-9.eE]+) m/s.*?L_ref ([-+0-9.eE]+) m\b", f.read())
        if m:
            return float(m.group(2)), float(m.group(1))
    time_unit = a_inf = None
    for f in sorted(os.listdir(run_dir)):
        if re.match(r"^loads_.+\.csv$", f):
            t = Table(os.path.join(run_dir, f))
            if t.has("time") and t.has("time_s") and len(t):
                ok = t.col("time") > 0
                if np.any(ok):
                    time_unit = float(t.col("time_s")[ok][-1] / t.col("time")[ok][-1])
                    break
    for _, t in telemetry:
        names = [t.find(b) for b in ("u", "v", "w")]
        if not t.has("mach") or any(n is None for n, _ in names):
            continue
        ok = np.nonzero(t.col("mach") > 0)[0]
        if ok.size:
            speed = np.sqrt(sum(t.col(n)[ok[0]] ** 2 for n, _ in names)) * TO_SI.get(names[0][1], 1.0)
            a_inf = float(speed / t.col("mach")[ok[0]])
            break
    return (a_inf * time_unit if a_inf and time_unit else None), a_inf


def reference_length(run_dir, motion, telemetry):
    """L_ref in metres (flow_scales), or None."""
    return flow_scales(run_dir, telemetry)[0]


class CutPlace:
    """Where a snapshot's store is: its motion row (the step's, else the nearest), the CG in frame C in
    flow units, x / L_ref, as the snapshot's points (None without L_ref), the CG's velocity in I in units
    of a_inf, as the snapshot's velocities (None without a_inf), and the flight time."""

    def __init__(self, t, step, l_ref, a_inf=None):
        steps = t.col("step")
        self.row = int(np.argmin(np.abs(steps - step)))
        self.flight_time = t.col(t.find("flight_time")[0])[self.row]
        self.cg = self.v_cg = None
        speeds = [t.find(b) for b in ("vx", "vy", "vz")]
        if a_inf and all(n for n, _ in speeds):
            self.v_cg = [t.col(n)[self.row] * TO_SI.get(u, 1.0) / a_inf for n, u in speeds]
        if l_ref:
            cg = []
            for axis, frame in (("x", "XC"), ("y", "YC"), ("z", "ZC")):
                name, unit = t.find(axis)
                origin, _ = t.find(frame)
                if name is None:
                    return
                offset = t.col(origin)[self.row] if origin else 0.0
                cg.append((t.col(name)[self.row] - offset) * TO_SI.get(unit, 1.0) / l_ref)
            self.cg = cg


CUT_FIELDS = [("mach_relative", "Mach relative to frame C"), ("mach", "Mach (inertial)")]


def plot_mach_cut(vtm, step, place, body, path, written):
    """The Mach number on the plane z = z_CG (frame C) through the store's axis, cell by cell; blanked cells
    (iblank 0) left out, the bodies' sections (from the wall surface .vtp beside the snapshot) grey. Two
    views when there are several blocks: the whole cut and the store's grids."""
    import matplotlib.collections as mcoll  # noqa: E402  (only the cut pictures need it)
    import matplotlib.colors as mcolors  # noqa: E402
    import matplotlib.ticker as mticker  # noqa: E402
    import freeflight_snapshot as snap  # noqa: E402  (beside this script)

    blocks = snap.read_vtm(vtm)
    field, label = next(((f, l) for f, l in CUT_FIELDS if blocks and f in blocks[0].fields), (None, None))
    if place.v_cg is not None and all("velocity" in b.fields and "mach" in b.fields for b in blocks):
        # Relative to the store: in the translating mode frame C is I, and its relative Mach the inertial.
        for b in blocks:
            b.fields["mach_store"] = snap.mach_relative_to(b, place.v_cg)
        field, label = "mach_store", f"Mach relative to {body} (|V − v_CG| / a)"
    if field is None:
        print(f"freeflight plot: {os.path.basename(vtm)} has no Mach field; no cut drawn", file=sys.stderr)
        return
    z0 = place.cg[2] if place.cg else 0.0
    cuts = []
    for b in blocks:
        polys, values = snap.cut_block(b, z0, field)
        if len(values):
            cuts.append((float(np.median(snap.polygon_areas(polys))), b.name, polys, values))
    if not cuts:
        print(f"freeflight plot: the plane z = {z0:.6g} misses every block of {os.path.basename(vtm)}",
              file=sys.stderr)
        return
    # Coarse blocks first, so that the finer store grids are drawn over them.
    cuts.sort(key=lambda c: -c[0])
    # The bodies' sections, from the wall surface written with the snapshot, drawn over the cells: a
    # coarse background cell overlapped but not blanked by the store grids (its centre outside the body)
    # would otherwise show through the body.
    surface = snap.surface_file(vtm)
    outlines = snap.cut_surface(*snap.read_vtp(surface), z0) if surface and os.path.isfile(surface) else []
    allv = np.concatenate([c[3] for c in cuts])
    lo, hi = float(np.nanmin(allv)), float(np.nanmax(allv))
    if hi - lo < 1e-6:
        lo, hi = lo - 0.05, hi + 0.05
    levels = mticker.MaxNLocator(nbins=20).tick_values(lo, hi)
    cmap = plt.get_cmap("turbo")
    norm = mcolors.BoundaryNorm(levels, cmap.N)
    views = [("whole cut", None)]
    if len(cuts) > 1:
        # The store's grids: the finest blocks (median cut cell within 10 times the finest block's), never
        # the coarsest (the background); the interface grids between are left outside the window.
        finest = min(c[0] for c in cuts)
        near = [c for c in cuts[1:] if c[0] <= 10.0 * finest and len(c[3])] or cuts[1:]
        pts = np.concatenate([c[2].reshape(-1, 2) for c in near])
        lo_xy, hi_xy = pts.min(axis=0), pts.max(axis=0)
        pad = 0.25 * (hi_xy - lo_xy).max()
        views.append(("near the store", (lo_xy - pad, hi_xy + pad)))
    fig, axes = plt.subplots(len(views), 1, figsize=(10, 5.2 * len(views)), squeeze=False)
    for ax, (name, window) in zip(axes[:, 0], views):
        for _, _, polys, values in cuts:
            pc = mcoll.PolyCollection(polys, array=values, cmap=cmap, norm=norm, edgecolors="none",
                                      antialiased=False)
            ax.add_collection(pc)
        for closed, xy in outlines:
            if closed:
                ax.fill(xy[:, 0], xy[:, 1], facecolor="0.8", edgecolor="black", linewidth=0.8, zorder=5)
            else:
                ax.plot(xy[:, 0], xy[:, 1], color="black", linewidth=0.8, zorder=5)
        ax.autoscale_view()
        if window is not None:
            ax.set_xlim(window[0][0], window[1][0])
            ax.set_ylim(window[0][1], window[1][1])
        if place.cg:
            ax.plot(place.cg[0], place.cg[1], "k+", markersize=12, mew=1.5, label=f"{body} CG", zorder=6)
            ax.legend(loc="upper right", fontsize=9)
        ax.set_aspect("equal", adjustable="box")
        ax.set_xlabel("x / L_ref (frame C)")
        ax.set_ylabel("y / L_ref (frame C)")
        ax.set_title(name, fontsize=10)
        fig.colorbar(pc, ax=ax, label=label, shrink=0.85)
    plane = (f"z = {z0:.5g} (flow units x / L_ref, frame C) through {body}'s CG" if place.cg
             else "z = 0 (flow units; the reference length was not found, so not the CG's plane)")
    bodies = "; bodies grey" if outlines else ""
    fig.suptitle(f"{label} on the plane {plane}\nstep {step}, flight time {place.flight_time:.4g} s; "
                 f"holes (iblank 0) left out{bodies}", fontsize=12)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    written.append(path)


def plot_mach_cuts(run_dir, motion, telemetry, at_times, out_dir, written):
    """Mach cuts of the last snapshot and of the snapshot nearest each of `at_times` (flight time, s), one
    per store through its own CG: mach_cut_<step>.png, or mach_cut_<step>_<body>.png when there are
    several stores."""
    import freeflight_snapshot as snap  # noqa: E402  (beside this script)

    shots = snap.snapshots(run_dir)
    if not shots:
        if at_times:
            print(f"freeflight plot: {run_dir} holds no field snapshots (<stem>_<step>.vtm); no Mach cut",
                  file=sys.stderr)
        return
    # The stores: the main bodies (a component's flow body would be named <body>.<component>).
    stores = [(b, t) for b, t in motion if "." not in b and t.has("step")]
    l_ref, a_inf = flow_scales(run_dir, telemetry)
    for body, t in stores:
        places = {step: CutPlace(t, step, l_ref, a_inf) for step in shots}
        chosen = [max(shots)]
        for when in at_times:
            chosen.append(min(shots, key=lambda s: abs(places[s].flight_time - when)))
        for step in sorted(set(chosen)):
            name = f"mach_cut_{step:06d}.png" if len(stores) == 1 else f"mach_cut_{step:06d}_{body}.png"
            plot_mach_cut(shots[step], step, places[step], body, os.path.join(out_dir, name), written)


def main(argv):
    parser = argparse.ArgumentParser(description="Plot a freeflight run's telemetry and convergence.")
    parser.add_argument("run_dir", help="the run's results folder (holds telemetry_*.csv)")
    parser.add_argument("--at", default="", help="free flight: comma-separated flight times (s) of Mach cut "
                        "pictures besides the last snapshot's (the nearest snapshot each)")
    parser.add_argument("--quiet", action="store_true", help="print nothing on success")
    args = parser.parse_args(argv)
    try:
        at_times = [float(v) for v in args.at.split(",") if v.strip()]
    except ValueError:
        print(f"freeflight plot: --at {args.at}: expected flight times in s, comma-separated", file=sys.stderr)
        return EXIT_BAD_INPUT

    run_dir = args.run_dir
    if not os.path.isdir(run_dir):
        print(f"freeflight plot: {run_dir}: no such folder", file=sys.stderr)
        return EXIT_BAD_INPUT
    files = sorted(f for f in os.listdir(run_dir) if re.match(r"^telemetry_.+\.csv$", f))
    tables = []
    for f in files:
        t = Table(os.path.join(run_dir, f))
        if len(t) == 0:
            print(f"freeflight plot: {f} has no rows yet; skipped", file=sys.stderr)
            continue
        tables.append((body_name(f), t))
    residuals_path = os.path.join(run_dir, "residuals.csv")
    residuals = Table(residuals_path) if os.path.isfile(residuals_path) else None
    motion = read_motion_tables(run_dir)  # a free flight's

    if not tables and not motion and (residuals is None or len(residuals) == 0):
        print(f"freeflight plot: {run_dir} holds no telemetry (telemetry_<body>.csv), no motion history "
              "(motion_<body>.csv) and no residuals.csv; nothing to plot (is it the output folder of a "
              "`freeflight run`?)", file=sys.stderr)
        return EXIT_BAD_INPUT

    out_dir = os.path.join(run_dir, "plots")
    os.makedirs(out_dir, exist_ok=True)
    written = []
    if tables:
        plot_trajectory(tables, out_dir, written)
        plot_time_series(tables, [("yaw ψ", ["yaw"]), ("pitch θ", ["pitch"]), ("roll φ (unwrapped)", ["roll"])],
                         "Attitude: 3-2-1 Euler angles relative to the G&C frame", os.path.join(out_dir,
                                                                                                "attitude.png"),
                         written)
        plot_time_series(tables, [("roll rate p", ["p"]), ("pitch rate q", ["q"]), ("yaw rate r", ["r"])],
                         "Body angular rates (G&C body axes)", os.path.join(out_dir, "rates.png"), written)
        plot_time_series(tables, [("Mach number", ["mach"]), ("altitude", ["altitude"]),
                                  ("dynamic pressure", ["qbar"]), ("angle", ["alpha", "beta"])],
                         "Flight conditions", os.path.join(out_dir, "flight_conditions.png"), written)
        plot_time_series(tables, [("force coefficient", ["CX", "CY", "CZ"]),
                                  ("moment coefficient", ["Cl", "Cm", "Cn"])],
                         "Load coefficients, body axes (C = F/(q S), C_M = M/(q S L); ejectors included)",
                         os.path.join(out_dir, "coefficients.png"), written, clip_peaks=True)
        plot_time_series(tables, [("force", ["Fx", "Fy", "Fz"]), ("moment about the CG", ["Mx", "My", "Mz"])],
                         "External loads without gravity (aerodynamics and ejectors), body axes",
                         os.path.join(out_dir, "loads.png"), written, clip_peaks=True)
        plot_separation(tables, out_dir, written)
        plot_hinges(tables, out_dir, written)
    elif not motion:
        print(f"freeflight plot: no telemetry_<body>.csv in {run_dir}; plotting convergence only",
              file=sys.stderr)
    if motion:
        plot_free_flight(motion, out_dir, written)
        plot_mach_cuts(run_dir, motion, tables, at_times, out_dir, written)
    if residuals is not None:
        plot_convergence(residuals, out_dir, written)

    if not args.quiet:
        for w in written:
            print(f"wrote {w}")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except KeyboardInterrupt:
        sys.exit(1)
