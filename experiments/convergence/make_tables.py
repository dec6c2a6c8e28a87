#!/usr/bin/python3
"""Tables and figure of the convergence study (experiments/convergence/Snakefile).

    /usr/bin/python3 experiments/convergence/make_tables.py OUT

reads OUT/tests/*.json, OUT/checks/*.json (benderlab bender --json), OUT/compress/*.json and the
wall times in OUT/benchmarks/*.tsv, and writes OUT/convergence.csv (one row per test),
OUT/convergence.md (the tables of docs/virtual-bender-test.md) and OUT/convergence.png (Vs0
against 1 / height with the extrapolation to an infinitely tall specimen).
Vs at L -> infinity: least squares of Vs0 = V_inf + a / H over every test of the height series
(one point per seed and height, so the seeds' spread is in the residuals); its 95 % interval
from Student's t with n - 2 degrees of freedom. The same for the static probe's sqrt(G / rho).
Each specimen relaxes to its own stress below the 20 kPa it was loaded to, so the tables also give
the stress exponent n of Vs = A (sigma'z / 20 kPa)^n (least squares of log Vs on log sigma'z and
1 / H) and every Vs0 at 20 kPa, Vs0 (20 kPa / sigma'z)^n, with its extrapolation; and Vs0 refitted
from the test's own long-wave points with k^2 = a1 w^2 alone (no a2 w^4 term), a check on the
quadratic term.
"""
import csv
import glob
import json
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy import stats  # noqa: E402

HEIGHT_SERIES = ["h075", "h150", "h225", "h300"]
WIDE = "h150_wide"


def wall_time(out, kind, key):
    path = os.path.join(out, "benchmarks", f"{kind}_{key}.tsv")
    if not os.path.exists(path):
        return float("nan")
    with open(path) as f:
        return float(next(csv.DictReader(f, delimiter="\t"))["s"])


def size_um(doc):
    for note in doc["notes"]:
        m = re.match(r"specimen ([0-9.e+]+) x ([0-9.e+]+) um", note)
        if m:
            return float(m.group(1)), float(m.group(2))
    return float("nan"), float("nan")


def linear_refit(doc):
    """Vs0 = 1 / sqrt(a1) of k^2 = a1 w^2 (least squares through 0) over the long-wave fit's points."""
    points = [p for p in (doc["dispersion"] or {}).get("points", []) if p["in_long_wave_fit"]]
    w = np.array([2 * math.pi * p["frequency_hz"] for p in points])
    k = np.array([p["wavenumber_rad_m"] for p in points])
    if len(w) == 0:
        return float("nan")
    a1 = np.sum(k**2 * w**2) / np.sum(w**4)
    return 1.0 / math.sqrt(a1) if a1 > 0 else float("nan")


def row_of(doc, name, seed, out, kind="test"):
    h = doc["headline"]
    width, height = size_um(doc)
    probe = doc["static_probe"] or {}
    key = f"{name}_s{seed}"
    specimen_s = wall_time(out, "specimen", key) if kind == "test" else float("nan")
    return {
        "name": name,
        "seed": seed,
        "rods": doc["specimen"]["rods"],
        "width_um": width,
        "height_um": height,
        "vertical_stress_kpa": doc["specimen"]["vertical_stress_pa"] / 1e3,
        "void_ratio": doc["specimen"]["void_ratio"],
        "vs0_m_s": h["vs_m_s"] if h["vs_m_s"] is not None else float("nan"),
        "ci_low_m_s": h["vs_ci95_m_s"][0] if h["vs_ci95_m_s"][0] is not None else float("nan"),
        "ci_high_m_s": h["vs_ci95_m_s"][1] if h["vs_ci95_m_s"][1] is not None else float("nan"),
        "points": doc["dispersion"]["long_wave"]["points"] if doc["dispersion"] else 0,
        "vs0_a1_only_m_s": linear_refit(doc),
        "flags": " ".join(h["flags"] + (["not_relaxed"] if any("NOT relaxed" in n for n in doc["notes"]) else [])),
        "static_vs_m_s": probe.get("vs_m_s") or float("nan"),
        "g0_mpa": (h["g0_pa"] or float("nan")) / 1e6,
        "first_deflection_m_s": doc["methods"]["first_deflection"]["arrival_fit"]["vs_m_s"] or float("nan"),
        "cross_correlation_m_s": doc["methods"]["cross_correlation_global"]["arrival_fit"]["vs_m_s"] or float("nan"),
        "time_step_s": doc["time_step_s"],
        "steps": doc["steps_per_run"],
        "dynamics": doc.get("dynamics", ""),
        "specimen_wall_s": specimen_s,
        "test_wall_s": wall_time(out, kind, key),
    }


def read_all(out, folder, kind):
    rows = []
    for path in sorted(glob.glob(os.path.join(out, folder, "*.json"))):
        name, seed = re.match(r"(.+)_s(\d+)\.json", os.path.basename(path)).groups()
        try:
            with open(path) as f:
                doc = json.load(f)
        except json.JSONDecodeError:  # a job still running (tables of a study under way)
            print(f"make_tables: {path} is not complete, left out", file=sys.stderr)
            continue
        rows.append(row_of(doc, name, int(seed), out, kind=kind))
    return rows


