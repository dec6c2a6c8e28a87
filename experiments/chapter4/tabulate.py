#!/usr/bin/env python3
"""Tabulates the Chapter 4 study (run_chapter4.sh): one row per fluid and stress level from the
JSON that `benderlab bender --json` printed (walled tests, and laterally periodic ones,
bender_*_periodic.json, when run_chapter4.sh ran with PERIODIC=1); writes OUT/chapter4.csv,
OUT/chapter4.md and the plot of Vs against sigma'z, OUT/chapter4_vs_stress.svg (the virtual
counterpart of the lab data in the thesis' Figure 4.4)."""
import csv
import json
import math
import pathlib
import statistics
import sys

FIRST_ARRIVAL = ("first_deflection", "first_bump", "first_zero_crossing")


def fit_vs(doc, method):
    v = doc["methods"][method]["arrival_fit"]["vs_m_s"]
    return v if v is not None else float("nan")


def row(fluid, sides, doc):
    first = [fit_vs(doc, m) for m in FIRST_ARRIVAL]
    first = [v for v in first if v == v]
    vs = statistics.median(first) if first else float("nan")
    rho = doc["bulk_density_kg_m3"]
    g0 = rho * vs * vs
    spec = doc["specimen"]
    eff = doc["effective_density"]
    probe = doc["static_probe"]
    return {
        "fluid": fluid,
        "sides": sides,
        "vertical_stress_kpa": spec["vertical_stress_pa"] / 1e3,
        "void_ratio": spec["void_ratio"],
        "vs_first_arrival_m_s": vs,
        "vs_cross_correlation_m_s": fit_vs(doc, "cross_correlation_global"),
        "g0_bulk_mpa": g0 / 1e6,
        "g0_dem_effective_mpa": g0 * eff["dem_factor"] / 1e6,
        "g0_thesis_effective_mpa": g0 * eff["thesis_factor"] / 1e6,
        "mean_field_g_mpa": doc["static_mean_field_g_pa"] / 1e6,
        "static_probe_g_mpa": probe["g_pa"] / 1e6 if probe else float("nan"),
        "force_carrying_fraction": spec["force_carrying_rod_fraction"],
        "thesis_alpha": eff["thesis_factor"],
        "mechanical_contacts": spec["mechanical_contacts"],
        "long_range_interactions": spec["long_range_interactions"],
        "l_over_lambda_received": doc["l_over_lambda"]["received"],
        "linearity_error": doc["linearity_error"],
    }


# The bender command flags a test whose half-amplitude rerun differs by more than this (x its peak).
NONLINEAR = 0.1


# Stress levels count as distinct when at least this factor apart (20 %: tested stresses of states
# a few load steps apart differ by less).
LEVEL_RATIO = 1.2


def linear(r):
    """A test not flagged nonlinear (the bender command's flag)."""
    return r["linearity_error"] is not None and r["linearity_error"] <= NONLINEAR


LEVEL_COLUMNS = ("fluid", "sides", "vertical_stress_kpa", "void_ratio", "vs_first_arrival_m_s", "g0_bulk_mpa",
                 "g0_thesis_effective_mpa", "mean_field_g_mpa", "mechanical_contacts", "long_range_interactions",
                 "force_carrying_fraction", "l_over_lambda_received", "linearity_error")


def separated_levels(rows, ratio=LEVEL_RATIO):
    """Per fluid and sides: the issue's six stress levels, counted on states far enough apart to
    differ (each at least `ratio` times the last one kept, from the lowest), over all tested states
    and over those with a first-arrival Vs from a linear test; then the latter levels' main columns."""
    def spread(group):
        kept = []
        for r in sorted(group, key=lambda r: r["vertical_stress_kpa"]):
            if not kept or r["vertical_stress_kpa"] >= ratio * kept[-1]["vertical_stress_kpa"]:
                kept.append(r)
        return kept

    apart = f"levels >= {round((ratio - 1) * 100)} % apart"
    counts = [f"| fluid | sides | states tested | {apart} | {apart}, linear with a Vs | sigma'z of the latter (kPa) |",
              "|---|---|---|---|---|---|"]
    levels = []
    for key in dict.fromkeys((r["fluid"], r["sides"]) for r in rows):
        group = [r for r in rows if (r["fluid"], r["sides"]) == key]
        good = spread([r for r in group if linear(r) and r["vs_first_arrival_m_s"] == r["vs_first_arrival_m_s"]])
        stresses = ", ".join(f"{r['vertical_stress_kpa']:.3g}" for r in good)
        counts.append(f"| {key[0]} | {key[1]} | {len(group)} | {len(spread(group))} | {len(good)} | {stresses} |")
        levels += good
    return counts + ["", *markdown_table(levels, LEVEL_COLUMNS)]


def markdown_table(rows, cols):
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for r in rows:
        cells = [r[c] if isinstance(r[c], str) else ("n/a" if r[c] is None else f"{r[c]:.4g}") for c in cols]
        lines.append("| " + " | ".join(cells) + " |")
    return lines


COLOURS = {"air": "#1f77b4", "ethanol": "#2ca02c", "water_ph4": "#d62728", "alkaline_water_ph9": "#9467bd"}


