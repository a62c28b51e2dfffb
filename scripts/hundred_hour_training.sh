#!/usr/bin/env bash
# Issue 17's "libraries of any size" check: writes a synthetic 100-hour motion library
# (11 million frames of the shared salsa skeleton, 43 joints, tiled from the shared takes with
# every moving joint perturbed: tests/benchmarks/hundred_hour_corpus.cpp) as BVH files under
# a scratch folder, trains on it from disk with /usr/bin/time -v (wall time, peak RSS), and
# deletes the library (~14 GB) whatever happens.
#
#   scripts/hundred_hour_training.sh [BUILD_DIR] [FRAMES] [THREADS]
#     BUILD_DIR  a build with chaoreo-cli and make_hundred_hour_corpus (default build/ci)
#     FRAMES     default 11000000
#     THREADS    --threads for train (default 2)
# Needs CHAOREO_CORPUS (or ../shared/corpus) and ~15 GB free under ${TMPDIR:-/tmp}.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build/ci}
frames=${2:-11000000}
threads=${3:-2}
export CHAOREO_CORPUS=${CHAOREO_CORPUS:-$here/../shared/corpus}
lib=$(mktemp -d "${TMPDIR:-/tmp}/chaoreo_100h.XXXXXX")
trap 'rm -rf "$lib"' EXIT
echo "load before: $(uptime)"
/usr/bin/time -f "made in %e s (%U s user)" "$build/tests/benchmarks/make_hundred_hour_corpus" "$lib/lib" "$frames"
du -sh "$lib/lib"
# Cold page cache is not asked for (it needs root); the library was just written, so most of
# it is in the cache when memory allows, as it is for a user who trains twice.
/usr/bin/time -v "$build/app/chaoreo-cli" train "$lib/lib" -o "$lib/model" --threads "$threads" \
  --progress lines > "$lib/out.txt" 2> "$lib/time.txt" || { cat "$lib/time.txt"; exit 1; }
tail -n 2 "$lib/out.txt"
grep -E "^ *[0-9]+% |skipped|warning" "$lib/time.txt" | tail -n 8 || true
grep -E "Elapsed|Maximum resident|User time|System time|Percent of CPU" "$lib/time.txt"
echo "load after: $(uptime)"
