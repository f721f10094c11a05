#!/usr/bin/env bash
# Turns the PNG frames of `cassie-run ... --frames DIR --fps N` into an MP4 (H.264, yuv420p so
# every player shows it) with Debian's ffmpeg.
#   tools/make_video.sh FRAMES_DIR OUT.mp4 [FPS]      (FPS default 30, must match --fps)
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: tools/make_video.sh FRAMES_DIR OUT.mp4 [FPS]" >&2
  exit 2
fi
frames=$1
out=$2
fps=${3:-30}
if [ ! -f "$frames/frame_00000.png" ]; then
  echo "make_video: no $frames/frame_00000.png (run cassie-run with --frames $frames)" >&2
  exit 1
fi
command -v ffmpeg >/dev/null || { echo "make_video: ffmpeg not installed (Debian package ffmpeg)" >&2; exit 1; }
codec=(-c:v libx264 -preset medium -crf 23)
ffmpeg -hide_banner -loglevel error -encoders 2>/dev/null | grep -q libx264 || codec=(-c:v mpeg4 -q:v 3)
mkdir -p "$(dirname "$out")"
# Even dimensions are required by yuv420p.
ffmpeg -hide_banner -loglevel error -y -framerate "$fps" -i "$frames/frame_%05d.png" \
  -vf "scale=trunc(iw/2)*2:trunc(ih/2)*2" "${codec[@]}" -pix_fmt yuv420p -movflags +faststart "$out"
echo "make_video: $out ($(ls "$frames"/frame_*.png | wc -l) frames at $fps fps)"
