#!/usr/bin/env bash
# Side by side with LAMMPS on the same plain granular work (bench/peers/README.md):
# the same dense pseudo-2-D packing (make_packing.py, seed 1), linear spring-dashpot with
# tangential history, no charges, bonds, gravity or walls, one core, one thread.
#
#   bench/peers/compare_lammps.sh BUILD_DIR
#
# For N = 5700 and 57000 it writes the packing, runs LAMMPS (lammps_granular.in) and
# BUILD_DIR/bench/benderlab_granular on it (with LAMMPS's time step), and prints particle-steps
# per second of both and their ratio: of the best runs, and the median of the ratios within each
# turn (one run of each program, back to back).  LAMMPS's rate is N * steps / "Loop time" (the
# timed loop only, setup excluded); benderlab_granular prints its own
# `particle_steps_per_second <value>`.
#
# Environment (all optional):
#   CASES="5700:14000 57000:1200"  N:steps pairs (>= 5 s of LAMMPS loop time each here)
#   REPEATS=3      turns per case (LAMMPS, then benderlab); the machine is shared, so the spread
#                  is printed, with the best run of each and the ratio per turn
#   WORK_DIR=DIR   keep packings and logs in DIR instead of a temporary folder, and reuse the
#                  packings found there (made by the same make_packing.py, same N and seed)
#   LMP=lmp        the LAMMPS executable
#   TIME_STEP_S=DT time step (default 0.02 tc of two mean spheres, 5.19190602432836e-11 s): LAMMPS
#                  gets it as -var time_step_s, benderlab as --time-step; the script warns when
#                  benderlab reports another `time_step_s`
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)

