#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine (idempotent), builds what the editor needs (the editor
# `chaoreo`, its libraries and `chaoreo-cli`; no tests, no benchmarks) and opens it on its
# bundled demo. Extra arguments go to the editor (e.g. a BVH file to open instead).
# The build lives in build/demo (preset `demo`); scripts/test.sh uses build/ci.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$SECONDS
step() { echo "run-demo [$((SECONDS - start)) s]: $*"; }

step "checking build dependencies (scripts/install-deps.sh)"
./scripts/install-deps.sh

configure_args=()
if command -v ccache >/dev/null; then
  # A second build (another checkout, a rebuilt tree) reuses the compiled objects.
  configure_args+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  step "ccache found: compiler calls go through it"
fi
jobs=$(nproc)
step "configuring build/demo (optimised, no debug info, tests and benchmarks off)"
cmake --preset demo "${configure_args[@]}" >/dev/null
step "building chaoreo and chaoreo-cli with $jobs jobs (a clean build takes a few minutes)"
cmake --build --preset demo -j"$jobs"
step "starting the editor on the demo"
exec ./build/demo/app/chaoreo --demo "$@"
