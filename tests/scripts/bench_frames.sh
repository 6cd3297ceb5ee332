#!/usr/bin/env bash
# The editor's frame time in its real window (issue 12; docs/performance.md "Editor frame time"): the time
# from the start of one frame to the start of the next while a knot of a 10⁴-knot interpolate curve is dragged
# with its curvature comb and the curvature plot open, with the canvas drawn by render::Renderer (ours) and by
# app::NaiveCanvas (--naive-canvas: every curve through ImGui's draw list, AddBezierCubic per segment, the
# comb's teeth and envelopes as ImGui lines, the glyphs as ImGui shapes, all of it every frame), in one run,
# the two interleaved round by round.
#
#   bench_frames.sh CONTINUUM_EXE [--quick] [--rounds N] [--knots N] [--drag-seconds S] [--only fast|naive] [--out DIR] [--check]
#
# Each run: Xvfb (1600x1000, no window manager), the editor at --size 1500x950 --ui-scale 1 on the scene
# (make_edit_bench_inputs.py's spiral, point i at radius 1 + i/n and angle i/100, as an interpolate curve with
# its comb on) with --view fixed so that 1 world unit is 140 px and the origin is at the canvas centre, with
# --frame-log (which also turns vsync off). Ctrl+Shift+K opens the curvature plot; xdotool then presses knot
# n/2 (its pixel known from the layout of app/ui_style.hpp at UI scale 1), moves it around a circle of 30 px in
# steps of 20 ms for S seconds (default 3), or longer when frames are slow (8 times the time the plot took to
# show, up to 60 s, so that a naive run has frames to count), and releases it; Ctrl+Z makes the document clean again and Ctrl+Q
# quits, which writes the log. The frames counted are those during the drag, but for the first (the press,
# which selects the knot) and the last (the release, which records the edit).
#
# It prints one line per run (drag frames, median and 90th percentile of the frame time, frames per second =
# 1000 / median, and the medians of the process's CPU time per frame, all threads: llvmpipe's too, of the
# frame's CPU work on the main thread, its canvas and ImGui parts, and of the swap, in which llvmpipe
# rasterizes) and the ratio naive / ours, over all rounds and per round. --check exits 1 unless ours is at
# least 5 times faster than naive and at least 30 frames per second. The logs and screenshots stay in DIR
# (default: a new temporary folder, printed).
#
# --quick (the ctest smoke entry): 200 knots, 1 round, a 1 s drag; it checks that both runs logged frames
# during the drag and that both canvases show the same picture before it (every inked pixel of each within
# 2 px of the other's ink), and sets no goal.
#
# Missing Xvfb, xdotool, ImageMagick or PIL, or no GL context under Xvfb: exit 77 (skip_or_fail.sh decides).
set -u

here=$(cd "$(dirname "$0")" && pwd)
# The window and its layout at UI scale 1 (app/ui_style.hpp): top bar 70, side panel 360, status bar 34,
# plot 230; the canvas is x 0..1140, y 70..916 without the plot and 70..686 with it.
win_w=1500 win_h=950
canvas_w=1140 canvas_top=70 canvas_h=846 canvas_h_plot=616
scale=140

