#!/usr/bin/env bash
# YADE half of the stalkdem / YADE speed comparison: writes the three-point bending scene of a
# built specimen and runs it in YADE with 1 and 2 threads, printing both YADE_RESULT lines.
#
#   bench/yade/run_yade.sh [BUILD_FOLDER] [make_scene.py options...]
#
# BUILD_FOLDER is a `stalk build --out` folder (default out/default, as scripts/run.sh writes
# it); the scene goes to BUILD_FOLDER/scene.json. Options after it go to make_scene.py
# (--steps, --dt, --speed, --gap, --span). YADE_THREADS="1 2" sets the thread counts.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"

if ! command -v yade >/dev/null 2>&1; then
  echo "run_yade.sh: yade is not installed; on Debian 12 install it with" >&2
  echo "  apt-get update && apt-get install -y --no-install-recommends yade" >&2
  exit 3
fi

build="${1:-$root/out/default}"
shift || true
if [[ ! -f "$build/particles.vtp" || ! -f "$build/bonds.vtp" ]]; then
  echo "run_yade.sh: no particles.vtp / bonds.vtp in $build (run: build/apps/stalk build --out $build)" >&2
  exit 2
fi

scene="$build/scene.json"
/usr/bin/python3 "$here/make_scene.py" "$build" --out "$scene" "$@"

results=()
for j in ${YADE_THREADS:-1 2}; do
  log="$build/yade_j$j.log"
  echo "== yade -j$j"
  yade -j"$j" -n -x "$here/yade_bend.py" "$scene" >"$log" 2>&1 || {
    echo "run_yade.sh: yade -j$j failed, see $log" >&2
    tail -20 "$log" >&2
    exit 1
  }
  grep -E '^(yade_bend|  )' "$log" || true
  results+=("$(grep '^YADE_RESULT ' "$log" | tail -1)")
done

printf '%s\n' "${results[@]}"
