#!/usr/bin/env bash
# Regenerates every figure of the manual (docs/figures/*.png) from fresh runs of the program.
# Usage: bash tools/figures.sh [BINARY [FIGDIR]]   (defaults build/monotower, docs/figures; a few minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
bin="${1:-build/monotower}"
py=/usr/bin/python3
fig="${2:-docs/figures}"
mkdir -p output "$fig"
# The main job: free decay with its check, the eigen-analysis with the mode shapes.
status=0
"$bin" simulate scenarios/draugen-free-decay.toml --verify || status=$?
[ "$status" -le 1 ] || exit "$status"
"$bin" eigen models/draugen.toml -o output/draugen-eigen.h5
$py tools/plot_time_history.py output/draugen-free-decay.h5 -o "$fig/draugen-free-decay_time_history.png"
$py tools/plot_spectrum.py output/draugen-free-decay.h5 -o "$fig/draugen-free-decay_spectrum.png"
$py tools/plot_modes.py output/draugen-eigen.h5 -o "$fig/draugen_modes.png"
# Figure 8 redrawn: the periods over the soil shear modulus.
"$bin" sweep models/draugen.toml --param soil.shear_modulus --from 1e7 --to 1e9 --count 60 --log -o output/sweep-gs.csv
$py tools/plot_sweep.py output/sweep-gs.csv -o "$fig/sweep-shear-modulus.png" --log
# Transfer functions.
"$bin" rao models/draugen.toml --omega-from 0.2 --omega-to 6 --count 300 --height 100 --height 200 --height 30 \
  -o output/draugen-rao.h5
$py tools/plot_rao.py output/draugen-rao.h5 -o "$fig/draugen-rao.png"
# The uncertainty campaign (histograms, tornado).
"$bin" campaign scenarios/campaigns/draugen-uncertainty.toml -j 2 -q -o output/draugen-uncertainty.h5
$py tools/plot_campaign.py output/draugen-uncertainty.h5 -o "$fig/draugen-uncertainty"
# The paper's figures 8-13 from the grid campaigns, on one sheet.
for c in scenarios/campaigns/fig*.toml; do
  "$bin" campaign "$c" -j 2 -q -o "output/$(basename "$c" .toml).h5"
done
$py tools/plot_campaign.py output/fig*.h5 --sheet "$fig/paper-figures-8-13.png"
# The verification report: MacCamy-Fuchs, and the basis convergence (its tables are a page of the manual).
$py tools/plot_verification.py maccamy-fuchs "$bin" -o "$fig/verification-maccamy-fuchs.png"
tables=docs/verification/convergence-basis-tables.md
[ "$fig" = docs/figures ] || tables="$fig/convergence-basis-tables.md"
$py tools/convergence_basis.py "$bin" > "$tables.tmp" && mv "$tables.tmp" "$tables"
$py tools/plot_verification.py convergence "$tables" -o "$fig/verification-basis-convergence.png"
echo "figures: $(ls "$fig"/*.png | wc -l) files in $fig"