def load(out):
    return read_all(out, "tests", "test"), read_all(out, "checks", "check")


def fmt(v, digits=3):
    return "-" if v is None or (isinstance(v, float) and not math.isfinite(v)) else f"{v:.{digits}g}"


def upper(v):
    """An interval's upper end; an unbounded one (null in the JSON) as "inf"."""
    return "inf" if not math.isfinite(v) else fmt(v)


def measured(r):
    """A test whose headline is a long-wave fit (not the time-domain fallback)."""
    return math.isfinite(r["vs0_m_s"]) and "headline_from_time_domain" not in r["flags"]


def extrapolate(rows, key="vs0_m_s"):
    series = [r for r in rows if r["name"] in HEIGHT_SERIES and measured(r) and math.isfinite(r[key])]
    x = np.array([1.0 / r["height_um"] for r in series])
    y = np.array([r[key] for r in series])
    fit = stats.linregress(x, y)
    t = stats.t.ppf(0.975, len(series) - 2)
    return {"v_inf": fit.intercept, "half_width": t * fit.intercept_stderr, "slope": fit.slope, "n": len(series)}


def stress_exponent(rows, key):
    """n and its 95 % half-width from log Vs = c + n log(sigma / 20 kPa) + b / H (least squares)."""
    series = [r for r in rows if measured(r) and math.isfinite(r[key])]
    a = np.array([[1.0, math.log(r["vertical_stress_kpa"] / 20.0), 1.0 / r["height_um"]] for r in series])
    y = np.array([math.log(r[key]) for r in series])
    coef, *_ = np.linalg.lstsq(a, y, rcond=None)
    dof = len(series) - 3
    residual = y - a @ coef
    cov = np.linalg.inv(a.T @ a) * (residual @ residual) / dof
    return coef[1], stats.t.ppf(0.975, dof) * math.sqrt(cov[1, 1]), len(series)


def interval_text(e):
    return f"{e['v_inf']:.3g} m/s, 95 % {e['v_inf'] - e['half_width']:.3g}-{e['v_inf'] + e['half_width']:.3g}"


