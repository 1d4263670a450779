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


def time_axis(tables):
    for _, t in tables:
        name, unit = t.find("time")
        if name:
            return with_unit("time", unit)
    return "time [s]"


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


def plot_time_series(tables, quantities, title, path, written, clip_peaks=False, end_time=None):
    """One subplot per (label, [column bases]) entry; each base drawn for each body. clip_peaks: see
    clip_short_peaks; end_time: draw only rows up to that time."""
    present = [(label, bases) for label, bases in quantities
               if any(t.find(b)[0] for _, t in tables for b in bases)]
    if not present:
        return
    fig, axes = new_figure(len(present), title)
    for ax, (label, bases) in zip(axes, present):
        unit = ""
        drawn = []
        for i_body, (body, t) in enumerate(tables):
            tname, _ = t.find("time")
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
    axes[-1].set_xlabel(time_axis(tables))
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


def main(argv):
    parser = argparse.ArgumentParser(description="Plot a freeflight run's telemetry and convergence.")
    parser.add_argument("run_dir", help="the run's results folder (holds telemetry_*.csv)")
    parser.add_argument("--quiet", action="store_true", help="print nothing on success")
    args = parser.parse_args(argv)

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

    if not tables and (residuals is None or len(residuals) == 0):
        print(f"freeflight plot: {run_dir} holds no telemetry (telemetry_<body>.csv) and no residuals.csv; "
              "nothing to plot (is it the output folder of a `freeflight run`?)", file=sys.stderr)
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
    else:
        print(f"freeflight plot: no telemetry_<body>.csv in {run_dir}; plotting convergence only",
              file=sys.stderr)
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