def vs_stress_svg(rows):
    """Vs (first-arrival median) against sigma'z on a log axis, one line per fluid and sides (walls:
    solid line and circles; laterally periodic: dashed line and squares); a test flagged nonlinear
    (linearity error above NONLINEAR, as the bender command flags it) is drawn as an open marker."""
    rows = [r for r in rows if r["vs_first_arrival_m_s"] > 0 and r["vertical_stress_kpa"] > 0]  # NaN compares False
    if not rows:
        return ('<svg xmlns="http://www.w3.org/2000/svg" width="640" height="60"><text x="10" y="30">'
                'no test gave a first-arrival Vs</text></svg>\n')
    w, h, left, right, top, bottom = 640, 420, 70, 170, 20, 50
    lo = math.floor(math.log10(min(r["vertical_stress_kpa"] for r in rows)))
    hi = math.ceil(math.log10(max(r["vertical_stress_kpa"] for r in rows)))
    hi = max(hi, lo + 1)
    top_vs = max(r["vs_first_arrival_m_s"] for r in rows)
    step = min(m * 10**e for e in range(-2, 6) for m in (1, 2, 5) if m * 10**e * 5 >= top_vs)
    vmax = step * math.ceil(top_vs * 1.05 / step)

    def x(kpa):
        return left + (math.log10(kpa) - lo) / (hi - lo) * (w - left - right)

    def y(vs):
        return h - bottom - vs / vmax * (h - top - bottom)

    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="12">',
           f'<rect width="{w}" height="{h}" fill="white"/>',
           f'<rect x="{left}" y="{top}" width="{w - left - right}" height="{h - top - bottom}" fill="none" stroke="black"/>']
    for d in range(lo, hi + 1):
        svg.append(f'<text x="{x(10**d):.1f}" y="{h - bottom + 16}" text-anchor="middle">{10**d:g}</text>')
    for k in range(round(vmax / step) + 1):
        v = step * k
        svg.append(f'<text x="{left - 6}" y="{y(v) + 4:.1f}" text-anchor="end">{v:.0f}</text>')
    svg.append(f'<text x="{(left + w - right) / 2}" y="{h - 12}" text-anchor="middle">vertical stress (kPa)</text>')
    svg.append(f'<text x="16" y="{(top + h - bottom) / 2}" text-anchor="middle" '
               f'transform="rotate(-90 16 {(top + h - bottom) / 2})">Vs, first arrival (m/s)</text>')
    shown = [f for f in COLOURS if any(r["fluid"] == f for r in rows)]
    for n, fluid in enumerate(shown):
        colour = COLOURS[fluid]
        for sides in ("walls", "periodic"):
            mine = [r for r in rows if r["fluid"] == fluid and r["sides"] == sides]
            if not mine:
                continue
            dash = ' stroke-dasharray="5,3"' if sides == "periodic" else ""
            points = " ".join(f'{x(r["vertical_stress_kpa"]):.1f},{y(r["vs_first_arrival_m_s"]):.1f}' for r in mine)
            svg.append(f'<polyline points="{points}" fill="none" stroke="{colour}"{dash}/>')
            for r in mine:
                cx, cy, fill = x(r["vertical_stress_kpa"]), y(r["vs_first_arrival_m_s"]), colour if linear(r) else "white"
                if sides == "periodic":
                    svg.append(f'<rect x="{cx - 4:.1f}" y="{cy - 4:.1f}" width="8" height="8" stroke="{colour}" fill="{fill}"/>')
                else:
                    svg.append(f'<circle cx="{cx:.1f}" cy="{cy:.1f}" r="4" stroke="{colour}" fill="{fill}"/>')
        svg.append(f'<text x="{w - right + 10}" y="{top + 16 + 18 * n}" fill="{colour}">{fluid}</text>')
    legend = ["open: nonlinear"]
    if any(r["sides"] == "periodic" for r in rows):
        legend.append("squares, dashed:")
        legend.append("laterally periodic")
    for k, text in enumerate(legend):
        svg.append(f'<text x="{w - right + 10}" y="{top + 16 + 18 * (len(shown) + k) + 10}">{text}</text>')
    return "\n".join(svg + ["</svg>"]) + "\n"


def main(out):
    out = pathlib.Path(out)
    rows = []
    for fluid in ("air", "ethanol", "water_ph4", "alkaline_water_ph9"):
        for f in sorted((out / fluid).glob("bender_*.json")):
            if f.stat().st_size == 0:  # a test that failed or is still running printed nothing
                print(f"tabulate: {f} is empty, left out", file=sys.stderr)
                continue
            sides = "periodic" if f.stem.endswith("_periodic") else "walls"
            rows.append(row(fluid, sides, json.loads(f.read_text())))
    rows.sort(key=lambda r: (r["fluid"], r["sides"] != "walls", r["vertical_stress_kpa"]))
    # A hold point below the stress the preparation already reached is the same state as the
    # next one (air: the preparation ends near 10 kPa), and two holds can be steps apart when a
    # burst of force reaches the bottom wall (the stop waits for both walls): after the relaxation
    # before the test they are one state (sigma'z within 0.1 %, e within 1e-4); keep it once.
    unique = []
    for r in rows:
        if unique and unique[-1]["fluid"] == r["fluid"] and unique[-1]["sides"] == r["sides"] and \
                abs(unique[-1]["vertical_stress_kpa"] - r["vertical_stress_kpa"]) <= 1e-3 * r["vertical_stress_kpa"] and \
                abs(unique[-1]["void_ratio"] - r["void_ratio"]) <= 1e-4:
            continue
        unique.append(r)
    rows = unique
    if not rows:
        sys.exit(f"tabulate: no bender_*.json results under {out}/<fluid>/: every fluid failed (see its .log)")
    with open(out / "chapter4.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    lines = [*markdown_table(rows, list(rows[0])), "", *separated_levels(rows)]
    (out / "chapter4.md").write_text("\n".join(lines) + "\n")
    (out / "chapter4_vs_stress.svg").write_text(vs_stress_svg(rows))
    print("\n".join(lines))


if __name__ == "__main__":
    main(sys.argv[1])