if [ "${1:-}" = "--inner" ]; then
  shift
  exe=$1 doc=$2 out=$3 view=$4 kx=$5 ky=$6 drag=$7 quick=$8
  shift 8
  runs=("$@")  # fast-1 naive-1 fast-2 ...
  fail() {
    echo "bench_frames: $1" >&2
    [ -n "${pid:-}" ] && kill "$pid" 2>/dev/null
    exit 4
  }
  shot() {  # shot FILE: the window's client area
    import -window root -crop "${win_w}x${win_h}+$X+$Y" "$1" 2>/dev/null
  }
  # Waits (up to 120 s: a naive frame of the full scene takes seconds) until the plot panel covers the canvas's
  # lower part: its light grey where the canvas was.
  wait_for_plot() {
    for _ in $(seq 1 600); do
      sleep 0.2
      shot "$1" || continue
      /usr/bin/python3 - "$1" $((canvas_top + canvas_h - 20)) <<'PY' && return 0
import sys
from PIL import Image
image = Image.open(sys.argv[1]).convert("RGB")
p = image.getpixel((10, int(sys.argv[2])))
sys.exit(0 if max(abs(p[0] - 218), abs(p[1] - 223), abs(p[2] - 230)) <= 12 else 1)
PY
    done
    return 1
  }
  for run in "${runs[@]}"; do
    canvas=${run%-*}
    flag=()
    [ "$canvas" = naive ] && flag=(--naive-canvas)
    log="$out/frames-$run.log"
    rm -f "$log"
    "$exe" "$doc" --size ${win_w}x${win_h} --ui-scale 1 --view="$view" --frame-log "$log" "${flag[@]}" \
      >"$out/editor-$run.txt" 2>&1 &
    pid=$!
    if ! wid=$(timeout 60 xdotool search --sync --onlyvisible --name '^Continuum' 2>/dev/null | head -n 1) ||
      [ -z "$wid" ]; then
      echo "bench_frames: no Continuum window within 60 s; editor output:" >&2
      cat "$out/editor-$run.txt" >&2
      if ! kill -0 "$pid" 2>/dev/null; then
        wait "$pid"
        [ $? -eq 1 ] && exit 3  # No window or GL context: the environment, not a bug.
      fi
      fail "the editor did not open its window"
    fi
    eval "$(xdotool getwindowgeometry --shell "$wid")"  # X, Y: the client area's top-left corner.
    # The pointer over the canvas, away from the curve (keys go to the window under it: no window manager).
    xdotool mousemove $((X + 40)) $((Y + canvas_top + 40))
    sleep 0.5
    asked=$(date +%s.%N)
    xdotool key --clearmodifiers ctrl+shift+k
    wait_for_plot "$out/before-$run.png" || fail "$run: the curvature plot did not open (Ctrl+Shift+K)"
    # The plot took one or two frames to show (and a screenshot or two): a drag of 8 times that, up to a
    # minute, has a few frames to count (a naive frame of the full scene takes seconds). Not in --quick.
    delay=$(/usr/bin/python3 -c "print('%.2f' % ($(date +%s.%N) - $asked))")
    seconds=$(/usr/bin/python3 -c "print('%.1f' % max($drag, 0 if $quick else min(60, 8 * $delay)))")
    settle=$(/usr/bin/python3 -c "print('%.1f' % max(1, 1.5 * $delay))")  # A frame or more.
    echo "$seconds" >"$out/drag-seconds-$run.txt"
    # Press the knot, wait for the press to be seen, then the drag: one xdotool command, a step every 20 ms.
    xdotool mousemove $((X + kx)) $((Y + ky))
    sleep "$settle"
    xdotool mousedown 1
    sleep "$settle"
    path=$(/usr/bin/python3 -c "
import math
for i in range(1, round($seconds / 0.02) + 1):
    a = 2 * math.pi * i / 60  # A turn every 60 steps.
    print('mousemove %d %d sleep 0.02' % ($X + $kx + round(30 * math.sin(a)), $Y + $ky + round(30 * (1 - math.cos(a)))))
")
    # shellcheck disable=SC2086  # The steps are words.
    xdotool $path
    xdotool mouseup 1
    sleep "$settle"
    # Undo the drag (the document is clean again), then quit; the log is written at exit.
    xdotool key --clearmodifiers ctrl+z
    sleep 0.5
    xdotool key --clearmodifiers ctrl+q
    for _ in $(seq 1 600); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.2
    done
    kill -0 "$pid" 2>/dev/null && fail "$run: the editor did not exit within 120 s of Ctrl+Q"
    wait "$pid"
    code=$?
    pid=
    [ "$code" -eq 0 ] || fail "$run: the editor exited $code (see $out/editor-$run.txt)"
    [ -s "$log" ] || fail "$run: no frame log"
    echo "bench_frames: $run done (a drag of $seconds s)" >&2
  done
  exit 0
fi

usage="usage: bench_frames.sh CONTINUUM_EXE [--quick] [--rounds N] [--knots N] [--drag-seconds S] [--only fast|naive] [--out DIR] [--check]"
exe=${1:?$usage}
shift
quick=0 rounds=3 knots=10000 drag=3 out= check=0 only=
while [ $# -gt 0 ]; do
  case $1 in
    --quick) quick=1 rounds=1 knots=200 drag=1 ;;
    --rounds) rounds=${2:?$usage} && shift ;;
    --knots) knots=${2:?$usage} && shift ;;
    --drag-seconds) drag=${2:?$usage} && shift ;;
    --only) only=${2:?$usage} && shift ;;
    --out) out=${2:?$usage} && shift ;;
    --check) check=1 ;;
    *) echo "$usage" >&2 && exit 2 ;;
  esac
  shift
