#!/usr/bin/env bash
# Exports every shared dance clip (salsa and modern dance) as .gltf and .glb, with and
# without --mesh, and validates every file with the Khronos glTF validator.
# Usage: validate-corpus.sh CHAOREO_CLI [CORPUS_DIR] [OUT_DIR]
# Exit 0 when every file has 0 errors; 1 otherwise. Run setup.sh first.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
cli="${1:?usage: validate-corpus.sh CHAOREO_CLI [CORPUS_DIR] [OUT_DIR]}"
corpus="${2:-${CHAOREO_CORPUS:-$here/../../../../shared/corpus}}"
out="${3:-$(mktemp -d)}"
mkdir -p "$out"
if [ ! -d "$here/node_modules/gltf-validator" ]; then
  echo "validate-corpus: gltf-validator is not installed; run $here/setup.sh" >&2
  exit 1
fi
files=()
for bvh in "$corpus"/cmu-salsa-beemsoft/*.bvh "$corpus"/cmu-modern-dance-iclone/*.bvh; do
  stem="$(basename "$bvh" .bvh)"
  for ext in gltf glb; do
    "$cli" export "$bvh" -o "$out/$stem.$ext" >/dev/null
    "$cli" export "$bvh" -o "$out/${stem}_mesh.$ext" --mesh >/dev/null
    files+=("$out/$stem.$ext" "$out/${stem}_mesh.$ext")
  done
done
if [ ${#files[@]} -eq 0 ]; then
  echo "validate-corpus: no dance clips under $corpus" >&2
  exit 1
fi
node "$here/validate.mjs" "${files[@]}"
