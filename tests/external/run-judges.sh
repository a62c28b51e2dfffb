#!/usr/bin/env bash
# Other tools are the judges: checks chaoreo-cli fk (and chaoreo-cli export, once it exists)
# against Blender 3.4's importers and three.js's BVHLoader. See docs/conformance.md.
#
#   tests/external/run-judges.sh [path/to/chaoreo-cli]
#
# Env: CHAOREO_CLI (default: first of build/judges, build/release, build/debug that exists),
#      CHAOREO_CORPUS (default ../shared/corpus beside the checkout), JUDGES_OUT (kept results).
# Exits non-zero when any check fails; a judge that is not installed is skipped with a message
# (Blender: `apt-get install blender python3-numpy`; three.js: node + npm, then `npm ci` here).
set -uo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
corpus="${CHAOREO_CORPUS:-$root/../shared/corpus}"
cli="${1:-${CHAOREO_CLI:-}}"
if [ -z "$cli" ]; then
  for dir in judges release debug relwithdebinfo; do
    [ -x "$root/build/$dir/app/chaoreo-cli" ] && { cli="$root/build/$dir/app/chaoreo-cli"; break; }
  done
fi
[ -x "$cli" ] || { echo "run-judges: no chaoreo-cli (pass its path or set CHAOREO_CLI)" >&2; exit 2; }
[ -d "$corpus" ] || { echo "run-judges: no corpus at $corpus (set CHAOREO_CORPUS)" >&2; exit 2; }
out="${JUDGES_OUT:-$(mktemp -d)}"
mkdir -p "$out"
compare="$here/blender/compare_fk.py"

passed=0 failed=0 skipped=0
pass() { passed=$((passed + 1)); }
fail() { failed=$((failed + 1)); echo "FAILED: $*"; }
skip() { skipped=$((skipped + 1)); echo "SKIP: $*"; }

# compare JUDGE_JSON FILE LABEL [compare_fk options]: expects agreement.
compare() {
  local judge="$1" file="$2" label="$3"
  shift 3
  if python3 "$compare" "$judge" --cli "$cli" --file "$file" --label "$label" "$@"; then pass
  else fail "$label"; fi
}
# disagree JUDGE_JSON FILE LABEL [options]: a control that must fail, so a judge that agrees with
# anything (wrong frames, wrong file, a broken comparison) is caught.
disagree() {
  compare "$@" --expect-disagreement
}

salsa="$corpus/cmu-salsa-beemsoft/60_10_scaled.bvh"
modern="$corpus/cmu-modern-dance-iclone/005_11.bvh"