done
cannot_run() {
  echo "bench_frames: $1" >&2
  exit 77
}
for tool in xvfb-run xdotool import; do
  command -v "$tool" >/dev/null 2>&1 || cannot_run "$tool is not installed (Debian: xvfb xauth xdotool imagemagick)"
done
/usr/bin/python3 -c 'import PIL' 2>/dev/null || cannot_run "python3-pil is not installed"
[ -n "$out" ] || out=$(mktemp -d /tmp/bench_frames.XXXXXX)
mkdir -p "$out"

# The scene, the view (the canvas without the plot at $scale px per unit, centred on the origin) and the pixel
# of knot n/2 in the window once the plot is open (the view keeps its centre at the canvas's centre).
doc="$out/spiral-$knots.continuum.json"
read -r view kx ky < <(/usr/bin/python3 - "$here" "$doc" "$knots" $scale $((canvas_w / 2)) $((canvas_top + canvas_h_plot / 2)) $canvas_w $canvas_h <<'PY'
import json, math, os, sys
sys.path.insert(0, sys.argv[1])
from make_edit_bench_inputs import write_spiral
path, n, scale, cx, cy = sys.argv[2], int(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5]), float(sys.argv[6])
points_path = path + ".points.json"
write_spiral(points_path, n)
with open(points_path) as f:
    points = json.load(f)["points"]
os.remove(points_path)
t = [0.0]
for a, b in zip(points, points[1:]):
    t.append(t[-1] + math.dist(a, b))
doc = {"format": "continuum-document", "version": 1, "view": {"x0": -1.5, "y0": -1.0, "x1": 1.5, "y1": 1.0},
       "curves": [{"id": 1, "closed": False, "kind": "interpolate",
                   "knots": [{"id": i + 2, "p": p, "t": t[i]} for i, p in enumerate(points)],
                   "interpolation": {"parameterization": "chordal", "end": ["natural", "natural"]},
                   "comb": {"on": True, "scale": "auto", "density": 16},
                   "style": {"width": 2, "color": "#1f3a93"}}]}
with open(path, "w") as f:
    json.dump(doc, f)
hw, hh = float(sys.argv[7]) / 2 / scale, float(sys.argv[8]) / 2 / scale
x, y = points[n // 2]
print("%.9g,%.9g,%.9g,%.9g" % (-hw, -hh, hw, hh), round(cx + scale * x), round(cy - scale * y))
PY
)
[ -n "${ky:-}" ] || { echo "bench_frames: could not write the scene" >&2 && exit 1; }

runs=()
for r in $(seq 1 "$rounds"); do
  [ "$only" = naive ] || runs+=("fast-$r")
  [ "$only" = fast ] || runs+=("naive-$r")
done
echo "bench_frames: $knots knots, $rounds round(s), ${drag} s drags of knot $((knots / 2)) at window pixel ($kx, $ky); output in $out" >&2
load_before=$(cut -d' ' -f1 /proc/loadavg)
xvfb-run -a -s "-screen 0 1600x1000x24" bash "$0" --inner "$exe" "$doc" "$out" "$view" "$kx" "$ky" "$drag" "$quick" "${runs[@]}"
code=$?
case $code in
  0) ;;
  3) cannot_run "the editor could not open a window with a GL 3.3 context under Xvfb (see $out/editor-*.txt)" ;;
  4) exit 1 ;;
  *) cannot_run "Xvfb did not start (xvfb-run exited $code)" ;;
esac
load_after=$(cut -d' ' -f1 /proc/loadavg)

/usr/bin/python3 - "$out" "$quick" "$check" "$load_before" "$load_after" $canvas_top $canvas_w $canvas_h_plot \
  "${runs[@]}" <<'PY'
import statistics, sys

from PIL import Image

out, quick, check, load0, load1 = sys.argv[1], sys.argv[2] == "1", sys.argv[3] == "1", sys.argv[4], sys.argv[5]
top, width, height = (int(v) for v in sys.argv[6:9])
runs = sys.argv[9:]


def percentile(values, q):
    s = sorted(values)
    return s[min(len(s) - 1, int(q * len(s)))]


