#!/usr/bin/env python3
"""How far compression runs of one specimen lie from a reference run (issue #5: the Coulombian
impulse interval, docs/dem-engine.md; or rounding, another thread count on the same preparation).

Each RUN is the --output folder of `benderlab compress ... --json > RUN.json`. For every leg and
stress of STRESSES_PA that both runs pass, it takes the mean void ratio of the records within
+-10 % of the stress (wall stresses are noisy) and prints the differences, then a Markdown table:
steps, run time, e0, Cc / Cs per leg and the largest |delta e|. Standard library only.
  python3 experiments/compression/compare_runs.py REFERENCE RUN [RUN ...]
"""
import csv
import json
import sys
from pathlib import Path

STRESSES_PA = [10e3, 20e3, 50e3, 100e3, 200e3, 300e3, 500e3, 1e6]
WINDOW = 0.1


def load(run):
    folder = Path(run)
    doc = json.loads(folder.with_suffix(".json").read_text())
    with (folder / "curve.csv").open() as f:
        doc["records"] = list(csv.DictReader(f))
    return doc


def legs(doc):
    names = []
    for r in doc["records"]:
        if r["stage"].startswith(("load", "unload")) and r["stage"] not in names:
            names.append(r["stage"])
    return names


def mean_e(doc, leg, stress):
    e = [float(r["void_ratio"]) for r in doc["records"]
         if r["stage"] == leg and abs(float(r["vertical_stress_pa"]) - stress) <= WINDOW * stress]
    return sum(e) / len(e) if e else None


def differences(reference, other):
    out = []
    for leg in legs(reference):
        for stress in STRESSES_PA:
            a, b = mean_e(reference, leg, stress), mean_e(other, leg, stress)
            if a is not None and b is not None:
                out.append((leg, stress, a, b - a))
    return out


def indices(doc):
    return " / ".join("-" if f["value"] is None else f"{f['value']:.3f}" for f in doc["fits"])


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    reference = load(sys.argv[1])
    rows = [(sys.argv[1], reference, None)]
    for run in sys.argv[2:]:
        other = load(run)
        found = differences(reference, other)
        print(f"{run} against {sys.argv[1]}:")
        for leg, stress, e, delta in found:
            print(f"  {leg:18s} {stress / 1e3:6.0f} kPa  e {e:.4f}  delta {delta:+.4f}")
        rows.append((run, other, max((abs(d[3]) for d in found), default=None)))
    print("\n| run | steps | run time (s) | e0 | Cc / Cs per leg | largest abs(delta e) |")
    print("|---|---|---|---|---|---|")
    for name, doc, largest in rows:
        worst = "reference" if largest is None else f"{largest:.3f}"
        print(f"| {Path(name).name} | {doc['steps']:,} | {doc['run_time_s']:.0f} | {doc['initial_void_ratio']:.4f} "
              f"| {indices(doc)} | {worst} |")


if __name__ == "__main__":
    main()
