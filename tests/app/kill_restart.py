#!/usr/bin/env python3
"""Kill runs at random moments and restart them: the final answer must be bit for bit that of an
uninterrupted run (issue 7 section 4). For a flow and a trajectory case:
  - SIGKILL at random times (checkpoints and field output are written every few steps, so kills land
    in writes of every kind), then restart from the checkpoint (or from the start when none exists yet),
    possibly killed again, until the run ends; compare the histories, final fields and checkpoint;
  - SIGINT and SIGTERM: exit 130 / 143 with a checkpoint and the command line to continue, which is run.
Usage: kill_restart.py FREEFLIGHT DATA_DIR WORK_DIR [SEED]"""
import os
import random
import shlex
import shutil
import signal
import subprocess
import sys
import time

FF, DATA, WORK = (os.path.abspath(a) for a in sys.argv[1:4])
rng = random.Random(int(sys.argv[4]) if len(sys.argv) > 4 else 7)
# One thread: OpenMP threads spinning on a busy machine would only make the runs slower.
os.environ.setdefault("OMP_NUM_THREADS", "1")
failures = []


def start(args, cwd):
    return subprocess.Popen([FF, "-q"] + args, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)


def run(args, cwd):
    p = start(args, cwd)
    out, err = p.communicate(timeout=120)
    return p.returncode, out, err


def read(path):
    with open(path, "rb") as f:
        return f.read()


def compare(case, ref, got, files):
    for name in files:
        a, b = os.path.join(ref, name), os.path.join(got, name)
        if not os.path.exists(b):
            failures.append(f"{case}: {got}: {name} is missing")
        elif read(a) != read(b):
            failures.append(f"{case}: {got}: {name} differs from the uninterrupted run's")


def kill_and_restart(case, deck, ckpt_name, files, wall, kills):
    for trial in range(kills):
        out = f"{case}-kill{trial}"
        shutil.rmtree(os.path.join(WORK, out), ignore_errors=True)
        args = ["run", deck, "--output", out]
        attempts = 0
        while True:
            attempts += 1
            p = start(args, WORK)
            if attempts <= 2:  # killed once or twice, then left to finish
                time.sleep(rng.uniform(0.05, 0.9) * wall)
                p.send_signal(signal.SIGKILL)
            o, e = p.communicate(timeout=120)
            if p.returncode == 0:
                break
            if p.returncode != -signal.SIGKILL:
                failures.append(f"{case}: `{' '.join(args)}` exited {p.returncode}: {e.strip()}")
                return
            ckpt = os.path.join(out, ckpt_name)
            if os.path.exists(os.path.join(WORK, ckpt)):
                args = ["run", deck, "--output", out, "--restart", ckpt]
            else:  # killed before its first checkpoint: start again
                shutil.rmtree(os.path.join(WORK, out), ignore_errors=True)
                args = ["run", deck, "--output", out]
        compare(case, os.path.join(WORK, f"{case}-ref"), os.path.join(WORK, out), files)


def progress_rows(path):
    try:
        with open(path, "rb") as f:
            return f.read().count(b"\n") - 1  # the header line
    except OSError:
        return 0


def stop_by_signal(case, deck, history, files, sig, code):
    """Signals the run once its history shows steps done (not at a guessed time: a signal during MPI's
    start-up, before the handlers exist, kills at once), while it still has many steps to go."""
    out = f"{case}-{sig.name}"
    shutil.rmtree(os.path.join(WORK, out), ignore_errors=True)
    p = subprocess.Popen([FF, "run", deck, "--output", out], cwd=WORK, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    wanted = rng.randint(2, 20)
    deadline = time.time() + 60
    while p.poll() is None and progress_rows(os.path.join(WORK, out, history)) < wanted and time.time() < deadline:
        time.sleep(0.002)
    if p.poll() is not None:
        failures.append(f"{case}: {sig.name}: the run ended before it was signalled (make its deck longer)")
        return
    p.send_signal(sig)
    o, e = p.communicate(timeout=120)
    if p.returncode != code:
        failures.append(f"{case}: {sig.name}: exit {p.returncode}, expected {code}; stderr: {e.strip()}")
        return
    lines = [l.strip() for l in e.splitlines() if l.strip().startswith("freeflight run")]
    if not lines or "--restart" not in lines[-1]:
        failures.append(f"{case}: {sig.name}: no restart command in: {e.strip()}")
        return
    log = read(os.path.join(WORK, out, "run.log")).decode()
    if f"exit status {code}" not in log:
        failures.append(f"{case}: {sig.name}: run.log lacks the exit status: {log}")
    cmd = shlex.split(lines[-1])
    rc, o, e = run(cmd[1:], WORK)
    if rc != 0:
        failures.append(f"{case}: {sig.name}: the printed restart `{lines[-1]}` exited {rc}: {e.strip()}")
        return
    compare(case, os.path.join(WORK, f"{case}-ref"), os.path.join(WORK, out), files)


def main():
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    for f in ("kill_flow.toml", "kill_trajectory.toml", "kill_aero.csv"):
        shutil.copy(os.path.join(DATA, f), WORK)
    cases = [
        ("flow", "kill_flow.toml", "flow.checkpoint",
         ["residuals.csv", "flow_000030.q", "flow_000030.vtm", "line_000030.csv", "flow.checkpoint"]),
        ("trajectory", "kill_trajectory.toml", "checkpoint.bin", ["telemetry_store.csv", "checkpoint.bin"]),
    ]
    # The signal tests need runs that are still going when their history shows the first steps: the
    # same decks, longer.
    longer = [
        ("flow-long", "kill_flow.toml", {"steps = 30": "steps = 600", "every = 4": "every = 200"},
         "residuals.csv", ["residuals.csv", "flow_000600.q", "flow_000600.vtm", "line_000600.csv",
                           "flow.checkpoint"]),
        ("trajectory-long", "kill_trajectory.toml", {'end_time = "1 s"': 'end_time = "4 s"'},
         "telemetry_store.csv", ["telemetry_store.csv", "checkpoint.bin"]),
    ]
    t_all = time.time()
    t0 = time.time()
    run(["--version"], WORK)
    startup = time.time() - t0
    for case, deck, ckpt, files in cases:
        t0 = time.time()
        rc, o, e = run(["run", deck, "--output", f"{case}-ref"], WORK)
        wall = time.time() - t0
        if rc != 0:
            failures.append(f"{case}: the uninterrupted run exited {rc}: {e}")
            continue
        print(f"{case}: uninterrupted run {wall:.2f} s (start-up {startup:.2f} s)")
        kill_and_restart(case, deck, ckpt, files, wall, 3)
    for case, deck, edits, history, files in longer:
        text = read(os.path.join(WORK, deck)).decode()
        for a, b in edits.items():
            if a not in text:
                failures.append(f"{case}: {deck} has no line '{a}' to lengthen")
            text = text.replace(a, b)
        long_deck = f"{case}.toml"
        with open(os.path.join(WORK, long_deck), "w") as f:
            f.write(text)
        rc, o, e = run(["run", long_deck, "--output", f"{case}-ref"], WORK)
        if rc != 0:
            failures.append(f"{case}: the uninterrupted run exited {rc}: {e}")
            continue
        stop_by_signal(case, long_deck, history, files, signal.SIGINT, 130)
        stop_by_signal(case, long_deck, history, files, signal.SIGTERM, 143)
    print(f"total {time.time() - t_all:.1f} s")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