def drag_frames(run):
    """Columns of the frames during the drag, but for its first (the press) and last (the release)."""
    rows = []
    with open("%s/frames-%s.log" % (out, run)) as f:
        header = None
        for line in f:
            if line.startswith("# frame"):
                header = line[2:].split()
            elif not line.startswith("#"):
                rows.append(dict(zip(header, (float(v) for v in line.split()))))
    dragging = [i for i, row in enumerate(rows) if row["dragging"] == 1]
    if not dragging:
        return []
    # The frames of the one drag, from the frame after the press to the one before the release.
    return rows[dragging[0] + 1 : dragging[-1]]


failed = []
stats = {}
print("| run | drag | frames | median | p90 | frames/s | process CPU | CPU work | canvas | ImGui pass | swap |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
for run in runs:
    frames = drag_frames(run)
    if not frames:
        failed.append("%s: no frame during the drag" % run)
        continue
    t = [f["frame_ms"] for f in frames]
    stats[run] = t
    with open("%s/drag-seconds-%s.txt" % (out, run)) as f:
        seconds = f.read().strip()
    stage = lambda name: statistics.median(f[name] for f in frames)
    print("| %s | %s s | %d | %.1f ms | %.1f ms | %.1f | %.1f ms | %.1f ms | %.1f ms | %.1f ms | %.1f ms |" % (
        run, seconds, len(t), statistics.median(t), percentile(t, 0.9), 1000.0 / statistics.median(t),
        stage("cpu_ms"), stage("work_ms"), stage("canvas_ms"), stage("imgui_ms"), stage("swap_ms")))

summary = {}
for canvas in ("fast", "naive"):
    t = [v for run in runs if run.startswith(canvas + "-") and run in stats for v in stats[run]]
    if t:
        summary[canvas] = statistics.median(t)
        print("%s: median %.1f ms, p90 %.1f ms, %.1f frames/s (%d frames)" % (
            "ours" if canvas == "fast" else "naive", summary[canvas], percentile(t, 0.9), 1000.0 / summary[canvas],
            len(t)))
print("load average %s before, %s after" % (load0, load1))
if not failed and len(summary) == 2:
    per_round = [statistics.median(stats["naive-" + run[5:]]) / statistics.median(stats[run])
                 for run in runs if run.startswith("fast-")]
    ratio = summary["naive"] / summary["fast"]
    fps = 1000.0 / summary["fast"]
    print("naive / ours = %.2f (per round %s)" % (ratio, ", ".join("%.2f" % r for r in per_round)))
    if check and (ratio < 5.0 or fps < 30.0):
        failed.append("goal missed: naive / ours = %.2f (goal >= 5), ours %.1f frames/s (goal >= 30)" % (ratio, fps))
elif check and not failed:
    failed.append("--check needs both canvases")

if quick:
    # Both canvases draw the same picture, on the canvas before the drag: every inked pixel of each (darker
    # than 160 of 255) lies within 2 px of a mark of the other (darker than 200, or tinted: red comb or green
    # glyph), which allows for their anti-aliasing and ImGui's own tessellation, and for the alpha of dense
    # comb teeth: the renderer thins teeth closer than a pixel, so its comb is lighter where ImGui's is opaque.
    from PIL import ImageFilter

    def masks(path):
        image = Image.open(path).convert("RGB").crop((0, top, width, top + height))
        inked, marked = [], []
        for r, g, b in image.getdata():
            lum = 0.299 * r + 0.587 * g + 0.114 * b
            inked.append(lum < 160)
            marked.append(lum < 200 or abs(r - g) > 25)
        near = Image.new("L", image.size)
        near.putdata([255 if m else 0 for m in marked])
        near = near.filter(ImageFilter.MaxFilter(5))  # Within 2 px.
        return inked, list(near.getdata())

    fast_masks, naive_masks = masks("%s/before-fast-1.png" % out), masks("%s/before-naive-1.png" % out)
    for name, (inked, _), (_, near) in (("ours", fast_masks, naive_masks), ("naive", naive_masks, fast_masks)):
        total = sum(inked)
        inside = sum(1 for i, n in zip(inked, near) if i and n)
        share = inside / total if total else 0.0
        print("%s: %d inked pixels, %.4f of them within 2 px of the other canvas's marks" % (name, total, share))
        if total < 1000 or share < 0.99:
            failed.append("the canvases differ: %s has %d inked pixels, %.4f near the other's marks" % (name, total, share))

for f in failed:
    print("bench_frames: " + f, file=sys.stderr)
sys.exit(1 if failed else 0)
PY
