#!/usr/bin/env bash
# Thesis Appendix B 8.2 (Table B3, Figures B6-B9) on the periodic cell, with a rate check and the
# Fuller grading: the four Table B3 scenes, the uncharged one again at half both strain rates, and
# repulsive_k100_fuller.toml; tabulate_cells.py then writes OUT/table_b3.md from the CSV files.
#   experiments/periodic_cell/run_table_b3.sh OUT [path/to/benderlab]     (about 15 min, one core)
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:?usage: run_table_b3.sh OUT [benderlab]}
benderlab=${2:-build/cli/benderlab}
mkdir -p "$out"
dir=experiments/periodic_cell
sed -e "s/^strain_rate_1_s = 0.01$/strain_rate_1_s = 0.005/" \
    -e "s/^title = \"\(.*\)\"/title = \"\1, half the strain rates\"/" "$dir/uncharged.toml" > "$out/uncharged_half_rate.toml"
"$benderlab" cell "$dir/uncharged.toml" "$dir"/repulsive_k*.toml "$out/uncharged_half_rate.toml" --output "$out"
python3 "$dir/tabulate_cells.py" "$out"
