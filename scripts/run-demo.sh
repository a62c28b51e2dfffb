#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine (idempotent), builds Chaoreo and opens the editor on its
# bundled demo. Extra arguments go to the editor (e.g. a BVH file to open instead).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake --preset release
cmake --build --preset release -j"$(nproc)"
exec ./build/release/app/chaoreo --demo "$@"
