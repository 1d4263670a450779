#!/usr/bin/env python3
"""Pitch (or any) derivatives from a forced-oscillation run's loads history.

The body oscillates as  theta(t) = mean + A sin(omega t + phase)  ([body.motion] kind = "oscillation").
A load coefficient C(t) of loads_<body>.csv is fitted over whole periods, after the start-up ones, by least
squares with  C = c0 + a sin(omega t + phase) + b cos(omega t + phase);  then
    in-phase derivative      C_theta = a / A                     (e.g. C_m_alpha)
    out-of-phase derivative  C_rate  = b / (A omega L / U)       (e.g. C_m_q + C_m_alpha_dot, per theta_dot L / U)
with L the reference length and U the free-stream speed in the loads' time unit (the non-dimensional time of
a flow run: t a_inf / L_ref, so U is the Mach number and L the length in L_ref). Prints both and the fit's
RMS residual; exits 2 on a bad argument or file.

Usage:
  oscillation_derivatives.py LOADS.csv --column Cn --sign -1 --amplitude "0.5 deg" --omega 0.4 \
      --speed 2 --length 1 [--phase "0 deg"] [--skip-periods 1]
"""
import argparse
import csv
import math
import sys


def angle(text):
    parts = text.split()
    if len(parts) != 2 or parts[1] not in ("deg", "rad"):
        raise argparse.ArgumentTypeError(f'"{text}": expected a number and its unit, e.g. "0.5 deg"')
    value = float(parts[0])
    return math.radians(value) if parts[1] == "deg" else value


def fit(t, y, omega, phase):
    # Normal equations of the three basis functions, solved by Gaussian elimination.
    basis = [[1.0, math.sin(omega * x + phase), math.cos(omega * x + phase)] for x in t]
    m = [[sum(b[r] * b[c] for b in basis) for c in range(3)] + [sum(b[r] * v for b, v in zip(basis, y))]
         for r in range(3)]
    for p in range(3):
        for r in range(3):
            if r != p:
                f = m[r][p] / m[p][p]
                m[r] = [a - f * b for a, b in zip(m[r], m[p])]
    c = [m[r][3] / m[r][r] for r in range(3)]
    rms = math.sqrt(sum((v - sum(ci * bi for ci, bi in zip(c, b))) ** 2 for b, v in zip(basis, y)) / len(y))
    return c, rms


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("loads")
    ap.add_argument("--column", default="Cm", help="the coefficient column (default Cm)")
    ap.add_argument("--sign", type=float, default=1.0, help="+1 or -1: the column's sign against theta")
    ap.add_argument("--amplitude", type=angle, required=True)
    ap.add_argument("--omega", type=float, required=True, help="rad per unit time of the loads' time column")
    ap.add_argument("--phase", type=angle, default=0.0)
    ap.add_argument("--speed", type=float, required=True, help="free-stream speed U, in length per time")
    ap.add_argument("--length", type=float, required=True, help="reference length L of the rate")
    ap.add_argument("--skip-periods", type=float, default=1.0, help="start-up periods left out (default 1)")
    a = ap.parse_args()
    try:
        with open(a.loads, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        print(f"{a.loads}: {e.strerror}", file=sys.stderr)
        return 2
    if not rows or a.column not in rows[0] or "time" not in rows[0]:
        print(f"{a.loads}: expected a loads history with columns 'time' and '{a.column}'", file=sys.stderr)
        return 2
    period = 2.0 * math.pi / a.omega
    t = [float(r["time"]) for r in rows]
    start = t[0] - (t[1] - t[0] if len(t) > 1 else 0.0) + a.skip_periods * period
    whole = math.floor((t[-1] - start) / period + 1e-9)
    if whole < 1:
        print(f"{a.loads}: fewer than one whole period after {a.skip_periods} start-up period(s)", file=sys.stderr)
        return 2
    end = start + whole * period
    sel = [(x, a.sign * float(r[a.column])) for x, r in zip(t, rows) if start < x <= end + 1e-9 * period]
    (c0, s, c), rms = fit([x for x, _ in sel], [v for _, v in sel], a.omega, a.phase)
    in_phase = s / a.amplitude
    rate = c / (a.amplitude * a.omega * a.length / a.speed)
    print(f"periods fitted: {whole} ({len(sel)} samples from t = {start:.6g} to {end:.6g})")
    print(f"mean: {c0:.6g}   rms residual of the fit: {rms:.3g} ({rms / math.hypot(s, c):.2%} of the amplitude)")
    print(f"in-phase derivative (per rad): {in_phase:.6g}")
    print(f"out-of-phase derivative (per theta_dot L / U): {rate:.6g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