if [[ $# -gt 1 || ${1:-} == -h || ${1:-} == --help ]]; then
  echo "usage: $0 BUILD_DIR   (BUILD_DIR/bench/benderlab_granular is the benderlab program)" >&2
  exit 2
fi
build_dir=${1:-$repo/build}
cases=${CASES:-"5700:14000 57000:1200"}
repeats=${REPEATS:-3}
lmp=${LMP:-lmp}
seed=1

if ! command -v "$lmp" >/dev/null 2>&1; then
  echo "error: LAMMPS ('$lmp') not found: apt-get install lammps (Debian 12: 20220106 = 29 Sep 2021 update 2)" >&2
  exit 1
fi
command -v python3 >/dev/null 2>&1 || { echo "error: python3 not found: apt-get install python3" >&2; exit 1; }
[[ $repeats =~ ^[1-9][0-9]*$ ]] || { echo "error: REPEATS must be a positive integer" >&2; exit 2; }

bender="$build_dir/bench/benderlab_granular"
have_bender=0
[[ -x $bender ]] && have_bender=1

if [[ -n ${WORK_DIR:-} ]]; then
  work=$WORK_DIR
  mkdir -p "$work"
else
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
fi

cores=$(getconf _NPROCESSORS_ONLN)  # before OMP_NUM_THREADS=1, which nproc would report
export OMP_NUM_THREADS=1

# (awk reads all of the help text: an early exit would kill lmp with SIGPIPE under pipefail)
lammps_version=$("$lmp" -h 2>/dev/null | awk '/^Large-scale Atomic/ && !done {sub(/.*Simulator - /, ""); print; done = 1}')
cpu=$(awk -F': ' '/^model name/ {print $2; exit}' /proc/cpuinfo)
echo "LAMMPS: $lmp ($lammps_version), serial, OMP_NUM_THREADS=1, no accelerator suffix"
echo "CPU: $cpu, $cores cores online; load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
if [[ $have_bender == 1 ]]; then
  echo "benderlab: $bender --threads 1 --time-step <LAMMPS's time step>"
else
  echo "benderlab: NOT FOUND ($bender does not exist or is not executable); LAMMPS only"
fi
echo "work folder: $work; best of $repeats runs per program and case"
echo

packer_sum=$(sha256sum "$here/make_packing.py" | cut -d' ' -f1)

rows=()
for case in $cases; do
  n=${case%%:*}
  steps=${case##*:}
  packing="$work/packing_N${n}_seed${seed}.csv"
  data="$work/packing_N${n}_seed${seed}.data"
  info="$work/packing_N${n}_seed${seed}.info"
  stamp="$packer_sum N=$n seed=$seed"
  if [[ -s $packing && -s $data && -s $info && -s $info.stamp && $(cat "$info.stamp") == "$stamp" ]]; then
    echo "N=$n: reusing the packing in $work"
  else
    echo "N=$n: making the packing (make_packing.py --count $n --seed $seed; pure Python, about 2 min for 57000)"
    python3 "$here/make_packing.py" --count "$n" --seed "$seed" --output "$packing" \
      --lammps-data "$data" --quiet > "$info"
    echo "$stamp" > "$info.stamp"
  fi
  mass_total=$(sed -n 's/.*total_mass_kg=\([^ ]*\).*/\1/p' "$info")
  echo "  packing: $(sed -e 's/^packing //' "$info")"

  # The two programs take turns (LAMMPS, benderlab, LAMMPS, ...), so that both meet the same
  # spells of a busy host; the best run of each counts.
  best_time=
  times=()
  best_rate=
  rates=()
  for ((r = 1; r <= repeats; r++)); do
    # ---- LAMMPS ----
    log="$work/lammps_N${n}_run${r}.log"
    if ! "$lmp" -nocite -screen none -log "$log" -in "$here/lammps_granular.in" \
        -var data "$data" -var steps "$steps" -var mass_total "$mass_total" \
        -var time_step_s "${TIME_STEP_S:-0}"; then
      echo "error: LAMMPS failed on N=$n; its log: $log" >&2
      grep -E '^(ERROR|MASS_CHECK)' "$log" >&2 || tail -5 "$log" >&2
      exit 1
    fi
    t=$(awk -v s="$steps" '$1 == "Loop" && $2 == "time" && $9 == s {print $4}' "$log")
    [[ -n $t ]] || { echo "error: no 'Loop time ... for $steps steps' in $log" >&2; exit 1; }
    times+=("$t")
    if [[ -z $best_time ]] || awk -v a="$t" -v b="$best_time" 'BEGIN {exit !(a < b)}'; then
      best_time=$t
      best_log=$log
    fi
    dt=$(sed -n 's/^PARAMETERS .*dt_s=\([^ ]*\).*/\1/p' "$log")

    # ---- benderlab ----
    [[ $have_bender == 1 ]] || continue
    out="$work/benderlab_N${n}_run${r}.txt"
    # the time step LAMMPS used, so that both integrate the same trajectory length
    if ! "$bender" --packing "$packing" --steps "$steps" --threads 1 --time-step "$dt" > "$out" 2>&1; then
      echo "error: benderlab_granular failed on N=$n; its output: $out" >&2
      tail -5 "$out" >&2
      exit 1
    fi
    rate=$(awk '$1 == "particle_steps_per_second" {print $2; exit}' "$out")
    [[ -n $rate ]] || { echo "error: no 'particle_steps_per_second <value>' line in $out" >&2; exit 1; }
    rates+=("$rate")
    if [[ -z $best_rate ]] || awk -v a="$rate" -v b="$best_rate" 'BEGIN {exit !(a > b)}'; then
      best_rate=$rate
      best_out=$out
    fi
  done

  lammps_rate=$(awk -v n="$n" -v s="$steps" -v t="$best_time" 'BEGIN {printf "%.4g", n * s / t}')
  lammps_ns=$(awk -v n="$n" -v s="$steps" -v t="$best_time" 'BEGIN {printf "%.4g", t / (n * s) * 1e9}')
  start=$(sed -n 's/^STATE_START //p' "$best_log")
  end=$(sed -n 's/^STATE_END //p' "$best_log")
  builds=$(awk '/^Neighbor list builds/ {print $NF}' "$best_log")
  pair_share=$(awk '$1 == "Pair" && $2 == "|" {print $NF; exit}' "$best_log")
  echo "  LAMMPS: loop times ${times[*]} s for $steps steps (dt $dt s); best: $lammps_rate particle-steps/s, $lammps_ns ns/particle-step"
  echo "  LAMMPS: neighbour list builds $builds, pair share of the loop ${pair_share} %"
  echo "  LAMMPS start: $start"
  echo "  LAMMPS end:   $end"

  bender_rate="n/a"
  ratio="n/a"
  median_ratio="n/a"
  if [[ $have_bender == 1 ]]; then
    bender_rate=$(awk -v x="$best_rate" 'BEGIN {printf "%.4g", x}')
    ratio=$(awk -v a="$best_rate" -v b="$lammps_rate" 'BEGIN {printf "%.3g", a / b}')
    # the ratio within each turn, whose two runs met about the same host: robust to slow drifts
    turn_ratios=()
    for ((r = 0; r < repeats; r++)); do
      turn_ratios+=("$(awk -v a="${rates[r]}" -v n="$n" -v s="$steps" -v t="${times[r]}" 'BEGIN {printf "%.3g", a * t / (n * s)}')")
    done
    median_ratio=$(printf '%s\n' "${turn_ratios[@]}" | sort -g | awk '{v[NR] = $1} END {printf "%.3g", NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}')
    echo "  benderlab/LAMMPS per turn: ${turn_ratios[*]}; median $median_ratio"
    echo "  benderlab: particle-steps/s ${rates[*]}; its other output (best run):"
    grep -v '^particle_steps_per_second' "$best_out" | sed 's/^/    /' || true
    bender_dt=$(awk '$1 == "time_step_s" {print $2; exit}' "$best_out")
    if [[ -n $bender_dt ]] && awk -v a="$bender_dt" -v b="$dt" 'BEGIN {d = a / b - 1; exit !(d > 1e-6 || d < -1e-6)}'; then
      echo "  WARNING: time steps differ: LAMMPS $dt s, benderlab $bender_dt s: not the same work per"
      echo "           step (neighbour rebuilds, contact changes); align them (TIME_STEP_S=$bender_dt for LAMMPS)"
    fi
  else
    echo "  benderlab: not run (benderlab_granular not found in $build_dir/bench)"
  fi
  rows+=("$n $steps $lammps_rate $lammps_ns $bender_rate $ratio $median_ratio")
  echo
done

printf '%-7s %-7s %-24s %-17s %-27s %-22s %s\n' "N" "steps" "LAMMPS particle-steps/s" "LAMMPS ns/p-step" \
  "benderlab particle-steps/s" "benderlab/LAMMPS best" "median per turn"
for row in "${rows[@]}"; do
  # shellcheck disable=SC2086
  printf '%-7s %-7s %-24s %-17s %-27s %-22s %s\n' $row
done
if [[ $have_bender == 0 ]]; then
  echo
  echo "benderlab_granular was not found in $build_dir/bench: only the LAMMPS side ran (goal: ratio >= 2)."
fi
