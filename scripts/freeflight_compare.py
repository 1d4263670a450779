#!/usr/bin/python3
"""Compares two free-flight runs: `freeflight compare RUN_A RUN_B` calls this script.

    /usr/bin/python3 scripts/freeflight_compare.py RUN_A RUN_B --output DIR [--quiet]

For every body with a motion_<body>.csv in both folders (coupling/free_flight.hpp: the motion in the CFD
frame, SI or imperial), B is interpolated linearly onto A's flight times over the time both cover, from
release (A's last row before its first free one (phase 2): the end of the captive phase, at flight time 0)
to the last common time, and each quantity tabulated as the thesis's Tables 9-14 do:

    CG displacement x, y, z (from the release CG) and its magnitude; velocity vx, vy, vz; attitude phi,
    theta, psi (unwrapped); rates p, q, r; every hinge angle the two runs share

with A and B at the final common time, their difference B - A, that difference in percent of A's change
since release |A(t_end) - A(t_release)| (velocities and rates: of the largest |A| over the run, their
change being no measure of their size), the largest |B - A| over the run, when it occurred and its
percentage. Values are in A's units (B converted when its units differ). Writes into DIR:

    compare_<body>.csv     one row per quantity (columns in docs/output-files.md)
    compare_<body>.md      the same as a Markdown table, with the runs and the time span
    compare_<body>_displacement.png, _velocity.png, _attitude.png, _rates.png, _hinges.png
                           A and B overlaid (left) and B - A (right), against flight time

and prints each table. Exit status: 0; 2 when a folder is not a free-flight results folder, when the two
share no body, or no body has a flight time in common; 1 on any other failure.
"""

import argparse
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import freeflight_plot as ffp  # noqa: E402  (the CSV table, units and figure helpers)
import matplotlib.pyplot as plt  # noqa: E402  (the backend chosen by freeflight_plot)
import numpy as np  # noqa: E402

EXIT_BAD_INPUT = 2

# (group, key, label, column base, how its percentage is measured). "change": of A's change since release;
# "peak": of the largest |A| over the run.
QUANTITIES = [
    ("displacement", "dx", "CG displacement x", "x", "change"),
    ("displacement", "dy", "CG displacement y", "y", "change"),
    ("displacement", "dz", "CG displacement z", "z", "change"),
    ("displacement", "d", "CG displacement magnitude", None, "change"),
    ("velocity", "vx", "velocity vx", "vx", "peak"),
    ("velocity", "vy", "velocity vy", "vy", "peak"),
    ("velocity", "vz", "velocity vz", "vz", "peak"),
    ("attitude", "phi", "roll phi", "phi", "change"),
    ("attitude", "theta", "pitch theta", "theta", "change"),
    ("attitude", "psi", "yaw psi", "psi", "change"),
    ("rates", "p", "rate p", "p", "peak"),
    ("rates", "q", "rate q", "q", "peak"),
    ("rates", "r", "rate r", "r", "peak"),
]
# Angles that may wrap at +-180 deg in the file: unwrapped before they are interpolated or differenced.
WRAPPING = {"phi", "psi"}
CSV_COLUMNS = ["quantity", "unit", "A_end", "B_end", "difference", "percent", "percent_of", "max_abs_difference",
               "max_difference_time_s", "max_percent"]


class Run:
    """A free-flight results folder: {body: Table} of its motion histories."""

    def __init__(self, path):
        self.path = path
        self.name = os.path.basename(os.path.normpath(os.path.abspath(path)))
        self.bodies = {}
        if os.path.isdir(path):
            for body, t in ffp.read_motion_tables(path):
                self.bodies[body] = t


class Series:
    """One quantity of one run over the run's rows: time, values in SI (deg for angles), the unit label."""

    def __init__(self, t, base):
        self.name, self.unit = t.find(base)
        self.ok = self.name is not None
        if self.ok:
            self.values = t.col(self.name) * ffp.TO_SI.get(self.unit, 1.0)
            if base in WRAPPING:
                self.values = np.unwrap(self.values, period=360.0)


def release_row(t):
    """The release in a run's flight rows (freeflight_plot.flight_rows): the row before its first free one
    (phase 2), the last at the carriage pose, else its first row."""
    if t.has("phase"):
        free = np.nonzero(t.col("phase") == 2)[0]
        if free.size:
            return max(int(free[0]) - 1, 0)
    return 0