# ---- Blender --------------------------------------------------------------------------------
blender_fk() {  # FILE OUT.json [import_fk.py options]
  local file="$1" json="$2"
  shift 2
  blender -b --factory-startup --python-exit-code 1 --python "$here/blender/import_fk.py" \
    -- "$file" "$json" "$@" >"$json.log" 2>&1 || { cat "$json.log"; return 1; }
}
if command -v blender >/dev/null; then
  echo "== Blender: $(blender --version 2>/dev/null | head -1)"
  # Files whose position channels mean the same under both conventions (zero OFFSET).
  for file in "$corpus"/cmu-salsa-beemsoft/*.bvh "$corpus/parser-cases/01_01.bvh" \
              "$corpus/parser-cases/131_03.bvh"; do
    name="$(basename "$file" .bvh)"
    if blender_fk "$file" "$out/blender_$name.json"; then
      compare "$out/blender_$name.json" "$file" "blender bvh $name"
    else fail "blender import of $file"; fi
  done
  if blender_fk "$salsa" "$out/blender_quat.json" --rotate-mode QUATERNION; then
    compare "$out/blender_quat.json" "$salsa" "blender bvh (quaternion) 60_10_scaled"
  else fail "blender quaternion import of $salsa"; fi
  # Modern dance: Blender replaces OFFSET by the position channels, so it matches chaoreo's
  # replace convention and must not match the additive one that chaoreo detects.
  if blender_fk "$modern" "$out/blender_005_11.json"; then
    compare "$out/blender_005_11.json" "$modern" "blender bvh 005_11 vs --positions replace" \
      --positions replace
    disagree "$out/blender_005_11.json" "$modern" "blender bvh 005_11 vs --positions additive" \
      --positions additive
  else fail "blender import of $modern"; fi
  # Studio-style file made for the purpose: 6 channels at every joint repeating OFFSET (replace),
  # all six rotation orders in one file.
  studio="$out/studio_six_channels.bvh"
  python3 "$here/blender/make_studio_bvh.py" "$studio"
  if blender_fk "$studio" "$out/blender_studio.json"; then
    compare "$out/blender_studio.json" "$studio" "blender bvh studio_six_channels (auto)"
    disagree "$out/blender_studio.json" "$studio" "blender bvh studio_six_channels vs --positions additive" \
      --positions additive
  else fail "blender import of $studio"; fi
  # Position channels on some axes only: Blender takes the missing axes as 0 (not the OFFSET).
  partial="$here/blender/cases/partial_position.bvh"
  if blender_fk "$partial" "$out/blender_partial_position.json"; then
    compare "$out/blender_partial_position.json" "$partial" "blender bvh partial_position (auto)"
  else fail "blender import of $partial"; fi
else
  skip "Blender checks: blender is not installed (apt-get install blender python3-numpy)"
fi

# ---- three.js -------------------------------------------------------------------------------
three_ready() {
  command -v node >/dev/null || return 1
  [ -d "$here/three/node_modules/three" ] && return 0
  command -v npm >/dev/null && (cd "$here/three" && npm ci --no-audit --no-fund >/dev/null 2>&1)
}
three_fk() {  # FILE OUT.json
  node "$here/three/bvh_fk.mjs" "$1" "$2" 2>"$2.log" || { cat "$2.log"; return 1; }
}
if three_ready; then
  echo "== three.js: $(node -p "require('$here/three/node_modules/three/package.json').version")"
  for file in "$corpus"/cmu-modern-dance-iclone/*.bvh "$salsa" "$corpus/parser-cases/01_01.bvh"; do
    name="$(basename "$file" .bvh)"
    if three_fk "$file" "$out/three_$name.json"; then
      compare "$out/three_$name.json" "$file" "three.js bvh $name"
    else fail "three.js parse of $file"; fi
  done
  disagree "$out/three_005_11.json" "$modern" "three.js bvh 005_11 vs --positions replace" \
    --positions replace
  studio="$out/studio_six_channels.bvh"
  [ -f "$studio" ] || python3 "$here/blender/make_studio_bvh.py" "$studio"
  if three_fk "$studio" "$out/three_studio.json"; then
    compare "$out/three_studio.json" "$studio" "three.js bvh studio_six_channels vs --positions additive" \
      --positions additive
  else fail "three.js parse of $studio"; fi
  # Fewer than 3 rotation channels at a joint (Blender 3.4's importer cannot load this file).
  for case in partial_rotation partial_position; do
    file="$here/blender/cases/$case.bvh"
    if three_fk "$file" "$out/three_$case.json"; then
      compare "$out/three_$case.json" "$file" "three.js bvh $case vs --positions additive" \
        --positions additive
    else fail "three.js parse of $file"; fi
  done
else
  skip "three.js checks: node/npm or the three package is missing (cd tests/external/three && npm ci)"
fi

# ---- exports (issue 8) ----------------------------------------------------------------------
if "$cli" --help 2>/dev/null | grep -qE '^ +export +'; then
  # A salsa clip (zero root OFFSET: the position conventions agree) and a modern-dance clip
  # (hip height in the root OFFSET, additive deltas in its channels).
  for source in "$salsa" "$modern"; do
    name="$(basename "$source" .bvh)"
    exports=("$out/export_$name.bvh" "$out/export_$name.gltf" "$out/export_${name}_mesh.gltf"
             "$out/export_${name}_mesh.glb")
    "$cli" export "$source" -o "${exports[0]}" >/dev/null || fail "chaoreo-cli export $name to BVH"
    "$cli" export "$source" -o "${exports[1]}" >/dev/null || fail "chaoreo-cli export $name to glTF"
    "$cli" export "$source" -o "${exports[2]}" --mesh >/dev/null || fail "chaoreo-cli export $name to glTF --mesh"
    "$cli" export "$source" -o "${exports[3]}" --mesh >/dev/null || fail "chaoreo-cli export $name to GLB --mesh"
    if command -v blender >/dev/null; then
      for exported in "${exports[@]}"; do
        [ -f "$exported" ] || continue
        if blender_fk "$exported" "$exported.json"; then
          compare "$exported.json" "$source" "blender $(basename "$exported") vs fk of the source"
        else fail "blender import of $exported"; fi
      done
    else
      skip "Blender checks of the exports of $name: blender is not installed"
    fi
    if three_ready && [ -f "${exports[0]}" ]; then
      if three_fk "${exports[0]}" "$out/three_export_$name.json"; then
        compare "$out/three_export_$name.json" "$source" "three.js $(basename "${exports[0]}") vs fk of the source"
      else fail "three.js parse of ${exports[0]}"; fi
    else
      skip "three.js check of the exported BVH of $name"
    fi
  done
else
  skip "export checks: '$cli export' does not exist yet (issue 8)"
fi

echo "run-judges: results in $out"
echo "judges: $passed passed, $failed failed, $skipped skipped"
[ "$failed" -eq 0 ]
