#!/usr/bin/env bash
# render_smoke_test.sh ODORI OUT_DIR: renders the demo's first second end to
# end (OSMesa, ffmpeg) and re-renders it with `odori render`; asserts the
# files of DESIGN.md §3 exist and the exit statuses are a verdict (0 or 1).
set -uo pipefail
odori=$1 out=$2
rm -rf "$out" "$out".tmp-*
"$odori" run experiments/demo.yaml --quick --out "$out" \
  --set motion.duration_s=1 --set refine.levels=0 --set render.fps=10
status=$?
fail() { echo "render_smoke_test: $*" >&2; exit 1; }
[ "$status" -le 1 ] || fail "odori run exited $status"
for f in summary.json spline.json reference.csv replay.csv config.resolved.yaml video.mp4 contact_sheet.png \
         frames/000000.png plots/RARM_JOINT0.png report.html; do
  [ -s "$out/$f" ] || fail "$out/$f is missing or empty"
done
ls "$out".tmp-* >/dev/null 2>&1 && fail "a temporary directory was left behind"
frames=$(ls "$out/frames" | wc -l)
[ "$frames" -ge 10 ] || fail "only $frames frames for 1 s at 10 fps"
grep -q '<video id="video" src="video.mp4"' "$out/report.html" || fail "report.html does not show the video"
[ -s "$(dirname "$out")/index.html" ] || fail "no index.html beside the results directory"
# the re-render: another camera and size, no refit; it rewrites report.html
rm "$out/report.html"
"$odori" render "$out" --camera side --width 160 --height 120 || fail "odori render exited $?"
[ -s "$out/video.mp4" ] || fail "odori render left no video.mp4"
grep -q '<video id="video" src="video.mp4"' "$out/report.html" || fail "odori render did not rewrite report.html"
/usr/bin/python3 - "$out/frames/000000.png" <<'PY' || fail "re-rendered frame has the wrong size"
import struct, sys
with open(sys.argv[1], "rb") as f:
    head = f.read(24)
w, h = struct.unpack(">II", head[16:24])
sys.exit(0 if (w, h) == (160, 120) else 1)
PY
echo "render_smoke_test: ok ($frames frames)"
