#!/usr/bin/env bash
# Builds the core and CLI test suites with AddressSanitizer + UndefinedBehaviorSanitizer
# (preset asan) and runs them. The GUI suite is left to the plain build: Mesa's llvmpipe and
# Qt's plugins report leaks and races that are not ours.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset asan -DCHAOREO_BUILD_GUI=OFF
cmake --build --preset asan -j"$(nproc)"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --preset asan -j"$(nproc)" -LE external "$@"
