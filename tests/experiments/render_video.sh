#!/usr/bin/env bash
# Offscreen rendering: a short replay becomes an MP4 and a PNG sequence of the right size.
set -euo pipefail
coulomb=$1 configs=$2 work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$coulomb" match --home "$configs/teams/baseline.xml" --away "$configs/teams/chaser.xml" --scene "$configs/scenes/msl.xml" --minutes 0.05 --log "$work/m.jsonl" --quiet
"$coulomb" render "$work/m.jsonl" --scene "$configs/scenes/msl.xml" --out "$work/m.mp4" --every 10 --width 320 --height 180
frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames,width,height -of csv=p=0 "$work/m.mp4")
echo "mp4: $frames"
[ "$frames" = "320,180,10" ] || { echo "unexpected video: $frames"; exit 1; }
"$coulomb" render "$work/m.jsonl" --scene "$configs/scenes/msl.xml" --frames "$work/png" --every 30 --width 320 --height 180
count=$(ls "$work/png" | grep -c '^frame_.*\.png$')
[ "$count" -eq 4 ] || { echo "expected 4 PNG frames, got $count"; exit 1; }
# The picture is mostly the green field, not a black or blank buffer.
ffmpeg -loglevel error -i "$work/png/frame_00001.png" -f rawvideo -pix_fmt rgb24 "$work/frame.rgb"
python3 - "$work/frame.rgb" <<'PY'
import sys
data = open(sys.argv[1], 'rb').read()
px = [data[i:i + 3] for i in range(0, len(data), 3)]
green = sum(1 for p in px if p[1] > p[0] + 30 and p[1] > p[2] + 30)
print(f"green pixels: {green / len(px):.0%}")
sys.exit(0 if green > 0.3 * len(px) else 1)
PY
echo "render OK"
