#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine (idempotent), builds Chaoreo with warnings as errors and
# runs the whole test suite; GUI tests run inside xvfb-run on the xcb platform.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
# The Khronos glTF validator (npm, pinned) judges our glTF exports in the suite; without node
# or the npm registry its test skips and says so.
if command -v node >/dev/null && command -v npm >/dev/null; then
  tests/external/gltf/setup.sh || echo "test.sh: gltf-validator not installed; its test will skip" >&2
fi
preset=${CHAOREO_PRESET:-ci}
cmake --preset "$preset"
cmake --build --preset "$preset" -j"$(nproc)"
# Qt 6.4's QOpenGLWidget crashes under QT_QPA_PLATFORM=offscreen: use a virtual X server.
export QT_QPA_PLATFORM=xcb LIBGL_ALWAYS_SOFTWARE=1
xvfb-run -a -s "-screen 0 1920x1080x24" ctest --preset "$preset" -j"$(nproc)" "$@"
