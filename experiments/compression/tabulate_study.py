#!/usr/bin/env python3
"""Tables of the reduced Simulations 1-4 study (run_reduced_study.sh) and the rate check.

Reads OUT/<name>.json (the `benderlab compress --json` summary) and OUT/<name>/curve.csv for every
run that finished, and writes OUT/study.md: e0 and Cc / Cs per leg (with Cc and Cs normalised by
water pH 4's, as thesis Figures 3.11 and 3.16 plot them), edge-to-face contacts at the end of
preparation and of every leg, the thesis trends checked one by one with their numbers, and the
void ratio on the first load at both wall rates. Standard library only.
  python3 experiments/compression/tabulate_study.py OUT
"""
import csv
import json
import math
import sys
from pathlib import Path

FLUIDS = [("simulation_1_air", "air"), ("simulation_2_acetone", "acetone"),
          ("simulation_3_water_ph4", "water pH 4"), ("simulation_4_alkaline_water_ph9", "alkaline pH 9")]
HALF_RATE = "simulation_3_water_ph4_half_rate"
RATE_STRESSES_PA = [10e3, 20e3, 50e3, 100e3]
RATE_WINDOW = 0.1  # records within +-10 % of a stress are averaged (wall stresses are noisy)


def load(out, name):
    summary = out / f"{name}.json"
    curve = out / name / "curve.csv"
    if not summary.exists() or not curve.exists() or summary.stat().st_size == 0:
        return None
    doc = json.loads(summary.read_text())
    if doc.get("interrupted"):
        return None
    with curve.open() as f:
        doc["records"] = list(csv.DictReader(f))
    return doc


def last_record(out, name):
    """The last row of an unfinished run's curve.csv (written when it was interrupted), or None."""
    curve = out / name / "curve.csv"
    if not curve.exists():
        return None
    with curve.open() as f:
        rows = list(csv.DictReader(f))
    return rows[-1] if rows else None


def fits_by_leg(doc):
    return {f["leg"]: f for f in doc["fits"]}


def leg_end(doc, leg):
    for m in doc["milestones"]:
        if m["name"] == leg:
            return m
    return None


def record_at_step(doc, step):
    for r in doc["records"]:
        if int(r["step"]) == step:
            return r
    return None


def edge_to_face(doc, milestone):
    r = record_at_step(doc, milestone["step"])
    return int(r["edge_to_face_contacts"]) if r else None


def e_near(doc, leg, stress_pa):
    e = [float(r["void_ratio"]) for r in doc["records"]
         if r["stage"] == leg and abs(float(r["vertical_stress_pa"]) / stress_pa - 1.0) <= RATE_WINDOW]
    return (sum(e) / len(e), len(e)) if e else (None, 0)


def number(x, digits=4):
    return "-" if x is None else f"{x:.{digits}g}"


def ordered(values, descending):
    """'yes' / 'NO' for a strict order of (name, value) pairs; '-' when a value is missing."""
    text = (" > " if descending else " < ").join(f"{n} {number(v)}" for n, v in values)
    known = [v for _, v in values if v is not None]
    ok = all((a > b) if descending else (a < b) for a, b in zip(known, known[1:]))
    if not ok:
        return "NO", text
    return ("yes" if len(known) == len(values) else "-"), text


