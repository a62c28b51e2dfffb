#!/usr/bin/env bash
# Runs a GUI test on the current X display, or inside its own xvfb-run when there is none.
set -euo pipefail
if [ -n "${DISPLAY:-}" ]; then
  exec "$@"
fi
exec xvfb-run -a -s "-screen 0 1920x1080x24" "$@"
