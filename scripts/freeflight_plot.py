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
    hinges.png             hinge angles of moving components (when a body has any)
    convergence.png        residual norms vs step (when residuals.csv is present)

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


def plot_time_series(tables, quantities, title, path, written):
    """One subplot per (label, [column bases]) entry; each base drawn for each body."""
    present = [(label, bases) for label, bases in quantities
               if any(t.find(b)[0] for _, t in tables for b in bases)]
    if not present:
        return
    fig, axes = new_figure(len(present), title)
    for ax, (label, bases) in zip(axes, present):
        unit = ""
        for i_body, (body, t) in enumerate(tables):
            tname, _ = t.find("time")
            if tname is None:
                continue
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
                ax.plot(t.col(tname), t.col(name), label=tag, **style)
        ax.set_ylabel(with_unit(label, unit))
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
        ax.invert_yaxis()  # seen from above with forward to the right, the right side is down the page
        ax.set_title("Trajectory, top view (seen from above, G&C frame, relative to the carriage aircraft; ○ = release)")
        finish(fig, [ax], os.path.join(out_dir, "trajectory_top.png"), written)
    else:
        plt.close(fig)


def plot_hinges(tables, out_dir, written):
    with_hinges = [(body, t, [c for c in t.columns if c.startswith("hinge_")]) for body, t in tables]
    with_hinges = [h for h in with_hinges if h[2]]
    if not with_hinges:
        return
    fig, axes = new_figure(len(with_hinges), "Hinge angles of moving components")
    for ax, (body, t, cols) in zip(axes, with_hinges):
        tname, _ = t.find("time")
        for c in cols:
            m = re.match(r"^hinge_(.*?)(_deg)?$", c)
            ax.plot(t.col(tname), t.col(c), label=m.group(1))
        ax.set_ylabel(with_unit(f"{body}: hinge angle", "deg"))
    axes[-1].set_xlabel(time_axis(tables))
    finish(fig, axes, os.path.join(out_dir, "hinges.png"), written)


def plot_convergence(res, out_dir, written):
    xname = next((c for c in ("step", "iteration", "time_step") if res.has(c)), None)
    skip = {"step", "iteration", "time_step", "time_s", "time", "newton", "subiteration", "inner"}
    cols = [c for c in res.columns if c not in skip]
    if xname is None or not cols or len(res) == 0:
        return False
    fig, ax = plt.subplots(figsize=(10, 6))
    x = res.col(xname)
    for c in cols:
        y = res.col(c)
        ok = y > 0  # a log axis shows positive norms only
        if np.any(ok):
            ax.semilogy(x[ok], y[ok], label=c)
    ax.set_xlabel(xname)
    ax.set_ylabel("residual L2 norm")
    ax.set_title("Convergence: residual norms per equation")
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
                         "Aerodynamic coefficients, body axes (C = F/(q S), C_M = M/(q S L))",
                         os.path.join(out_dir, "coefficients.png"), written)
        plot_time_series(tables, [("force", ["Fx", "Fy", "Fz"]), ("moment about the CG", ["Mx", "My", "Mz"])],
                         "External loads without gravity, body axes", os.path.join(out_dir, "loads.png"), written)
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
