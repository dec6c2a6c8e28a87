#!/usr/bin/env bash
# The Chapter 4 study (issue #6): for each pore fluid, prepare and load a 60-rod specimen with
# hold points (benderlab compress), run the virtual bender test at each hold and at the load's end
# (benderlab bender --json), and tabulate Vs, G0 with bulk and effective density, the static
# mean-field G and the packing measures (tabulate.py) into OUT/chapter4.md and OUT/chapter4.csv,
# with how many well-separated stress levels each fluid got. Two fluids run at a time (2 cores).
# Measured 2026-12-17 (Intel VM, one thread per fluid): air 750 s, ethanol 701 s, water pH 4
# 757 s (25 tests each), alkaline 3,086 s (6 tests): about 65 min with alkaline beside the rest.
#   experiments/chapter4/run_chapter4.sh OUT [path/to/benderlab]
# FLUIDS="alkaline_water_ph9" runs only those (default: all four); the table covers every fluid
# whose results are in OUT, so a fluid can be added to an earlier run's OUT. SIZE=300_rods takes
# the thesis-size scenes FLUID_300_rods.toml instead (fluids without one are left out; give it
# another OUT; about 80 min per fluid on one core, measured with other runs beside them).
# PERIODIC=1 also tests each level laterally periodic (`bender --laterally-periodic`: the side
# walls taken away, x periodic, plus the static shear probe), into bender_LEVEL_periodic.json.
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:?usage: run_chapter4.sh OUT [benderlab]}
benderlab=${2:-build/cli/benderlab}
mkdir -p "$out"

permittivity() {
  case "$1" in
    air) echo 1 ;;
    ethanol) echo 24 ;;
    *) echo 80 ;;
  esac
}

scene_of() { echo "experiments/chapter4/$1${SIZE:+_$SIZE}.toml"; }

one_fluid() {
  local fluid=$1 dir="$out/$1"
  # (set -e does not act inside a function called from ||: each failure returns by hand)
  "$benderlab" compress "$(scene_of "$fluid")" --output "$dir" > "$out/$fluid.compress.txt" \
    2> "$out/$fluid.log" || return 1
  for snapshot in "$dir"/snapshot_hold_*kPa.h5 "$dir"/snapshot_load_1_*kPa.h5; do
    [[ -e $snapshot ]] || continue # an unmatched pattern (no such hold)
    local name
    name=$(basename "$snapshot" .h5)
    local test="$dir/bender_${name#snapshot_}"
    "$benderlab" bender "$snapshot" --permittivity "$(permittivity "$fluid")" --json \
      --output "$test" > "$test.json" 2>> "$out/$fluid.log" || return 1
    if [[ ${PERIODIC:-} == 1 ]]; then
      "$benderlab" bender "$snapshot" --laterally-periodic --permittivity "$(permittivity "$fluid")" --json \
        --output "${test}_periodic" > "${test}_periodic.json" 2>> "$out/$fluid.log" || return 1
    fi
  done
  echo "chapter4: $fluid done" >&2
}

# A fluid whose preparation fails (a stage reaching its step cap) is reported and left out.
try_fluid() {
  rm -rf "${out:?}/$1"
  one_fluid "$1" || echo "chapter4: $1 FAILED (see $out/$1.log)" >&2
}
fluids=()
for fluid in air ethanol water_ph4 alkaline_water_ph9; do
  [[ -z ${FLUIDS:-} || " $FLUIDS " == *" $fluid "* ]] || continue
  if [[ -e $(scene_of "$fluid") ]]; then fluids+=("$fluid"); else echo "chapter4: no $(scene_of "$fluid"), $fluid left out" >&2; fi
done
(( ${#fluids[@]} > 0 )) || { echo "chapter4: no fluid to run (FLUIDS='${FLUIDS:-}', SIZE='${SIZE:-}')" >&2; exit 1; }
for ((k = 0; k < ${#fluids[@]}; k += 2)); do # two at a time (2 cores)
  try_fluid "${fluids[k]}" &
  if (( k + 1 < ${#fluids[@]} )); then try_fluid "${fluids[k + 1]}" & fi
  wait
done
python3 experiments/chapter4/tabulate.py "$out"
