#!/usr/bin/env bash
# Side-by-side speed of stalkdem and YADE on the identical scene (bench/yade/README.md): the
# default specimen in three-point bending, 20000 steps of 1.57e-6 s, 1 and 2 threads each.
# Prints both engines' particle-steps per second and the ratios, per round and over rounds.
#
#   bench/compare_yade.sh [BUILD_DIR]     (BUILD_DIR configured with -DSTALK_BUILD_BENCH=ON,
#                                          default build-bench; built here if needed)
#   ROUNDS=5 PAUSE=10 bench/compare_yade.sh    (five alternating rounds, 10 s pauses)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build-bench}"
cmake -S "$root" -B "$build" -DSTALK_BUILD_BENCH=ON -DSTALK_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" -j2 --target stalk stalk_bench >/dev/null
out="$root/out/bench"
"$build/apps/stalk" build --out "$out" >/dev/null
/usr/bin/python3 "$root/bench/yade/make_scene.py" "$out" --out "$out/scene.json" >/dev/null
# This machine may be a burstable virtual machine whose speed drops under sustained load, on a
# shared host whose speed drifts from one run to the next: one pair of runs is not a
# measurement. So the engines run in ROUNDS rounds (default 1), each engine after a pause, the
# order alternating from round to round (STALK_FIRST=yade starts with YADE), and the ratios
# are printed per round, then as their median and range. stalkdem's two threads over its one
# thread are also measured within one run (BM_BendInterleaved: slices of the run alternately on
# 1 and 2 threads), which the host's drift touches far less than two runs in a row.
rounds="${ROUNDS:-1}"
run_ours() {
  sleep "${PAUSE:-20}"
  STALK_BENCH_SCENE="$out/scene.json" "$build/bench/stalk_bench" --benchmark_filter=BendDefault \
    --benchmark_format=json >"$out/stalk_bench_$1.json"
  sleep "${PAUSE:-20}"
  STALK_BENCH_SCENE="$out/scene.json" "$build/bench/stalk_bench" \
    --benchmark_filter=BendInterleaved --benchmark_format=json >"$out/stalk_interleaved_$1.json"
}
run_yade() {
  sleep "${PAUSE:-20}"
  bash "$root/bench/yade/run_yade.sh" "$out" | grep '^YADE_RESULT ' >"$out/yade_$1.txt"
}
first="${STALK_FIRST:-stalk}"
for ((r = 1; r <= rounds; ++r)); do
  if [[ "$first" == yade ]]; then
    run_yade "$r"; run_ours "$r"; first=stalk
  else
    run_ours "$r"; run_yade "$r"; first=yade
  fi
done
/usr/bin/python3 "$root/bench/summarize_rounds.py" "$out" "$rounds"
