#!/usr/bin/env bash
# Editing in the real window: starts the editor under Xvfb (no window manager) on DOC in presentation mode at
# 800x600 with the view [-4, 4] x [-3, 3] (100 px per unit, world origin at window pixel (400, 300)), drags
# knot 11 from world (1, 0.5) = pixel (500, 250) to pixel (600, 150) with xdotool's mouse, and checks on
# screenshots that the knot's glyph left (500, 250) and is at (600, 150); then Ctrl+Z puts it back, Shift+C
# makes it a C⁰ square (orange) and Ctrl+S saves: the file must be DOC with knot 11's mode "c0" and nothing
# else changed (the editor works on a copy of DOC in OUT_DIR). Shift+S (G¹) then leaves unsaved changes:
# Ctrl+Q asks and does not quit; after Escape and Ctrl+Z (back at the saved state, clean) Ctrl+Q quits with
# exit 0, having written nothing into its working directory (no imgui.ini). Screenshots go to
# OUT_DIR/window_edit-*.png.
#   window_edit.sh CONTINUUM_EXE DOC OUT_DIR
# Missing Xvfb, xdotool, ImageMagick or PIL, or no GL context: exit 77 (skip_or_fail.sh decides).
set -u

if [ "${1:-}" = "--inner" ]; then
  shift
  exe=$1 source=$2 out=$3
  doc="$out/window_edit.continuum.json"
  cp "$source" "$doc" || exit 4
  log="$out/window_edit.log"
  # From an empty working directory, which must stay empty (no imgui.ini, nothing else).
  work="$out/window_edit-cwd"
  rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 4
  "$exe" "$doc" --size 800x600 --view -4,-3,4,3 --presentation >"$log" 2>&1 &
  pid=$!
  if ! wid=$(timeout 20 xdotool search --sync --onlyvisible --name '^Continuum' 2>/dev/null | head -n 1) ||
    [ -z "$wid" ]; then
    echo "window_edit: no Continuum window within 20 s; editor log:" >&2
    cat "$log" >&2
    kill -0 "$pid" 2>/dev/null && kill "$pid"
    wait "$pid"
    [ $? -eq 1 ] && exit 3
    exit 4
  fi
  eval "$(xdotool getwindowgeometry --shell "$wid")"  # X, Y: the client area's top-left corner on the screen.
  fail() {
    echo "window_edit: $1 (screenshots in $out)" >&2
    kill "$pid" 2>/dev/null
    exit 4
  }
  # expect NAME "x,y,colour,present ..." — waits for the window to show it (a software renderer is slow).
  expect() {
    local name=$1 checks=$2
    for _ in $(seq 1 40); do
      sleep 0.15
      import -window root -crop "800x600+$X+$Y" "$out/window_edit-$name.png" 2>/dev/null || continue
      /usr/bin/python3 - "$out/window_edit-$name.png" "$checks" <<'PY' && return 0
import sys
from PIL import Image
image = Image.open(sys.argv[1]).convert("RGB")
colours = {"blue": (28, 110, 214), "orange": (232, 89, 12)}
ok = True
for check in sys.argv[2].split():
    x, y, colour, present = check.split(",")
    p = image.getpixel((int(x), int(y)))
    near = max(abs(p[i] - colours[colour][i]) for i in range(3)) <= 40
    if near != (present == "yes"):
        ok = False
sys.exit(0 if ok else 1)
PY
    done
    fail "screenshot $name: expected $checks"
  }
  expect before "500,250,blue,yes 600,150,blue,no"
  xdotool mousemove $((X + 500)) $((Y + 250))
  sleep 0.2
  xdotool mousedown 1
  for step in 1 2 3 4 5; do
    xdotool mousemove $((X + 500 + 20 * step)) $((Y + 250 - 20 * step))
    sleep 0.05
  done
  xdotool mouseup 1
  xdotool mousemove $((X + 790)) $((Y + 590))  # Away, so that no hover ring hides the glyph's colour.
  expect dragged "500,250,blue,no 600,150,blue,yes"
  xdotool key --clearmodifiers ctrl+z
  expect undone "500,250,blue,yes 600,150,blue,no"
  xdotool key --clearmodifiers shift+c
  expect corner "500,250,orange,yes"
  # Ctrl+S writes the document over its file: the source with knot 11 a C⁰ knot, everything else as it was.
  xdotool key --clearmodifiers ctrl+s
  saved=no
  for _ in $(seq 1 50); do
    sleep 0.1
    /usr/bin/python3 - "$source" "$doc" <<'PY' && saved=yes && break
import json, sys
expected, saved = (json.load(open(p)) for p in sys.argv[1:3])
for curve in expected["curves"]:
    for knot in curve["knots"]:
        if knot["id"] == 11:
            knot["mode"] = "c0"
def close(a, b):
    if isinstance(a, dict):
        return isinstance(b, dict) and all(k in b and close(a[k], b[k]) for k in a)
    if isinstance(a, list):
        return isinstance(b, list) and len(a) == len(b) and all(close(x, y) for x, y in zip(a, b))
    if isinstance(a, float) or isinstance(b, float):
        return abs(a - b) <= 1e-9
    return a == b
sys.exit(0 if close(expected, saved) else 1)
PY
  done
  [ "$saved" = yes ] || fail "Ctrl+S did not write the expected document to $doc"
  # Unsaved changes again (G¹): Ctrl+Q asks instead of quitting; Escape cancels the question.
  xdotool key --clearmodifiers shift+s
  sleep 0.3
  xdotool key --clearmodifiers ctrl+q
  sleep 1
  kill -0 "$pid" 2>/dev/null || fail "Ctrl+Q with unsaved changes quit without asking"
  xdotool key --clearmodifiers Escape
  sleep 0.3
  # Undo the mode change: back at the saved state, clean, so Ctrl+Q quits at once.
  xdotool key --clearmodifiers ctrl+z
  expect clean "500,250,orange,yes"
  xdotool key --clearmodifiers ctrl+q
  for _ in $(seq 1 50); do
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  kill -0 "$pid" 2>/dev/null && fail "the editor did not exit within 5 s of Ctrl+Q"
  wait "$pid"
  code=$?
  [ "$code" -eq 0 ] || fail "the editor exited $code after Ctrl+Q"
  left=$(ls -A "$work")
  [ -z "$left" ] || fail "the editor wrote into its working directory: $left"
  echo "window_edit: drag, undo, a mode key, Ctrl+S and quitting worked in the real window" >&2
  exit 0
fi

exe=${1:?usage: window_edit.sh CONTINUUM_EXE DOC OUT_DIR}
doc=${2:?usage: window_edit.sh CONTINUUM_EXE DOC OUT_DIR}
out=${3:?usage: window_edit.sh CONTINUUM_EXE DOC OUT_DIR}
mkdir -p "$out"
cannot_run() {
  echo "window_edit: $1" >&2
  exit 77
}
for tool in xvfb-run xdotool import; do
  command -v "$tool" >/dev/null 2>&1 || cannot_run "$tool is not installed (Debian: xvfb xauth xdotool imagemagick)"
done
/usr/bin/python3 -c 'import PIL' 2>/dev/null || cannot_run "python3-pil is not installed"
xvfb-run -a -s "-screen 0 1600x1000x24" bash "$0" --inner "$exe" "$doc" "$out"
code=$?
case $code in
  0) exit 0 ;;
  3) cannot_run "the editor could not open a window with a GL 3.3 context under Xvfb (see $out/window_edit.log)" ;;
  4) exit 1 ;;
  *) cannot_run "Xvfb did not start (xvfb-run exited $code)" ;;
esac
