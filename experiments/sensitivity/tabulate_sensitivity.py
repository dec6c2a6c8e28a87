#!/usr/bin/env python3
"""Tables of the Appendix B 8.3 sensitivity runs (run_sensitivity.sh): e0, Cc on the load, Cs on
the unload, per case, grouped as the thesis' Figures B10-B12. Writes OUT/sensitivity.md."""
import json
import pathlib
import sys

GROUPS = [
    ("Friction coefficient (Figure B10; kCoul 0.4 N/m, range R)", ["mu_0.3", "mu_1", "mu_10", "mu_100"]),
    ("Range at constant F_max = 0.2 uN (Figure B11; mu 100)", ["mu_100", "fmax_range_2R", "fmax_range_3R"]),
    ("Range at constant kCoul = 0.4 N/m (Figure B12; mu 100)", ["mu_100", "kcoul_range_2R", "kcoul_range_3R"]),
]


def row(out, name):
    path = out / f"{name}.json"
    try:
        run = json.loads(path.read_text())
    except (OSError, ValueError):  # no file, or an empty one: the run failed or has not finished
        return f"| {name} | no result (see {name}.log) | | | | |"
    fits = {f["index"]: f for f in run["fits"]}

    def value(index):
        f = fits.get(index)
        return "-" if f is None or f["value"] is None else f"{f['value']:.4f}"

    return (f"| {name} | {run['initial_void_ratio']:.4f} | {value('Cc')} | {value('Cs')} | {run['steps']} "
            f"| {run['run_time_s']:.0f} |")


def main():
    out = pathlib.Path(sys.argv[1])
    lines = []
    for title, names in GROUPS:
        lines += [f"### {title}", "", "| case | e0 | Cc (load to 100 kPa) | Cs (unload to 10 kPa) | steps | run time (s) |",
                  "|---|---|---|---|---|---|"]
        lines += [row(out, n) for n in names] + [""]
    text = "\n".join(lines)
    (out / "sensitivity.md").write_text(text + "\n")
    print(text)


if __name__ == "__main__":
    main()