def main():
    out = Path(sys.argv[1])
    runs = {name: load(out, name) for name, _ in FLUIDS + [(HALF_RATE, "")]}
    done = [(name, label) for name, label in FLUIDS if runs[name]]
    lines = [f"# Simulations 1-4 on reduced specimens ({out})", ""]
    for name, label in FLUIDS:
        if runs[name]:
            continue
        if not (out / f"{name}.log").exists():
            lines.append(f"Not run in this study: {label}.")
            continue
        last = last_record(out, name)
        lines.append(f"Not finished: {label} (see {name}.log)" + (
            f"; last record: stage {last['stage']}, step {last['step']}, e = {float(last['void_ratio']):.4f}, "
            f"{float(last['mechanical_contacts_per_rod']):.2f} mechanical contacts and "
            f"{float(last['long_range_interactions_per_rod']):.2f} long-range interactions per rod, kinetic "
            f"{float(last['kinetic_j']):.3g} J, elastic (springs, bonds, Coulombian) {float(last['elastic_j']):.3g} J."
            if last else "."))
    lines.append("")
    if not done:
        (out / "study.md").write_text("\n".join(lines) + "\n")
        return
    legs = [f["leg"] for f in runs[done[0][0]]["fits"]]
    water = runs.get("simulation_3_water_ph4")
    water_fits = fits_by_leg(water) if water else {}

    lines += ["| fluid | e0 | " + " | ".join(f"{l} {'Cc' if l.startswith('load') else 'Cs'}" for l in legs) +
              " | steps | run time (s) |", "|---" * (len(legs) + 4) + "|"]
    for name, label in done:
        fits = fits_by_leg(runs[name])
        cells = [number(fits[l]["value"]) if l in fits else "-" for l in legs]
        lines.append(f"| {label} | {runs[name]['initial_void_ratio']:.3f} | " + " | ".join(cells) +
                     f" | {runs[name]['steps']} | {runs[name]['run_time_s']:.0f} |")
    if water_fits:
        lines += ["", "Normalised by water pH 4's index on the same leg (thesis Figures 3.11, 3.16):", "",
                  "| fluid | " + " | ".join(legs) + " |", "|---" * (len(legs) + 1) + "|"]
        for name, label in done:
            fits = fits_by_leg(runs[name])
            cells = []
            for l in legs:
                v, w = fits.get(l, {}).get("value"), water_fits.get(l, {}).get("value")
                cells.append(number(v / w, 3) if v is not None and w else "-")
            lines.append(f"| {label} | " + " | ".join(cells) + " |")

    lines += ["", "Edge-to-face contacts (positive rod end on a negative sphere of another rod):", "",
              "| fluid | preparation | " + " | ".join(legs) + " |", "|---" * (len(legs) + 2) + "|"]
    for name, label in done:
        doc = runs[name]
        cells = [edge_to_face(doc, leg_end(doc, "preparation"))] + [edge_to_face(doc, leg_end(doc, l)) for l in legs]
        lines.append(f"| {label} | " + " | ".join("-" if c is None else str(c) for c in cells) + " |")

    def index(name, leg):
        doc = runs.get(name)
        return fits_by_leg(doc).get(leg, {}).get("value") if doc else None

    first_load, first_unload = legs[0], legs[1] if len(legs) > 1 else None
    checks = []
    verdict, text = ordered([(label, runs[name]["initial_void_ratio"] if runs[name] else None) for name, label in FLUIDS], True)
    checks.append(("initial void ratio air > acetone > water pH 4 > alkaline", verdict, text))
    three = FLUIDS[:3]
    for leg in legs:  # every leg: its fit covers the virgin part of a load (above the earlier peaks)
        if leg.startswith("load"):
            verdict, text = ordered([(label, index(name, leg)) for name, label in three], True)
            checks.append((f"virgin compression Cc air > acetone > water pH 4 ({leg})", verdict, text))
        else:
            verdict, text = ordered([(label, index(name, leg)) for name, label in three], False)
            checks.append((f"unloading Cs air < acetone < water pH 4 ({leg})", verdict, text))
    for leg in legs:
        if leg.startswith("load"):
            a, w = index(FLUIDS[3][0], leg), index(FLUIDS[2][0], leg)
            checks.append((f"alkaline less compressible than water pH 4 ({leg} Cc)",
                           "-" if a is None or w is None else ("yes" if a < w else "NO"),
                           f"alkaline {number(a)}, water {number(w)}"))
    unloads = [l for l in legs if l.startswith("unload")]
    for name, label in done:
        cs = [index(name, l) for l in unloads]
        verdict, text = ordered(list(zip(unloads, cs)), False)
        checks.append((f"{label}: Cs grows with the pre-consolidation stress", verdict, text))
        doc = runs[name]
        prep = edge_to_face(doc, leg_end(doc, "preparation"))
        loaded = edge_to_face(doc, leg_end(doc, first_load))
        unloaded = edge_to_face(doc, leg_end(doc, first_unload)) if first_unload else None
        if prep:
            ok = loaded is not None and unloaded is not None and loaded < prep and unloaded < prep
            checks.append((f"{label}: edge-to-face contacts lost on loading, not recovered on unloading",
                           "yes" if ok else "NO", f"{prep} -> {loaded} -> {unloaded}"))
    notes = [f"- {label}: {note}" for name, label in done for note in runs[name].get("notes", [])]
    if notes:
        lines += ["", "Notes of the runs:", ""] + notes
    lines += ["", "| thesis trend | holds here | numbers |", "|---|---|---|"]
    lines += [f"| {c} | {v} | {t} |" for c, v, t in checks]

    half = runs.get(HALF_RATE)
    if water and half:
        lines += ["", f"Rate check, water pH 4, {first_load}: mean e of the records within "
                  f"+-{RATE_WINDOW:.0%} of each stress, at the thesis wall step and at half of it:", "",
                  "| sigma'z (kPa) | e, 1.6e-11 m/step (records) | e, 0.8e-11 m/step (records) | difference |",
                  "|---|---|---|---|"]
        for s in RATE_STRESSES_PA:
            (e1, n1), (e2, n2) = e_near(water, first_load, s), e_near(half, first_load, s)
            diff = number(e2 - e1, 3) if e1 is not None and e2 is not None else "-"
            lines.append(f"| {s / 1e3:g} | {number(e1)} ({n1}) | {number(e2)} ({n2}) | {diff} |")
        lines += ["", f"e0: {water['initial_void_ratio']:.4f} and {half['initial_void_ratio']:.4f} "
                  "(the same preparation: only the 1-D wall step differs). Cc / Cs per leg at the two rates:", "",
                  "| leg | 1.6e-11 m/step | 0.8e-11 m/step | difference |", "|---|---|---|---|"]
        for leg in legs:
            a, b = index("simulation_3_water_ph4", leg), index(HALF_RATE, leg)
            diff = number(b - a, 3) if a is not None and b is not None else "-"
            lines.append(f"| {leg} | {number(a)} | {number(b)} | {diff} |")
    (out / "study.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
