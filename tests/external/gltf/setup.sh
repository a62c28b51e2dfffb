#!/usr/bin/env bash
# Installs the pinned Khronos glTF validator (package-lock.json) into node_modules/ here.
# Needs node and npm (scripts/install-deps.sh installs them with CHAOREO_WITH_CHECKERS=1)
# and the npm registry. Idempotent: does nothing when the pinned version is installed.
set -euo pipefail
cd "$(dirname "$0")"
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  echo "gltf setup: node and npm are needed (CHAOREO_WITH_CHECKERS=1 scripts/install-deps.sh)" >&2
  exit 1
fi
wanted=$(node -p "require('./package-lock.json').packages['node_modules/gltf-validator'].version")
have=$(node -p "try { require('./node_modules/gltf-validator/package.json').version } catch { '' }")
if [ "$wanted" = "$have" ]; then
  echo "gltf setup: gltf-validator $have already installed"
  exit 0
fi
npm ci --no-audit --no-fund
