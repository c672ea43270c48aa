#!/usr/bin/env python3
"""The Stokes suite's tables (docs/validation.md, "Stokes suite") from the outputs of its studies.

    docs/plots/run_studies.sh runs/studies stokes_hydrostatic_column stokes_buoyancy_cube stokes_array_drag \\
        stokes_rotating_grain stokes_shear_fixed stokes_shear_free stokes_settling_grain
    docs/plots/stokes_report.py runs/studies > runs/studies/stokes.md

Reads ROOT/stokes_*/study.json and each run's runs/NNN/summary.json and series.csv. For every run: the measured
quantity over its reference (see QUANTITIES), and per coupling the observed order p = log2(e(1 um)/e(0.5 um)) of
the error e = |ratio - 1| between the two spacings. Python 3 standard library only.
"""
import csv
import json
import math
import os
import sys

ETA, RHO0 = 0.09, 1130.0
R_T = 1.7252e-6  # the icosahedron's translational Stokes radius [m] (data/reference/icosahedron_stokes.json)
BOX = 20e-6


def hasimoto_k(r_over_l):
    """Hasimoto (1959): the drag of a simple cubic array over Stokes' drag, to (R/L)^6."""
    x = r_over_l
    return 1.0 / (1.0 - 2.8373 * x + 4.19 * x ** 3 - 27.4 * x ** 6)


def mean_ratio(summary, monitor, component):
    m = summary["monitors"][monitor]
    return m["mean"][component] / m["reference"]["value"][component]


def array_drag(summary, series):
    """The array's drag coefficient F / (6 pi eta R_t U) over Hasimoto's K, U = fluid momentum / (rho0 L^3),
    averaged over the last quarter of the run (the ratio is steady long before the mean velocity is)."""
    rows = series[int(0.75 * len(series)):]
    k = hasimoto_k(R_T / BOX)
    ratios = [float(r["grain_force_x"]) / (6 * math.pi * ETA * R_T * k * float(r["momentum_x"]) / (RHO0 * BOX ** 3))
              for r in rows]
    return sum(ratios) / len(ratios)


def hydrostatic(summary, series):
    """The largest error of a layer's pressure, relative to rho g H (the column's full pressure)."""
    m = summary["monitors"]["pressure"]
    scale = m["reference"]["value"][0]
    return max(abs(v - r) for v, r in zip(m["mean"], m["reference"]["value"])) / scale


QUANTITIES = {
    "stokes_hydrostatic_column": ("largest layer error / (rho g H)", lambda s, t: hydrostatic(s, t), True),
    "stokes_buoyancy_cube": ("buoyancy / (rho g V)", lambda s, t: mean_ratio(s, "cube_force", 1), False),
    "stokes_array_drag": ("drag coefficient / Hasimoto's", array_drag, False),
    "stokes_rotating_grain": ("torque / Stokes", lambda s, t: mean_ratio(s, "grain_torque", 2), False),
    "stokes_shear_fixed": ("torque / Stokes", lambda s, t: mean_ratio(s, "grain_torque", 2), False),
    "stokes_shear_free": ("spin / (gamma_dot/2)", lambda s, t: mean_ratio(s, "grain_spin", 2), False),
    "stokes_settling_grain": ("settling speed / Hasimoto's", lambda s, t: mean_ratio(s, "grain_velocity", 1), False),
}


def error(value, is_error):
    return value if is_error else abs(value - 1.0)


def main(root):
    for name, (what, measure, is_error) in QUANTITIES.items():
        path = os.path.join(root, name, "study.json")
        if not os.path.exists(path):
            continue
        study = json.load(open(path))
        rows = {}
        for run in study["runs"]:
            labels = run["labels"]
            d = os.path.join(root, name, "runs", "%03d" % run["run"])
            key = tuple(v for k, v in labels.items() if k != "spacing")
            cell = rows.setdefault(key, {})
            if run["status"] != "ok":
                cell[labels["spacing"]] = (None, run.get("cost"), run["status"])
                continue
            summary = json.load(open(os.path.join(d, "summary.json")))
            series = list(csv.DictReader(open(os.path.join(d, "series.csv"))))
            cell[labels["spacing"]] = (measure(summary, series), run.get("cost"), "ok")
        axes = [a for a in (study["runs"][0]["labels"].keys()) if a != "spacing"]
        print("### %s: %s\n" % (name, what))
        print("| " + " | ".join(axes) + " | l = 1 um | l = 0.5 um | order | cost at 1 um, 0.5 um [wall s / sim us] |")
        print("|" + "---|" * (len(axes) + 4))
        for key, cell in rows.items():
            vals = [cell.get(s, (None, None, "absent")) for s in ("1um", "0.5um")]
            shown = ["%.4f" % v[0] if v[0] is not None else v[2] for v in vals]
            order = "–"
            if vals[0][0] is not None and vals[1][0] is not None:
                e0, e1 = error(vals[0][0], is_error), error(vals[1][0], is_error)
                if e0 > 0 and e1 > 0:
                    order = "%.2f" % math.log2(e0 / e1)
            costs = ", ".join("%.0f" % (v[1] * 1e-6) if v[1] else "–" for v in vals)
            print("| " + " | ".join(key) + " | " + " | ".join(shown) + " | " + order + " | " + costs + " |")
        print()


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: stokes_report.py STUDIES_ROOT")
    main(sys.argv[1])
