#!/usr/bin/env bash
# A specimen made tall by stacking against one prepared tall in one piece (issue #6, specimen
# size): prepares the 20-rod square specimen and the 80-rod specimen 4x taller than wide (both
# water pH 4, loaded to 20 kPa; benderlab compress, both at once on 2 cores), then runs the
# virtual bender test on the 20-rod specimen, on 4 stacked copies of it and on the tall one
# (benderlab bender --json). Writes OUT/<case>.json and each run's folder; prints one line per case.
#   experiments/tall_specimen/run_tall_vs_stacked.sh OUT [path/to/benderlab]
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:?usage: run_tall_vs_stacked.sh OUT [benderlab]}
benderlab=${2:-build/cli/benderlab}
mkdir -p "$out"

prepare() {
  local scene=$1
  /usr/bin/time -f "$scene: compress %e s" "$benderlab" compress "experiments/tall_specimen/$scene.toml" \
    --output "$out/$scene" > "$out/$scene.compress.txt" 2> "$out/$scene.log"
  tail -1 "$out/$scene.log" >&2
}
prepare water_ph4_20_rods & prepare water_ph4_80_rods_tall & wait

bender() {
  local case=$1 snapshot=$2
  shift 2
  /usr/bin/time -f "$case: bender %e s" "$benderlab" bender "$snapshot" --json --output "$out/$case" "$@" \
    > "$out/$case.json" 2> "$out/$case.log"
  tail -1 "$out/$case.log" >&2
}
bender single "$out/water_ph4_20_rods/snapshot_load_1_20kPa.h5" &
bender tall "$out/water_ph4_80_rods_tall/snapshot_load_1_20kPa.h5" &
wait
bender stacked_4 "$out/water_ph4_20_rods/snapshot_load_1_20kPa.h5" --stack 4
python3 - "$out" <<'PY'
import json, pathlib, sys
out = pathlib.Path(sys.argv[1])
methods = ("first_deflection", "first_bump", "first_zero_crossing", "cross_correlation_global")
def vs(doc, method):
    v = doc["methods"][method]["arrival_fit"]["vs_m_s"]
    return "n/a" if v is None else f"{v:.1f}"
print("| case | rods | vertical stress (kPa) | void ratio | L/lambda received | " +
      " | ".join(f"{m} Vs (m/s)" for m in methods) + " |")
print("|" + "---|" * (5 + len(methods)))
for case in ("single", "stacked_4", "tall"):
    d = json.loads((out / f"{case}.json").read_text())
    s = d["specimen"]
    print(f"| {case} | {s['rods']:.0f} | {s['vertical_stress_pa'] / 1e3:.1f} | {s['void_ratio']:.3f} | "
          f"{d['l_over_lambda']['received']:.2f} | " + " | ".join(vs(d, m) for m in methods) + " |")
PY
