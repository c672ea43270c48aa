#!/usr/bin/env python3
"""The power balance of a run over a window, from its series.csv (docs/validation.md, "Power balance").

    docs/plots/power_balance.py RUN/series.csv [MONITOR [WINDOW]]

MONITOR is the power_balance monitor's name (default "power"), WINDOW the fraction of the run at its end
(default 0.5). Over the window [t0, t1] it prints the time means (trapezoidal rule over the rows: write every
step, output.interval <= the step, for the exact balance) of the input, the viscous and contact dissipation,
the compression and contact-elastic powers, the kinetic energies' change (E(t1) - E(t0)) / (t1 - t0), and
    residual = input - viscous - contact - compression - contact_elastic - dE_kin/dt,
each also as a fraction of the input. Python 3, standard library only.
"""
import csv
import sys


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    path = sys.argv[1]
    name = sys.argv[2] if len(sys.argv) > 2 else "power"
    window = float(sys.argv[3]) if len(sys.argv) > 3 else 0.5
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if len(rows) < 2:
        sys.exit(f"{path}: fewer than two rows")
    keys = ["input", "viscous", "contact", "compression", "contact_elastic", "kinetic_fluid", "kinetic_bodies"]
    missing = [f"{name}_{k}" for k in keys if f"{name}_{k}" not in rows[0]]
    if missing:
        sys.exit(f"{path}: no column {', '.join(missing)} (a power_balance monitor named {name}?)")
    t = [float(r["time"]) for r in rows]
    col = {k: [float(r[f"{name}_{k}"]) for r in rows] for k in keys}
    t0 = t[-1] - window * (t[-1] - t[0])
    first = next(i for i, x in enumerate(t) if x >= t0)
    span = t[-1] - t[first]
    if not span > 0.0:
        sys.exit(f"{path}: the window holds one row")

    def mean(k):
        c = col[k]
        return sum(0.5 * (c[i] + c[i + 1]) * (t[i + 1] - t[i]) for i in range(first, len(t) - 1)) / span

    m = {k: mean(k) for k in keys[:5]}
    dE = {k: (col[k][-1] - col[k][first]) / span for k in keys[5:]}
    residual = m["input"] - sum(m[k] for k in keys[1:5]) - sum(dE.values())
    pin = m["input"]
    print(f"window {t[first]:.6g} .. {t[-1]:.6g} s ({len(t) - first} rows)")
    for k in keys[:5]:
        print(f"  {k:16s} {m[k]: .6e} W  ({m[k] / pin: .5f} of input)")
    for k in keys[5:]:
        print(f"  d{k}/dt {dE[k]: .6e} W  ({dE[k] / pin: .5f} of input)")
    print(f"  residual         {residual: .6e} W  ({residual / pin: .2e} of input)")
    other = m["input"] - m["viscous"] - m["contact"]
    print(f"  input - viscous - contact: {other: .6e} W ({other / pin: .5f} of input)")


if __name__ == "__main__":
    main()
