#!/bin/sh
# A filmstrip of one in-betweening window (docs/search.md figure): the truth above, a method's
# fill below, every STEP frames from the last context frame to the target, rendered by the
# editor (xvfb, software GL) and tiled with ffmpeg.
#   scripts/inbetween_filmstrip.sh EDITOR DIR LENGTH METHOD OUT.png [STEP]
# DIR holds truth_LENGTH.bvh and METHOD_LENGTH.bvh from `eval-inbetween --write-window`.
# CROP (ffmpeg w:h:x:y) cuts the 3D view out of each window grab of SIZE (the defaults fit the
# main window's layout at 1200x1000: the view spans x 424-836, y 62-725).
set -eu
editor=$1 dir=$2 n=$3 method=$4 out=$5 step=${6:-5}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
first=9
last=$((10 + n))
k=0
for name in truth "$method"; do
  f=$first
  while [ "$f" -le "$last" ]; do
    k=$((k + 1))
    QT_QPA_PLATFORM=xcb LIBGL_ALWAYS_SOFTWARE=1 xvfb-run -a -s "-screen 0 1920x1080x24" \
      "$editor" --screenshot "$tmp/$(printf %03d $k).png" --size "${SIZE:-1200x1000}" --frame "$f" "$dir/${name}_$n.bvh" >/dev/null 2>&1
    f=$((f + step))
  done
done
crop=${CROP:-300:560:480:130}
for shot in "$tmp"/*.png; do
  ffmpeg -loglevel error -y -i "$shot" -vf "crop=$crop" "$tmp/c_$(basename "$shot")"
done
per_row=$(( (last - first) / step + 1 ))
ffmpeg -loglevel error -y -i "$tmp/c_%03d.png" -filter_complex "tile=${per_row}x2" -frames:v 1 "$out"
