#!/usr/bin/env bash
# Writes the example dataset of the diagnosis tutorial (docs/tutorial-diagnosis.md) into
# specimens/datasets/tomato_example/: synthetic "measurements" of a truth the diagnosis model
# lacks — the tutorial's base model tested through a machine and fixture of compliance
# 2 µm/N in series (fixture_compliance at strength 2: the recorded displacement is δ + c F,
# rows that spring back dropped, the curve ending at the machine's stop) — in shear, tension
# and axial compression, four specimens each. Specimen-to-specimen scatter: each specimen's own
# diameter (10.4, 9.6, 10.2 and 9.8 mm: mean 10 mm, SD 0.37 mm) and bond stiffnesses scattered
# ±10 % (its own seed); measurement noise: Gaussian, SD 0.3 % of the curve's peak force, on
# every row (awk, seeded). About 2 minutes on 2 cores. Usage:
# scripts/make_example_dataset.sh [STALK]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
stalk="${1:-$root/build/apps/stalk}"
out="$root/specimens/datasets/tomato_example"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
coarse=(--set specimen.particle.radius=1.0mm --set specimen.particle.contact_radius=1.2mm)
compliance=0.002   # mm/N
declare -A stop=([shear]=5 [tension]=3 [compress]=4)   # mm, the machine's stop
declare -A extra=(
  [shear]="--set specimen.nodes[0].layers[1].rings=1 --set stop.displacement=5mm"
  [tension]="--set stop.displacement=3mm"
  [compress]="--set stop.displacement=4mm")
rm -rf "$out"
mkdir -p "$out"
cat > "$out/dataset.yaml" <<'YAML'
name: tomato_example
description: "Synthetic: the tutorial's base model through a fixture compliance of 2 um/N, four specimens per test, diameter SD 0.37 mm, bond stiffness scatter 10 %, noise 0.3 % of peak; made by scripts/make_example_dataset.sh"
YAML
for test in shear tension compress; do
  mkdir -p "$out/$test"
  {
    echo "test: $test"
    echo "description: \"synthetic replicates (scripts/make_example_dataset.sh)\""
    echo "displacement_unit: mm"
    echo "force_unit: N"
    echo "specimens:"
  } > "$out/$test/metadata.yaml"
  diameters=(0 10.4 9.6 10.2 9.8)
  for seed in 1 2 3 4; do
    diameter=${diameters[$seed]}
    # shellcheck disable=SC2086
    "$stalk" "$test" --out "$work/$test$seed" --no-frames --quiet --set threads=0 "${coarse[@]}" \
      ${extra[$test]} --set specimen.bonds.scatter.stiffness_range=0.1 \
      --set specimen.bonds.scatter.seed=$seed --set "specimen.outline.diameter=$diameter mm" \
      > /dev/null
    awk -F, -v seed="$seed" -v test="$test" -v c="$compliance" -v stop="${stop[$test]}" '
      NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
      { d[NR] = 1e3 * $col["displacement"]; f[NR] = $col["force"]; if (f[NR] > peak) peak = f[NR]; n = NR }
      END {
        srand(seed * 7919 + length(test));
        print "displacement,force";
        last = -1;
        for (k = 2; k <= n; ++k) {
          x = d[k] + c * f[k];
          if (x <= last) continue;
          if (x > stop) break;
          last = x;
          u = rand(); v = rand(); if (u < 1e-12) u = 1e-12;
          g = sqrt(-2 * log(u)) * cos(6.283185307179586 * v);
          printf "%.6f,%.6f\n", x, f[k] + 0.003 * peak * g;
        }
      }' "$work/$test$seed/curve.csv" > "$out/$test/S$seed.csv"
    echo "  - {id: S$seed, curve: S$seed.csv, diameter: $diameter mm, wall: 4 mm, section: internode}" \
      >> "$out/$test/metadata.yaml"
  done
done
echo "wrote $out"
