#!/usr/bin/env bash
# Installs Chaoreo's build and test dependencies from Debian 12's archive.
# Idempotent: packages already installed are skipped, and apt is not touched at all
# when nothing is missing. Needs root (or sudo) only when something must be installed.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev qt6-svg-dev libgl-dev
  qt6-multimedia-dev  # the editor plays the sound track (QMediaPlayer, FFmpeg backend)
  libeigen3-dev libglm-dev libnanoflann-dev nlohmann-json3-dev libboost-dev
  libcli11-dev libfmt-dev libfast-float-dev libassimp-dev libtinygltf-dev
  libsndfile1-dev libaubio-dev  # core/audio: decoding (WAV/FLAC/Ogg/MP3), beat tracking
  librubberband-dev  # core/audio: playback at 0.25x-2x with the pitch kept
  libgtest-dev libgmock-dev libbenchmark-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev libswresample-dev  # core/video (MP4 export)
  ffmpeg  # ffprobe/ffmpeg judge the exported videos in the tests
  xvfb xauth libgl1-mesa-dri assimp-testmodels clang
  dpkg-dev file  # cpack -G DEB (dpkg-shlibdeps) in scripts/check-package.sh
  strace  # tests/cli/fault_injection: holds or kills an export between its renames
)
if [ "${CHAOREO_WITH_CHECKERS:-0}" = 1 ]; then
  # External judges used by the conformance scripts (tests/external): Node for gltf-validator and three.js.
  packages+=(nodejs npm blender python3-numpy)  # blender: tests/external/run-judges.sh
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
