#!/usr/bin/env bash
# How long `chaoreo-cli render-video` takes for 10 s of 1280x720 video at 30 fps of a salsa
# take (frames 0..1199 of 60_01 at the header's 120 fps), under Mesa's llvmpipe in a virtual X server.
# Prints each run and the median real-time factor (seconds taken / seconds of video); the
# goal is <= 2x. Usage: scripts/bench-video.sh [BUILD_DIR] [RUNS] [extra render-video options]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/ci}
runs=${2:-3}
shift $(( $# > 2 ? 2 : $# ))
corpus=${CHAOREO_CORPUS:-../shared/corpus}
take="$corpus/cmu-salsa-beemsoft/60_01_scaled.bvh"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
export QT_QPA_PLATFORM=xcb LIBGL_ALWAYS_SOFTWARE=1
factors=()
for i in $(seq "$runs"); do
  line=$(xvfb-run -a -s "-screen 0 1920x1080x24" "$build/app/chaoreo-cli" render-video "$take" \
           -o "$out/bench.mp4" --size 1280x720 --fps 30 --range 0:1199 "$@" | tail -1)
  echo "run $i: $line"
  factors+=("$(sed -E 's/.*\(([0-9.]+)x real time.*/\1/' <<<"$line")")
done
ffprobe -v error -select_streams v:0 -count_frames \
  -show_entries stream=codec_name,width,height,r_frame_rate,nb_read_frames:format=duration,size \
  -of default=nw=1 "$out/bench.mp4" | tr '\n' ' '
echo
printf '%s\n' "${factors[@]}" | sort -n | awk '{a[NR]=$1} END {print "median real-time factor: " a[int((NR+1)/2)] "x (goal <= 2x), load " '"\"$(cut -d' ' -f1 /proc/loadavg)\""'}'
