"""Shared helpers of the free-flight checkers (verification/free_flight/check_*.py): run freeflight on a
deck of this folder, read its CSVs into numpy columns, compare histories, write a report_<name>.md into
the work folder (scripts/verify-report gathers them) and exit 1 with every failed assertion listed."""
import csv
import glob
import os
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))


class Checker:
    def __init__(self, name, argv):
        if len(argv) < 3:
            sys.exit(f"usage: {os.path.basename(argv[0])} FREEFLIGHT WORK_DIR")
        self.name = name
        self.ff = os.path.abspath(argv[1])
        self.work = os.path.abspath(argv[2])
        os.makedirs(self.work, exist_ok=True)
        # One thread: the CI machine's two cores are shared (and the bits must not depend on it).
        os.environ.setdefault("OMP_NUM_THREADS", "1")
        self.failures = []
        self.lines = [f"## Free flight: {name}", ""]

    def run(self, deck, out, extra=(), expect_rc=0, timeout=3600):
        """Runs `freeflight run deck --output WORK/out --force`; returns (output dir, wall seconds)."""
        path = os.path.join(self.work, out)
        t0 = time.monotonic()
        p = subprocess.run([self.ff, "-q", "run", os.path.join(HERE, deck), "--output", path, "--force",
                            *extra], capture_output=True, text=True, timeout=timeout)
        wall = time.monotonic() - t0
        if p.returncode != expect_rc:
            sys.stdout.write(p.stdout + p.stderr)
            self.fail(f"freeflight run {deck}: exit {p.returncode}, expected {expect_rc}")
            self.finish()
        self.note(f"`{deck}`: {wall:.1f} s wall (load {os.getloadavg()[0]:.1f})")
        return path, wall

    def note(self, line):
        print(line)
        self.lines.append(line)

    def check(self, ok, what):
        """Records one assertion (what: the measured value against its bound, in words)."""
        line = ("ok   " if ok else "FAIL ") + what
        print(line)
        self.lines.append("    " + line)
        if not ok:
            self.failures.append(what)

    def fail(self, what):
        self.check(False, what)

    def finish(self):
        with open(os.path.join(self.work, f"report_free_flight_{self.name}.md"), "w") as f:
            f.write("\n".join(self.lines) + "\n")
        if self.failures:
            print(f"{len(self.failures)} failure(s):\n  " + "\n  ".join(self.failures))
            sys.exit(1)
        print("all checks passed")
        sys.exit(0)


def read_csv(path):
    """The columns of a CSV file as float arrays (by header name), plus the raw text rows ('_rows')."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], [r for r in rows[1:] if r]
    cols = {h: np.array([float(r[i]) for r in body]) for i, h in enumerate(header)}
    cols["_rows"] = body
    cols["_header"] = header
    return cols


def motion(out, body="mk84"):
    return read_csv(os.path.join(out, f"motion_{body}.csv"))


def telemetry(out, body="mk84"):
    return read_csv(os.path.join(out, f"telemetry_{body}.csv"))


def free_rows(m):
    """The indices of a motion history's rows in free flight (phase 2)."""
    return np.nonzero(m["phase"] == 2)[0]


def checkpoint(out):
    found = sorted(glob.glob(os.path.join(out, "*.checkpoint")))
    return found[0] if found else None


def rel_history_diff(a, b):
    """max_t |a - b| / max_t |a|: the largest difference of two histories against the first's scale."""
    scale = np.max(np.abs(a))
    return np.max(np.abs(a - b)) / scale if scale > 0 else np.max(np.abs(a - b))


def percent_diff(a, b):
    """The thesis's percent difference (§4.2.2): |a - b| over the mean of the two, in %."""
    mean = 0.5 * (a + b)
    return 100.0 * abs(a - b) / abs(mean) if mean != 0 else (0.0 if a == b else float("inf"))
