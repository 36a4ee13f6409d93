#!/usr/bin/env bash
# Side-by-side speed of stalkdem and YADE on the identical scene (bench/yade/README.md): the
# default specimen in three-point bending, 20000 steps of 1.57e-6 s, 1 and 2 threads each.
# Prints both engines' particle-steps per second and the ratios.
#
#   bench/compare_yade.sh [BUILD_DIR]     (BUILD_DIR configured with -DSTALK_BUILD_BENCH=ON,
#                                          default build-bench; built here if needed)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build-bench}"
cmake -S "$root" -B "$build" -DSTALK_BUILD_BENCH=ON -DSTALK_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" -j2 --target stalk stalk_bench >/dev/null
out="$root/out/bench"
"$build/apps/stalk" build --out "$out" >/dev/null
/usr/bin/python3 "$root/bench/yade/make_scene.py" "$out" --out "$out/scene.json" >/dev/null
# This machine may be a burstable virtual machine whose speed drops under sustained load, so
# each engine starts after a pause, and the order alternates with STALK_FIRST=yade.
run_ours() {
  sleep "${PAUSE:-20}"
  STALK_BENCH_SCENE="$out/scene.json" "$build/bench/stalk_bench" --benchmark_filter=BendDefault \
    --benchmark_format=json >"$out/stalk_bench.json"
}
run_yade() {
  sleep "${PAUSE:-20}"
  yade_lines="$(bash "$root/bench/yade/run_yade.sh" "$out" | grep '^YADE_RESULT ')"
}
if [[ "${STALK_FIRST:-stalk}" == yade ]]; then run_yade; run_ours; else run_ours; run_yade; fi
/usr/bin/python3 - "$out/stalk_bench.json" <<PY
import json, sys
ours = {int(b["name"].split("/")[1]): b for b in json.load(open(sys.argv[1]))["benchmarks"]}
yade = {}
for line in """$yade_lines""".splitlines():
    r = json.loads(line.split(" ", 1)[1])
    yade[r["threads"]] = r
print(f"{'threads':>7} {'stalkdem p-steps/s':>19} {'YADE p-steps/s':>15} {'ratio':>6}")
for t in sorted(ours):
    o = ours[t]["particle_steps/s"]
    y = yade.get(t, {}).get("particle_steps_per_s", float("nan"))
    print(f"{t:>7} {o:>19.3e} {y:>15.3e} {o / y:>6.2f}")
print(f"stalkdem 2 threads / 1 thread: {ours[2]['particle_steps/s'] / ours[1]['particle_steps/s']:.2f}")
print(f"indenter force at the end: stalkdem {ours[1]['indenter_force_N']:.3f} N (Hertz–Mindlin "
      f"contacts), YADE {abs(yade[1].get('indenter_force_y', float('nan'))):.3f} N (linear contacts)")
PY
