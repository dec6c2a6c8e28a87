#!/usr/bin/env bash
# Thesis Appendix B 8.3 on 40-rod specimens (issue #5): the friction coefficient (Figure B10:
# mu = 0.3, 1, 10, 100 at kCoul 0.4 N/m, range R), the range at constant F_max = kCoul x range
# (Figure B11: 0.4 N/m x R, 0.2 x 2R, 0.1333 x 3R, mu 100) and at constant kCoul (Figure B12:
# 0.4 N/m x R, 2R, 3R, mu 100), each from base_rods.toml; tabulate_sensitivity.py writes
# OUT/sensitivity.md (e0, Cc, Cs per case). A case whose run fails is reported and left out.
#   experiments/sensitivity/run_sensitivity.sh OUT [path/to/benderlab]     (JOBS=2)
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:?usage: run_sensitivity.sh OUT [benderlab]}
benderlab=${2:-build/cli/benderlab}
jobs=${JOBS:-2}
mkdir -p "$out"
base=experiments/sensitivity/base_rods.toml

# variant NAME MU KCOUL RANGE: the base scene with these values.
variant() {
  sed -e "s/^friction_coefficient = .*/friction_coefficient = $2/" \
      -e "s/^stiffness_n_m = .*/stiffness_n_m = $3/" -e "s/^range_m = .*/range_m = $4/" \
      -e "s/^title = .*/title = \"$1: mu $2, kCoul $3 N\/m, range $4 m\"/" "$base" > "$out/$1.toml"
}
variant mu_0.3 0.3 0.4 0.5e-6
variant mu_1 1.0 0.4 0.5e-6
variant mu_10 10.0 0.4 0.5e-6
variant mu_100 100.0 0.4 0.5e-6          # also range R in both range series
variant fmax_range_2R 100.0 0.2 1.0e-6
variant fmax_range_3R 100.0 0.133333333333333 1.5e-6
variant kcoul_range_2R 100.0 0.4 1.0e-6
variant kcoul_range_3R 100.0 0.4 1.5e-6

run_one() {
  if "$benderlab" compress "$out/$1.toml" --output "$out/$1" --json > "$out/$1.json" 2> "$out/$1.log"; then
    echo "sensitivity: $1 done" >&2
  else
    echo "sensitivity: $1 FAILED (see $out/$1.log)" >&2
    rm -f "$out/$1.json"
  fi
}
running=0
for scene in "$out"/*.toml; do
  run_one "$(basename "$scene" .toml)" &
  running=$((running + 1))
  if ((running >= jobs)); then wait -n; running=$((running - 1)); fi
done
wait
python3 experiments/sensitivity/tabulate_sensitivity.py "$out"
