#!/usr/bin/env bash
# Regenerates the golden files of the Python tests with the Rust CLI:
#   crates/benthic-py/tests/data/regenerate.sh [path/to/benthic]
# (default: builds it with `cargo build -p benthic-cli` and uses $CARGO_TARGET_DIR or target/).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../../../.." && pwd)"
bin="${1:-}"
if [[ -z "$bin" ]]; then
  (cd "$root" && cargo build -q -p benthic-cli)
  bin="${CARGO_TARGET_DIR:-$root/target}/debug/benthic"
fi
cd "$here"
"$bin" fixed-points --alpha0 2.25 --gamma 0.1 --json > fixed_points_g0.1.json
"$bin" fixed-points --alpha0 2.25 --gamma 0 --v-max 12 --json > fixed_points_g0.json
"$bin" fixed-points --alpha0 2.0 --gamma 0.05 --kappa 0.1 --json > fixed_points_drag.json
"$bin" iterate --alpha0 2.25 --gamma 0.1 --v0 2.4 --steps 30 --json > iterate_g0.1.json
"$bin" rollout --actions actions_alternating.csv --json > rollout_alternating.json
"$bin" rollout --actions actions_mixed.csv --json > rollout_mixed.json
"$bin" rollout --actions actions_mixed.csv --config env_custom.toml --json > rollout_custom.json
echo "regenerated $(ls "$here"/*.json | wc -l) golden files in $here"
