#!/usr/bin/env bash
# Ctrl-C stops a load test cleanly: SIGINT during `stalk shear` ends it with exit code 1, and
# the run folder holds a complete curve.csv, a summary.json whose status is "interrupted", and
# .pvd collections whose every frame exists.
#   interrupt_test.sh STALK WORK_DIR
set -u
stalk=$1
work=$2
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }

"$stalk" shear --out "$work/run" --set threads=1 > "$work/stdout" 2> "$work/stderr" &
pid=$!
# Wait until the run has written its first frame (the preload), then interrupt it.
for _ in $(seq 1 600); do
  [[ -f "$work/run/particles.pvd" ]] && break
  sleep 0.1
done
[[ -f "$work/run/particles.pvd" ]] || { kill "$pid"; fail "no frame within 60 s"; }
sleep 1
kill -INT "$pid"
wait "$pid"
rc=$?
[[ $rc -eq 1 ]] || fail "exit code $rc after SIGINT, expected 1 (stderr: $(cat "$work/stderr"))"
grep -q "interrupted" "$work/stderr" || fail "stderr does not say interrupted: $(cat "$work/stderr")"
grep -q '"status": "interrupted"' "$work/run/summary.json" || fail "summary.json status is not interrupted"
head -1 "$work/run/curve.csv" | grep -q "^time,displacement,force" || fail "curve.csv has no header"
rows=$(($(wc -l < "$work/run/curve.csv") - 1))
[[ $rows -ge 1 ]] || fail "curve.csv has no rows"
for pvd in particles bonds tools; do
  grep -o 'file="[^"]*"' "$work/run/$pvd.pvd" | sed 's/file="//; s/"$//' | while read -r f; do
    [[ -s "$work/run/$f" ]] || { echo "FAIL: $pvd.pvd lists $f, which is missing"; exit 1; }
  done || exit 1
done
ls "$work/run" | grep -q '\.tmp' && fail "a temporary file was left: $(ls "$work/run")"
echo "ok: interrupted after $rows curve rows; every listed frame exists"
