#!/usr/bin/env bash
# Window smoke test: starts the editor on DOC in a real GLFW window under Xvfb, waits for the window,
# takes a screenshot (kept as OUT_DIR/window_smoke.png), checks that the curves' colours are on it, then
# sends Ctrl+Q and expects the editor to exit 0 within a few seconds.
#   window_smoke.sh CONTINUUM_EXE DOC OUT_DIR
# Missing Xvfb, xdotool, ImageMagick or PIL, or no GL context under Xvfb: exit 77 with the reason on stderr;
# ctest runs this through skip_or_fail.sh, which makes that a skip, or a failure under CI=true.
set -u

if [ "${1:-}" = "--inner" ]; then
  shift
  exe=$1 doc=$2 out=$3
  log="$out/window_smoke.log"
  "$exe" "$doc" --size 1200x800 >"$log" 2>&1 &
  pid=$!
  if ! wid=$(timeout 20 xdotool search --sync --onlyvisible --name '^Continuum' 2>/dev/null | head -n 1) ||
    [ -z "$wid" ]; then
    echo "window_smoke: no Continuum window within 20 s; editor log:" >&2
    cat "$log" >&2
    if ! kill -0 "$pid" 2>/dev/null; then
      wait "$pid"
      code=$?
      # Exit 1 is the editor's "no window / no GL context" (an environment problem, not a bug).
      [ "$code" -eq 1 ] && exit 3
      exit 4
    fi
    kill "$pid"
    exit 4
  fi
  # The first frames take a moment on a software renderer: retry the screenshot until the curves show.
  shot="$out/window_smoke.png"
  ok=1
  for _ in $(seq 1 20); do
    sleep 0.25
    import -window root "$shot" 2>/dev/null || continue
    if /usr/bin/python3 - "$shot" "$doc" <<'PY'; then
import json, sys
from PIL import Image
shot, doc = sys.argv[1], sys.argv[2]
colours = {c["style"]["color"] for c in json.load(open(doc))["curves"]}
image = Image.open(shot).convert("RGB")
pixels = list(image.getdata())
def rgb(h): return tuple(int(h[i:i + 2], 16) for i in (1, 3, 5))
bad = []
for c in sorted(colours):
    want = rgb(c)
    n = sum(1 for p in pixels if max(abs(p[i] - want[i]) for i in range(3)) <= 40)
    print(f"window_smoke: {n} pixels of curve colour {c}", file=sys.stderr)
    if n < 100: bad.append(c)
panel = (218, 223, 230)
n = sum(1 for p in pixels if p == panel)
print(f"window_smoke: {n} pixels of panel colour", file=sys.stderr)
sys.exit(1 if bad or n < 10000 else 0)
PY
      ok=0
      break
    fi
  done
  if [ "$ok" -ne 0 ]; then
    echo "window_smoke: the screenshot $shot does not show the curves and the panel" >&2
    kill "$pid" 2>/dev/null
    exit 4
  fi
  echo "window_smoke: screenshot $shot shows the curves; sending Ctrl+Q" >&2
  xdotool windowfocus --sync "$wid" 2>/dev/null || true
  xdotool key --clearmodifiers ctrl+q
  for _ in $(seq 1 50); do
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  if kill -0 "$pid" 2>/dev/null; then
    echo "window_smoke: the editor did not exit within 5 s of Ctrl+Q" >&2
    kill "$pid"
    exit 4
  fi
  wait "$pid"
  code=$?
  if [ "$code" -ne 0 ]; then
    echo "window_smoke: the editor exited $code after Ctrl+Q; log:" >&2
    cat "$log" >&2
    exit 4
  fi
  echo "window_smoke: the editor exited 0 after Ctrl+Q" >&2
  exit 0
fi

exe=${1:?usage: window_smoke.sh CONTINUUM_EXE DOC OUT_DIR}
doc=${2:?usage: window_smoke.sh CONTINUUM_EXE DOC OUT_DIR}
out=${3:?usage: window_smoke.sh CONTINUUM_EXE DOC OUT_DIR}
mkdir -p "$out"

cannot_run() {
  echo "window_smoke: $1" >&2
  exit 77
}

for tool in xvfb-run xdotool import; do
  command -v "$tool" >/dev/null 2>&1 || cannot_run "$tool is not installed (Debian: xvfb xauth xdotool imagemagick)"
done
/usr/bin/python3 -c 'import PIL' 2>/dev/null || cannot_run "python3-pil is not installed"

xvfb-run -a -s "-screen 0 1600x1000x24" bash "$0" --inner "$exe" "$doc" "$out"
code=$?
# Inner exit codes: 0 passed, 3 the editor had no window / GL context, 4 the test failed; anything else is
# xvfb-run's own failure (Xvfb did not start).
case $code in
  0) exit 0 ;;
  3) cannot_run "the editor could not open a window with a GL 3.3 context under Xvfb (see $out/window_smoke.log)" ;;
  4) exit 1 ;;
  *) cannot_run "Xvfb did not start (xvfb-run exited $code)" ;;
esac
