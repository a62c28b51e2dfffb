#!/usr/bin/env bash
# Golden outputs of the CLI commands a refactor of the editor or its shared code could change
# (issue 14): info, fk, export to BVH and glTF, train, graph, on files of the shared corpus.
# Each output is normalised (timings dropped, the scratch folder's path replaced) and its
# SHA-256 compared with tests/golden/expected.sha256. `vary` and `smooth` are left out on
# purpose: their outputs are being changed (issue 13a).
#
#   tests/golden/golden.sh CHAOREO_CLI            compare (the ctest golden.cli does this)
#   tests/golden/golden.sh CHAOREO_CLI --update   rewrite expected.sha256 after a wanted change
#
# The expected hashes are of an optimised build (RelWithDebInfo); CMake registers the test for
# optimised builds only.
set -euo pipefail
cli=${1:?usage: golden.sh CHAOREO_CLI [--update]}
mode=${2:-compare}
here=$(cd "$(dirname "$0")" && pwd)
corpus=${CHAOREO_CORPUS:-$here/../../../shared/corpus}
[ -d "$corpus" ] || { echo "golden.sh: corpus not found at $corpus (set CHAOREO_CORPUS)" >&2; exit 1; }
corpus=$(cd "$corpus" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
out="$work/out"
mkdir "$out"

# Path-free, time-free text of a command's output.
normalise() {
  sed -e "s#$work#WORK#g" -e "s#$corpus#CORPUS#g" \
      -e 's/"seconds": *[-0-9.e+]*/"seconds": 0/g' \
      -e 's/"joint_samples_per_second": *[-0-9.e+]*/"joint_samples_per_second": 0/g' \
      -e 's/in [0-9.]* s\b/in T s/g'
}
run() {  # run NAME COMMAND...: stdout (normalised) into $out/NAME
  local name=$1
  shift
  "$@" | normalise > "$out/$name"
}

dance=$corpus/cmu-modern-dance-iclone
run info_131_03.json "$cli" info "$corpus/parser-cases/131_03.bvh" --json
run info_simple.json "$cli" info "$corpus/parser-cases/test_simple.bvh" "$corpus/parser-cases/sinusoidal.bvh" --json
run fk_131_03_f100.json "$cli" fk "$corpus/parser-cases/131_03.bvh" --frame 100 --json
run fk_005_16_f0.json "$cli" fk "$dance/005_16.bvh" --frame 0 --json
run export_bvh.json "$cli" export "$corpus/parser-cases/131_03.bvh" -o "$work/e.bvh" --json
cp "$work/e.bvh" "$out/export_131_03.bvh"
run export_range_fps.json "$cli" export "$dance/005_16.bvh" -o "$work/r.bvh" --range 10:200 --fps 30 --json
cp "$work/r.bvh" "$out/export_005_16_range_fps.bvh"
run export_gltf.json "$cli" export "$dance/005_16.bvh" -o "$work/g.gltf" --range 0:120 --json
cp "$work/g.gltf" "$out/export_005_16.gltf"
# The .bin is named after its content (g.<hash>.bin, issue 15): the one the .gltf names.
bin=$(sed -n 's/.*"uri": *"\([^"]*\.bin\)".*/\1/p' "$work/g.gltf" | head -n 1)
cp "$work/$bin" "$out/export_005_16.bin"
run export_glb.json "$cli" export "$corpus/parser-cases/131_03.bvh" -o "$work/m.glb" --range 0:60 --mesh --scale 0.01 --json
cp "$work/m.glb" "$out/export_131_03_mesh.glb"
run train.json "$cli" train "$dance/005_16.bvh" "$dance/005_11.bvh" -o "$work/g.model" --max-states 60 --threads 1 --json
# The model records its source files' absolute paths, and its header line holds the byte count
# and checksum of that path-dependent text: compare the body with the corpus path normalised.
grep -v '^bytes ' "$work/g.model" | normalise > "$out/train.model"
run graph_hip.dot "$cli" graph "$work/g.model" --joint CC_Base_Hip --format dot
run graph_thigh.json "$cli" graph "$work/g.model" --joint CC_Base_L_Thigh --format json

actual="$work/actual.sha256"
(cd "$out" && sha256sum -- * > "$actual")
if [ "$mode" = "--update" ]; then
  cp "$actual" "$here/expected.sha256"
  echo "golden.sh: wrote $here/expected.sha256 ($(wc -l < "$actual") outputs)"
  exit 0
fi
if ! diff -u "$here/expected.sha256" "$actual"; then
  echo "golden.sh: outputs differ from tests/golden/expected.sha256 (lines above: - expected, + now)." >&2
  echo "If the change is wanted: tests/golden/golden.sh $cli --update" >&2
  exit 1
fi
echo "golden.sh: $(wc -l < "$actual") outputs as expected"