class Row:
    def __init__(self, label, unit, a, b, kind, time):
        self.label, self.unit, self.kind = label, unit, kind
        self.time, self.a, self.b = time, a, b
        diff = b - a
        self.a_end, self.b_end, self.diff_end = a[-1], b[-1], diff[-1]
        basis = abs(a[-1] - a[0]) if kind == "change" else float(np.max(np.abs(a)))
        self.basis = basis
        self.percent = 100.0 * abs(diff[-1]) / basis if basis > 0 else math.nan
        i = int(np.argmax(np.abs(diff)))
        self.max_diff, self.max_time = abs(diff[i]), time[i]
        self.max_percent = 100.0 * self.max_diff / basis if basis > 0 else math.nan


def compare_body(body, ta, tb):
    """The rows of one body (None when the runs have no flight time in common) and the time span."""
    time_a = ta.col(ta.find("flight_time")[0])
    time_b = tb.col(tb.find("flight_time")[0])
    start = release_row(ta)
    t0, t1 = time_a[start], min(time_a[-1], time_b[-1])
    keep = np.arange(len(time_a)) >= start
    keep &= (time_a <= t1) & (time_a >= time_b[0])
    if np.count_nonzero(keep) == 0 or t1 < t0:
        return None, (t0, t1)
    time = time_a[keep]
    rows, series = [], {}
    for group, key, label, base, kind in QUANTITIES:
        if base is None:
            continue
        sa, sb = Series(ta, base), Series(tb, base)
        if not (sa.ok and sb.ok):
            continue
        to_a = ffp.TO_SI.get(sa.unit, 1.0)  # values are shown in A's units
        a = sa.values[keep] / to_a
        b = np.interp(time, time_b, sb.values) / to_a
        series[key] = (group, label, sa.unit, a, b, kind)
    for key in ("dx", "dy", "dz"):  # displacements from each run's CG at A's release time
        if key in series:
            group, label, unit, a, b, kind = series[key]
            series[key] = (group, label, unit, a - a[0], b - b[0], kind)
    if all(k in series for k in ("dx", "dy", "dz")):
        unit = series["dx"][2]
        mag = [np.sqrt(sum(series[k][i] ** 2 for k in ("dx", "dy", "dz"))) for i in (3, 4)]
        series["d"] = ("displacement", "CG displacement magnitude", unit, mag[0], mag[1], "change")
    for group, key, label, base, kind in QUANTITIES:
        if key in series:
            _, label, unit, a, b, kind = series[key]
            rows.append((group, Row(label, unit, a, b, kind, time)))
    hinges_a = set(ffp.hinge_names(ta))
    for name in [n for n in ffp.hinge_names(tb) if n in hinges_a]:
        column = f"hinge_{name}_deg"
        a = ta.col(column)[keep]
        b = np.interp(time, time_b, tb.col(column))
        rows.append(("hinges", Row(f"hinge {name}", "deg", a, b, "change", time)))
    return rows, (time[0], time[-1])


def number(v, digits=6):
    return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.{digits}g}"


def percent(v):
    """Three decimals, and three significant digits below 0.1 % (the differences pinned vs translating
    are meant to be that small)."""
    if math.isnan(v):
        return "-"
    return f"{v:.3f} %" if v >= 0.1 else f"{v:.3g} %"


def table_lines(rows):
    """The table as aligned text lines."""
    head = ["quantity", "unit", "A", "B", "B - A", "% of A", "max |B - A|", "at t [s]", "max %"]
    body = [[r.label, r.unit, number(r.a_end), number(r.b_end), number(r.diff_end), percent(r.percent),
             number(r.max_diff), number(r.max_time, 4), percent(r.max_percent)] for _, r in rows]
    widths = [max(len(c[i]) for c in [head] + body) for i in range(len(head))]
    line = lambda cells: "  ".join(c.ljust(w) if i < 2 else c.rjust(w)  # noqa: E731
                                   for i, (c, w) in enumerate(zip(cells, widths)))
    return [line(head), "  ".join("-" * w for w in widths)] + [line(c) for c in body], head, body


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(CSV_COLUMNS)
        for _, r in rows:
            w.writerow([r.label, r.unit] + [f"{v:.17g}" for v in (r.a_end, r.b_end, r.diff_end, r.percent)]
                       + ["change since release" if r.kind == "change" else "max |A|"]
                       + [f"{v:.17g}" for v in (r.max_diff, r.max_time, r.max_percent)])


def write_markdown(path, body, run_a, run_b, span, rows):
    _, head, cells = table_lines(rows)
    with open(path, "w") as f:
        f.write(f"# {body}: {run_b.name} (B) against {run_a.name} (A)\n\n")
        f.write(f"- A: `{run_a.path}`\n- B: `{run_b.path}`, interpolated linearly onto A's flight times\n")
        f.write(f"- flight time {span[0]:.6g} s (release) to {span[1]:.6g} s (the last common time)\n")
        f.write("- % of A: |B - A| at the end in percent of A's change since release (velocities and rates: "
                "of the largest |A|); max: the largest |B - A| over the run, and when\n\n")
        f.write("| " + " | ".join(h.replace("|", "\\|") for h in head) + " |\n")  # `|B - A|` in a cell
        f.write("|" + "|".join("---" if i < 2 else "---:" for i in range(len(head))) + "|\n")
        for c in cells:
            f.write("| " + " | ".join(c) + " |\n")


