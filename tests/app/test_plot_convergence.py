#!/usr/bin/python3
"""The convergence plot of `freeflight plot` draws one curve per equation (normalised) and the total,
each in its own colour and dash pattern. Run by CTest: test_plot_convergence.py SCRIPT."""

import importlib.util
import os
import sys
import tempfile

spec = importlib.util.spec_from_file_location("freeflight_plot", sys.argv[1])
plot = importlib.util.module_from_spec(spec)
spec.loader.exec_module(plot)

with tempfile.TemporaryDirectory() as d:
    # residuals.csv as coupling/flow_run.cpp writes it: raw norms, normalised norms, the total.
    eqs = ["mass", "xmom", "ymom", "zmom", "energy"]
    cols = ["step", "time"] + [f"l2_{e}" for e in eqs] + [f"l2_{e}_norm" for e in eqs] + ["l2_norm"]
    with open(os.path.join(d, "residuals.csv"), "w") as f:
        f.write(",".join(cols) + "\n")
        for s in range(1, 21):
            f.write(",".join(str(v) for v in [s, 0.0] + [10.0 ** -(0.1 * s + k) for k in range(11)]) + "\n")
    captured = []
    plot.finish = lambda fig, axes, path, written, legend=True: captured.append(axes[0])
    assert plot.plot_convergence(plot.Table(os.path.join(d, "residuals.csv")), d, [])
    lines = captured[0].get_lines()
    labels = [ln.get_label() for ln in lines]
    assert labels == ["mass", "x-momentum", "y-momentum", "z-momentum", "energy", "all equations"], labels
    styles = [(str(ln.get_color()), str(ln.get_linestyle())) for ln in lines]
    assert len(set(styles)) == len(styles), styles
print("convergence plot: 6 curves, all distinct")
