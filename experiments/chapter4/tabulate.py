#!/usr/bin/env python3
"""Tabulates the Chapter 4 study (run_chapter4.sh): one row per fluid and stress level from the
JSON that `benderlab bender --json` printed; writes OUT/chapter4.csv and OUT/chapter4.md."""
import csv
import json
import pathlib
import statistics
import sys

FIRST_ARRIVAL = ("first_deflection", "first_bump", "first_zero_crossing")


def fit_vs(doc, method):
    v = doc["methods"][method]["arrival_fit"]["vs_m_s"]
    return v if v is not None else float("nan")


def row(fluid, doc):
    first = [fit_vs(doc, m) for m in FIRST_ARRIVAL]
    first = [v for v in first if v == v]
    vs = statistics.median(first) if first else float("nan")
    rho = doc["bulk_density_kg_m3"]
    g0 = rho * vs * vs
    spec = doc["specimen"]
    eff = doc["effective_density"]
    return {
        "fluid": fluid,
        "vertical_stress_kpa": spec["vertical_stress_pa"] / 1e3,
        "void_ratio": spec["void_ratio"],
        "vs_first_arrival_m_s": vs,
        "vs_cross_correlation_m_s": fit_vs(doc, "cross_correlation_global"),
        "g0_bulk_mpa": g0 / 1e6,
        "g0_dem_effective_mpa": g0 * eff["dem_factor"] / 1e6,
        "g0_thesis_effective_mpa": g0 * eff["thesis_factor"] / 1e6,
        "mean_field_g_mpa": doc["static_mean_field_g_pa"] / 1e6,
        "force_carrying_fraction": spec["force_carrying_rod_fraction"],
        "thesis_alpha": eff["thesis_factor"],
        "mechanical_contacts": spec["mechanical_contacts"],
        "long_range_interactions": spec["long_range_interactions"],
        "l_over_lambda_received": doc["l_over_lambda"]["received"],
        "linearity_error": doc["linearity_error"],
    }


def main(out):
    out = pathlib.Path(out)
    rows = []
    for fluid in ("air", "ethanol", "water_ph4", "alkaline_water_ph9"):
        for f in sorted((out / fluid).glob("bender_*.json")):
            if f.stat().st_size == 0:  # a test that failed or is still running printed nothing
                print(f"tabulate: {f} is empty, left out", file=sys.stderr)
                continue
            rows.append(row(fluid, json.loads(f.read_text())))
    rows.sort(key=lambda r: (r["fluid"], r["vertical_stress_kpa"]))
    # A hold point below the stress the preparation already reached is the same state as the
    # next one (air: the preparation ends near 10 kPa); keep it once.
    unique = []
    for r in rows:
        if unique and (unique[-1]["fluid"], unique[-1]["vertical_stress_kpa"], unique[-1]["void_ratio"]) == (
                r["fluid"], r["vertical_stress_kpa"], r["void_ratio"]):
            continue
        unique.append(r)
    rows = unique
    if not rows:
        sys.exit(f"tabulate: no bender_*.json results under {out}/<fluid>/: every fluid failed (see its .log)")
    with open(out / "chapter4.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    cols = list(rows[0])
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for r in rows:
        cells = [v if isinstance(v, str) else ("n/a" if v is None else f"{v:.4g}") for v in r.values()]
        lines.append("| " + " | ".join(cells) + " |")
    (out / "chapter4.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main(sys.argv[1])
