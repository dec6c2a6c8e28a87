#!/usr/bin/env bash
# Thesis Simulations 1-4 (Table 3.2) on smaller specimens, and the rate check (issue #5): each
# simulation_*.toml of this folder is run with RODS rods (default 40) instead of 300 and one
# thread, at the thesis wall step (1.6e-11 m per step) and, for water pH 4, also at half of it;
# tabulate_study.py then writes OUT/study.md: e0, Cc and Cs per leg, edge-to-face contacts at the
# leg ends, and e at common stresses for the two rates. A fluid whose run fails (a stage at its
# step cap) is reported and left out.
#   experiments/compression/run_reduced_study.sh OUT [path/to/benderlab]     (RODS=40 JOBS=2)
# SIMULATIONS="simulation_1_air simulation_3_water_ph4" runs only those (default: all four and
# the half-rate run, which is named simulation_3_water_ph4_half_rate); the table covers every run
# whose results are in OUT, so a simulation can be added to an earlier run's OUT.
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:?usage: run_reduced_study.sh OUT [benderlab]}
benderlab=${2:-build/cli/benderlab}
rods=${RODS:-40}
jobs=${JOBS:-2}
mkdir -p "$out"

# The scene with `rods` rods and one thread; a second argument replaces the wall step.
reduced_scene() {
  local source=$1 wall_step=${2:-}
  sed -e "s/^rods = 300/rods = $rods/" -e "s/^threads = 2/threads = 1/" \
      -e "s/^title = \"\(.*\)\"/title = \"\1, $rods rods${wall_step:+, wall step $wall_step m}\"/" \
      ${wall_step:+-e "s/^wall_step_m = .*/wall_step_m = $wall_step/"} "$source"
}

run_one() {
  local name=$1
  if "$benderlab" compress "$out/$name.toml" --output "$out/$name" --json > "$out/$name.json" 2> "$out/$name.log"; then
    echo "study: $name done" >&2
  else
    echo "study: $name FAILED (see $out/$name.log)" >&2
  fi
}

names=()
for source in experiments/compression/simulation_*.toml; do
  name=$(basename "$source" .toml)
  if [ -n "${SIMULATIONS:-}" ] && [[ " $SIMULATIONS " != *" $name "* ]]; then continue; fi
  reduced_scene "$source" > "$out/$name.toml"
  names+=("$name")
done
half_rate=simulation_3_water_ph4_half_rate
if [ -z "${SIMULATIONS:-}" ] || [[ " $SIMULATIONS " == *" $half_rate "* ]]; then
  reduced_scene experiments/compression/simulation_3_water_ph4.toml 0.8e-11 > "$out/$half_rate.toml"
  names+=("$half_rate")
fi

running=0
for name in "${names[@]}"; do
  run_one "$name" &
  running=$((running + 1))
  if ((running >= jobs)); then wait -n; running=$((running - 1)); fi
done
wait
python3 experiments/compression/tabulate_study.py "$out"
