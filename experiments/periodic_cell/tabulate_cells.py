#!/usr/bin/env python3
"""Tables of periodic cell runs (`benderlab cell`, run_table_b3.sh) from their CSV files: the state at
the end of each stage, e at common spring energies and vertical stresses in the 1-D stage (thesis
Figure B9), and the rate check (uncharged against uncharged_half_rate). Writes OUT/table_b3.md."""
import csv
import pathlib
import sys

ENERGIES_J = [1e5, 3e5, 1e6]
STRESSES_PA = [5e3, 10e3, 20e3]


def read(path):
    with path.open() as f:
        return [{k: (v if k == "stage" else float(v)) for k, v in r.items()} for r in csv.DictReader(f)]


def last(rows, stage):
    return [r for r in rows if r["stage"] == stage][-1]


def at(rows, key, value):
    """e where `key` first reaches `value` in the 1-D stage (linear between records), or None."""
    one_d = [r for r in rows if r["stage"] in ("relaxation", "oedometer")]
    for a, b in zip(one_d, one_d[1:]):
        if a[key] <= value <= b[key] and b[key] > a[key]:
            return a["void_ratio"] + (value - a[key]) / (b[key] - a[key]) * (b["void_ratio"] - a["void_ratio"])
    return None


def fmt(x, digits=4):
    return "-" if x is None else f"{x:.{digits}g}"


def main():
    out = pathlib.Path(sys.argv[1])
    runs = {p.stem: read(p) for p in sorted(out.glob("*.csv"))}
    lines = ["| scene | transition: steps | e | contacts / sphere | relaxed: e | contacts / sphere | "
             "long-range / sphere | spring energy (J) | mean stress (Pa) | 1-D end: e | sigma_zz (Pa) | "
             "K0 = sigma_xx / sigma_zz | spring energy (J) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for name, rows in runs.items():
        t, r, e = last(rows, "isotropic_compression"), last(rows, "relaxation"), last(rows, "oedometer")
        mean = (r["stress_xx_pa"] + r["stress_yy_pa"] + r["stress_zz_pa"]) / 3
        k0 = 0.5 * (e["stress_xx_pa"] + e["stress_yy_pa"]) / e["stress_zz_pa"]
        lines.append(f"| {name} | {int(t['step'])} | {t['void_ratio']:.4f} | {t['contacts_per_sphere']:.2f} | "
                     f"{r['void_ratio']:.4f} | {r['contacts_per_sphere']:.2f} | {r['long_range_per_sphere']:.2f} | "
                     f"{fmt(r['spring_energy_j'], 5)} | {fmt(mean)} | {e['void_ratio']:.4f} | "
                     f"{fmt(e['stress_zz_pa'])} | {k0:.3f} | {fmt(e['spring_energy_j'])} |")
    lines += ["", "Void ratio in the 1-D stage where the spring energy, or sigma_zz, first reaches a value:", "",
              "| scene | " + " | ".join(f"e at {v:.0e} J" for v in ENERGIES_J) + " | "
              + " | ".join(f"e at sigma_zz {v / 1e3:g} kPa" for v in STRESSES_PA) + " |",
              "|---|" + "---|" * (len(ENERGIES_J) + len(STRESSES_PA))]
    for name, rows in runs.items():
        cells = [fmt(at(rows, "spring_energy_j", v)) for v in ENERGIES_J]
        cells += [fmt(at(rows, "stress_zz_pa", v)) for v in STRESSES_PA]
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    if "uncharged" in runs and "uncharged_half_rate" in runs:
        lines += ["", "Rate check (uncharged, both strain rates halved): |delta e| at common sigma_zz: " + ", ".join(
            f"{v / 1e3:g} kPa {fmt(abs(at(runs['uncharged'], 'stress_zz_pa', v) - at(runs['uncharged_half_rate'], 'stress_zz_pa', v)), 2)}"
            if at(runs['uncharged'], 'stress_zz_pa', v) is not None and at(runs['uncharged_half_rate'], 'stress_zz_pa', v) is not None
            else f"{v / 1e3:g} kPa -" for v in STRESSES_PA)]
    text = "\n".join(lines)
    (out / "table_b3.md").write_text(text + "\n")
    print(text)


if __name__ == "__main__":
    main()
