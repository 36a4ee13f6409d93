#!/usr/bin/env bash
# The main job: set up, build, build the embedded default specimen into out/default/ (open
# out/default/specimen.pvd in ParaView), then run the paper's shear test on it at the default,
# converged speed into out/shear/ (curve.csv, curve.png, summary.json, *.pvd frames).
# Extra arguments go to `stalk build`.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
stalk="${STALK_BUILD_DIR:-$root/build}/apps/stalk"
"$stalk" build --out "$root/out/default" "$@"
"$stalk" shear --out "$root/out/shear"