def main(out):
    rows, checks = load(out)
    inf = extrapolate(rows)
    n_static, n_static_hw, n_static_tests = stress_exponent(rows, "static_vs_m_s")
    for r in rows + checks:
        r["vs0_at_20kpa_m_s"] = r["vs0_m_s"] * (20.0 / r["vertical_stress_kpa"]) ** n_static
    with open(os.path.join(out, "convergence.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        writer.writeheader()
        writer.writerows(rows + checks)
    lines = ["# Convergence of the virtual bender test: water pH 4, 20 kPa", ""]
    lines += ["## Every test", "",
              "| specimen | seed | size (um) | sigma'z (kPa) | e | Vs0 (m/s) | 95 % | points | a1 only | "
              "static sqrt(G/rho) | Vs0 at 20 kPa | first deflection | cross-corr. | flags | "
              "wall time specimen + test (s) |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['name']} | {r['seed']} | {fmt(r['width_um'])} x {fmt(r['height_um'])} | "
                     f"{fmt(r['vertical_stress_kpa'])} | {fmt(r['void_ratio'])} | {fmt(r['vs0_m_s'])} | "
                     f"{fmt(r['ci_low_m_s'])}-{upper(r['ci_high_m_s'])} | {r['points']} | {fmt(r['vs0_a1_only_m_s'])} | "
                     f"{fmt(r['static_vs_m_s'])} | {fmt(r['vs0_at_20kpa_m_s'])} | "
                     f"{fmt(r['first_deflection_m_s'])} | {fmt(r['cross_correlation_m_s'])} | {r['flags'] or '-'} | "
                     f"{fmt(r['specimen_wall_s'], 4)} + {fmt(r['test_wall_s'], 4)} |")
    at_20 = extrapolate(rows, "vs0_at_20kpa_m_s")
    static_inf = extrapolate(rows, "static_vs_m_s")
    a1_inf = extrapolate(rows, "vs0_a1_only_m_s")
    lines += ["", "## Per height: seed spread, interval, bias against the extrapolation, and run time", "",
              f"Vs at L -> infinity: **{interval_text(inf)}** (Vs0 = V_inf + a / H over {inf['n']} tests, a = "
              f"{inf['slope']:.3g} m^2/s; a test without a long-wave fit is left out of this and the table below).",
              "",
              f"Stress exponent of the static sqrt(G/rho): n = {n_static:.3g} +- {n_static_hw:.2g} (95 %, "
              f"{n_static_tests} tests, log Vs on log sigma'z and 1 / H). At 20 kPa, Vs0 (20 kPa / sigma'z)^n: "
              f"V_inf {interval_text(at_20)}. The static probe's own: V_inf {interval_text(static_inf)}; "
              f"the a1-only refit's: {interval_text(a1_inf)}.", "",
              "| specimen | height (um) | Vs0 mean (m/s) | seed SD (m/s) | mean 95 % half-width (m/s) | "
              "bias vs V_inf (%) | static sqrt(G/rho) mean | at 20 kPa: mean, seed SD | "
              "wall time per seed, specimen + test (s) |",
              "|---|---|---|---|---|---|---|---|---|"]
    for name in HEIGHT_SERIES + [WIDE]:
        group = [r for r in rows if r["name"] == name and measured(r)]
        if not group:
            continue
        vs = np.array([r["vs0_m_s"] for r in group])
        half = np.array([0.5 * (r["ci_high_m_s"] - r["ci_low_m_s"]) for r in group])
        lines.append(f"| {name} | {fmt(np.mean([r['height_um'] for r in group]))} | {fmt(np.nanmean(vs))} | "
                     f"{fmt(np.nanstd(vs, ddof=1))} | {fmt(np.nanmean(half))} | "
                     f"{fmt(100 * (np.nanmean(vs) / inf['v_inf'] - 1))} | "
                     f"{fmt(np.nanmean([r['static_vs_m_s'] for r in group]))} | "
                     f"{fmt(np.nanmean([r['vs0_at_20kpa_m_s'] for r in group]))}, "
                     f"{fmt(np.nanstd([r['vs0_at_20kpa_m_s'] for r in group], ddof=1))} | "
                     f"{fmt(np.mean([r['specimen_wall_s'] for r in group]), 4)} + "
                     f"{fmt(np.mean([r['test_wall_s'] for r in group]), 4)} |")
    narrow = [r["vs0_m_s"] for r in rows if r["name"] == "h150" and measured(r)]
    wide = [r["vs0_m_s"] for r in rows if r["name"] == WIDE and measured(r)]
    if len(narrow) > 1 and len(wide) > 1:
        welch = stats.ttest_ind(narrow, wide, equal_var=False)
        narrow20 = [r["vs0_at_20kpa_m_s"] for r in rows if r["name"] == "h150" and measured(r)]
        wide20 = [r["vs0_at_20kpa_m_s"] for r in rows if r["name"] == WIDE and measured(r)]
        welch20 = stats.ttest_ind(narrow20, wide20, equal_var=False)
        lines += ["", f"Width check at h150: 2.7 rod lengths wide {np.mean(narrow):.3g} m/s, 5.4 wide "
                      f"{np.mean(wide):.3g} m/s (Welch t-test p = {welch.pvalue:.2g}); at 20 kPa "
                      f"{np.mean(narrow20):.3g} and {np.mean(wide20):.3g} m/s (p = {welch20.pvalue:.2g})."]
    if checks:
        base = {r["seed"]: r for r in rows if r["name"] == "h150"}
        lines += ["", "## Checks on the h150 specimens", "",
                  "| check | seed | Vs0 (m/s) | 95 % | the same test as reported (m/s) | difference (%) | wall time (s) |",
                  "|---|---|---|---|---|---|---|"]
        for r in checks:
            b = base.get(r["seed"])
            ref = b["vs0_m_s"] if b else float("nan")
            lines.append(f"| {r['name']} | {r['seed']} | {fmt(r['vs0_m_s'])} | {fmt(r['ci_low_m_s'])}-"
                         f"{upper(r['ci_high_m_s'])} | {fmt(ref)} | {fmt(100 * (r['vs0_m_s'] / ref - 1))} | "
                         f"{fmt(r['test_wall_s'], 4)} |")
    with open(os.path.join(out, "convergence.md"), "w") as f:
        f.write("\n".join(lines) + "\n")

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for name, marker in zip(HEIGHT_SERIES + [WIDE], "ooooD"):
        group = [r for r in rows if r["name"] == name and measured(r)]
        x = [1e3 / r["height_um"] for r in group]
        y = [r["vs0_m_s"] for r in group]
        err = [[r["vs0_m_s"] - r["ci_low_m_s"] for r in group], [r["ci_high_m_s"] - r["vs0_m_s"] for r in group]]
        ax.errorbar(x, y, yerr=err, fmt=marker, capsize=3, label=None if name != WIDE else "twice as wide",
                    color="C1" if name == WIDE else "C0")
        ax.plot(x, [r["static_vs_m_s"] for r in group], "x", color="C2",
                label="static probe sqrt(G/rho)" if name == HEIGHT_SERIES[0] else None)
    xs = np.linspace(0.0, 1e3 / 60.0, 50)
    ax.plot(xs, inf["v_inf"] + inf["slope"] * xs / 1e3, "-", color="C0", label="Vs0 = V_inf + a / H")
    ax.errorbar([0.0], [inf["v_inf"]], yerr=[[inf["half_width"]], [inf["half_width"]]], fmt="s", color="k",
                capsize=4, label=f"V_inf {inf['v_inf']:.3g} m/s (95 %)")
    ax.set_xlabel("1 / height (1/mm)")
    ax.set_ylabel("Vs0 (m/s)")
    ax.set_title("water pH 4, 20 kPa: Vs0 from the dispersion, three seeds per height")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "convergence.png"), dpi=110)


if __name__ == "__main__":
    main(sys.argv[1])