def plot_group(path, title, rows, label_a, label_b, written):
    fig, axes = plt.subplots(len(rows), 2, figsize=(12, max(4.0, 2.4 * len(rows) + 1.0)), sharex=True,
                             squeeze=False)
    fig.suptitle(title, fontsize=13)
    for (ax, dax), r in zip(axes, rows):
        ax.plot(r.time, r.a, color="C0", label=label_a)
        ax.plot(r.time, r.b, color="C1", linestyle="--", label=label_b)
        ax.set_ylabel(ffp.with_unit(r.label, r.unit))
        ffp.readable_axis(ax, "y", r.unit)
        ax.legend(loc="best", fontsize=8)
        dax.plot(r.time, r.b - r.a, color="C3")
        dax.set_ylabel(ffp.with_unit("B − A", r.unit))
        dax.axhline(0.0, color="0.5", linewidth=0.8)
        for a in (ax, dax):
            a.grid(True, alpha=0.4)
    axes[-1][0].set_xlabel("flight time [s]")
    axes[-1][1].set_xlabel("flight time [s]")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    written.append(path)


GROUP_TITLES = {"displacement": "CG displacement from release (CFD frame I)",
                "velocity": "CG velocity (CFD frame I)", "attitude": "Attitude about the CFD axes (unwrapped)",
                "rates": "Angular rates (CFD body axes)", "hinges": "Hinge angles"}


def main(argv):
    parser = argparse.ArgumentParser(description="Compare two free-flight runs (B interpolated onto A's times).")
    parser.add_argument("run_a", help="the reference free-flight results folder")
    parser.add_argument("run_b", help="the results folder compared with it")
    parser.add_argument("--output", required=True, help="the folder the tables and plots go into")
    parser.add_argument("--quiet", action="store_true", help="print nothing on success")
    args = parser.parse_args(argv)

    runs = [Run(args.run_a), Run(args.run_b)]
    for run in runs:
        if not os.path.isdir(run.path):
            print(f"freeflight compare: {run.path}: no such results folder", file=sys.stderr)
            return EXIT_BAD_INPUT
        if not run.bodies:
            print(f"freeflight compare: {run.path}: not a free-flight results folder (no motion_<body>.csv "
                  "with rows)", file=sys.stderr)
            return EXIT_BAD_INPUT
    run_a, run_b = runs
    shared = [b for b in sorted(run_a.bodies) if b in run_b.bodies]
    if not shared:
        print(f"freeflight compare: {run_a.path} and {run_b.path} share no body ({', '.join(sorted(run_a.bodies))}"
              f"; {', '.join(sorted(run_b.bodies))})", file=sys.stderr)
        return EXIT_BAD_INPUT

    results = []
    for body in shared:
        rows, span = compare_body(body, ffp.flight_rows(run_a.bodies[body]), ffp.flight_rows(run_b.bodies[body]))
        if rows is None:
            print(f"freeflight compare: {body}: the runs share no flight time (A from release at {span[0]:.6g} s, "
                  f"the common span ends at {span[1]:.6g} s); skipped", file=sys.stderr)
            continue
        results.append((body, rows, span))
    if not results:
        print(f"freeflight compare: {run_a.path} and {run_b.path} share no flight time for any body",
              file=sys.stderr)
        return EXIT_BAD_INPUT

    os.makedirs(args.output, exist_ok=True)
    written = []
    label_a, label_b = f"A: {run_a.name}", f"B: {run_b.name}"
    for body, rows, span in results:
        base = os.path.join(args.output, f"compare_{body}")
        write_csv(base + ".csv", rows)
        written.append(base + ".csv")
        write_markdown(base + ".md", body, run_a, run_b, span, rows)
        written.append(base + ".md")
        for group, title in GROUP_TITLES.items():
            group_rows = [r for g, r in rows if g == group]
            if group_rows:
                plot_group(f"{base}_{group}.png", f"{body}: {title}", group_rows, label_a, label_b, written)
        if not args.quiet:
            lines, _, _ = table_lines(rows)
            print(f"{body}: B = {run_b.name} against A = {run_a.name}, flight time {span[0]:.6g} to "
                  f"{span[1]:.6g} s")
            print("\n".join(lines))
            print()
    if not args.quiet:
        for w in written:
            print(f"wrote {w}")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except KeyboardInterrupt:
        sys.exit(1)
