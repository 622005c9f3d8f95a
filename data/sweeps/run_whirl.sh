#!/bin/sh
# The whole whirl ensemble of notebook 11 (2080 drops of 0.5 s), then its summary table.
# Run from the repository root:  sh data/sweeps/run_whirl.sh
set -e
for g in whirl_map_flexible_free whirl_map_flexible_seized whirl_onset_flexible \
         whirl_map_rigid_seized whirl_map_rigid_free whirl_onset_rigid; do
    python -m rotordrop sweep data/sweeps/$g.toml --workers 2 --out results/whirl/$g
done
python -m rotordrop.whirl_study results/whirl --out data/tables/whirl_regime_map.csv
