#!/usr/bin/env bash
# Real-window test of the wrist target: the editor opens the demo grab space with a target
# (--target), solves it, and real mouse drags (xdotool, through XTEST) on the Target row's
# X and Y fields move the target; each move re-solves, as the --log lines
#   solve target=wrist_end=X,Y,Z point=A,B error=E
# say, with a new point each time. Then the gizmo: paused, a real drag of the target's marker
# in the 3D view (where `gizmo x=X y=Y` says it is) raises the target and re-solves. A real F12
# screenshot must then show the plot with the solved-point marker (yellow) and the skeleton.
# Args: MANIMO GUI_PNG_CHECK OUT_DIR SOURCE_DIR
set -euo pipefail
manimo="$1" check="$2" out="$3" src="$4"
rm -rf "$out" && mkdir -p "$out/config" "$out/cache"
cd "$out"
export XDG_CONFIG_HOME="$out/config" XDG_CACHE_HOME="$out/cache"
log="$out/target.log"
"$manimo" --log --width 1280 --height 720 --target wrist_end=-20,120,40 \
  "$src/assets/demo/spaces/grab.space" >"$log" 2>"$out/target.err" &
pid=$!
stop() { kill "$pid" 2>/dev/null || true; wait "$pid" 2>/dev/null || true; }
trap stop EXIT
wid=$(timeout 30 xdotool search --sync --onlyvisible --name '^Manimo' | head -1) || {
  echo "no editor window appeared"; cat "$out/target.err"; exit 1; }
solve_re='^solve target=wrist_end=[-+0-9.eE]+,[-+0-9.eE]+,[-+0-9.eE]+ point=[-+0-9.eE]+,[-+0-9.eE]+ error=[-+0-9.eE]+$'
for _ in $(seq 1 150); do grep -q "^solve " "$log" 2>/dev/null && break; sleep 0.2; done
grep -Eq "$solve_re" "$log" || { echo "no solve line at start; log was:"; cat "$log"; cat "$out/target.err"; exit 1; }
first=$(grep -m1 '^solve ' "$log")
echo "first:   $first"
# Where the Target row's fields are: the editor logs it (`layout target_x=X,Y target_y=X,Y`).
for _ in $(seq 1 50); do grep -q "^layout target_x=" "$log" && break; sleep 0.1; done
layout=$(grep -m1 '^layout target_x=' "$log") || { echo "no layout line; log was:"; cat "$log"; exit 1; }
tx=$(echo "$layout" | sed -E 's/.*target_x=([0-9]+),([0-9]+).*/\1 \2/')
ty=$(echo "$layout" | sed -E 's/.*target_y=([0-9]+),([0-9]+).*/\1 \2/')
drag() {  # x y dx: press, move in small steps like a hand, release
  local x=$1 y=$2 dx=$3 step
  # Hover first and hold the press a moment: ImGui sees the mouse once per frame.
  xdotool mousemove --window "$wid" "$x" "$y"; sleep 0.3
  xdotool mousedown 1; sleep 0.2
  for step in $(seq 1 10); do
    xdotool mousemove --window "$wid" $((x + dx * step / 10)) "$y"; sleep 0.03
  done
  xdotool mouseup 1
}
# X: +10 cm (0.25 cm a pixel). The first press into a freshly opened window can go to
# focusing it, so a drag that changed nothing is repeated (at most 3 times).
# A frame may be slow (a sanitizer build on a loaded machine re-solves in a second or more),
# so after a drag the test waits, up to 15 s, until the last solve line has moved the target
# coordinate by more than 1 cm (the drag asks for 10), rather than a fixed time.
last_coord() {  # index 0 (x) or 1 (y) of the last solve line's target
  grep '^solve ' "$log" | tail -1 | sed -E 's/^solve target=wrist_end=([^ ]+) .*/\1/' |
    cut -d, -f$(($1 + 1))
}
moved() {  # axis, start value, sign: true once the target moved past 1 cm that way
  local v; v=$(last_coord "$1")
  python3 -c "import sys; sys.exit(0 if $3 * (float('$v') - $2) > 1 else 1)"
}
wait_moved() {
  local _
  for _ in $(seq 1 150); do moved "$@" && return 0; sleep 0.1; done
  return 1
}
for _ in 1 2 3; do
  drag $tx 40
  wait_moved 0 -20 1 && break
done
drag $ty -40  # Y: -10 cm
wait_moved 1 120 -1 || true
sleep 0.5
mapfile -t lines < <(grep '^solve ' "$log")
echo "solves:  ${#lines[@]}"
[ "${#lines[@]}" -ge 3 ] || { echo "dragging the target did not re-solve; log was:"; cat "$log"; exit 1; }
for l in "${lines[@]}"; do
  [[ "$l" =~ $solve_re ]] || { echo "malformed solve line: $l"; exit 1; }
done
last="${lines[${#lines[@]}-1]}"
echo "last:    $last"
# The target moved right (x up) and down (y down), and the solved point moved with it.
python3 - "$first" "$last" <<'PY'
import re, sys
def parse(line):
    m = re.match(r'solve target=wrist_end=([^ ]+) point=([^ ]+) error=([^ ]+)$', line)
    return [float(v) for v in m.group(1).split(',')], [float(v) for v in m.group(2).split(',')], float(m.group(3))
t0, p0, e0 = parse(sys.argv[1]); t1, p1, e1 = parse(sys.argv[2])
# (how far depends on how many frames the loaded machine draws during the drag)
assert t1[0] > t0[0] + 1 and t1[1] < t0[1] - 1, (t0, t1)
assert abs(t1[2] - t0[2]) < 1e-9, (t0, t1)
assert p1 != p0, "the solved point did not move"
# A 2-D grab space reaches x and y; depth may miss by the space's bulge (docs/control.md).
assert e0 < 8 and e1 < 8, (e0, e1)
print("target moved", t0, "->", t1, "point", p0, "->", p1, "errors", e0, e1)
PY
# The gizmo in the 3D view: paused (Space), the editor logs where its marker is
# (`gizmo x=X y=Y`); a real drag from there 40 px up raises the target (its y), re-solving.
xdotool mousemove --window "$wid" 900 500; sleep 0.2
xdotool keydown --window "$wid" space; sleep 0.3; xdotool keyup --window "$wid" space
for _ in $(seq 1 50); do grep -q "^gizmo x=" "$log" && break; sleep 0.1; done
gizmo=$(grep '^gizmo x=' "$log" | tail -1) || { echo "no gizmo line once paused; log was:"; cat "$log"; exit 1; }
gx=$(echo "$gizmo" | sed -E 's/^gizmo x=(-?[0-9]+) y=(-?[0-9]+)$/\1/')
gy=$(echo "$gizmo" | sed -E 's/^gizmo x=(-?[0-9]+) y=(-?[0-9]+)$/\2/')
echo "gizmo:   $gizmo"
before_gizmo=$(grep -c '^solve ' "$log")
y_before=$(last_coord 1)
xdotool mousemove --window "$wid" "$gx" "$gy"; sleep 0.3
xdotool mousedown 1; sleep 0.2
for step in $(seq 1 10); do
  xdotool mousemove --window "$wid" "$gx" $((gy - 4 * step)); sleep 0.03
done
xdotool mouseup 1
wait_moved 1 "$y_before" 1 || {
  echo "dragging the gizmo did not raise the target; log was:"; cat "$log"; exit 1; }
after_gizmo=$(grep -c '^solve ' "$log")
echo "gizmo drag: $((after_gizmo - before_gizmo)) solves, target y $y_before -> $(last_coord 1)"
grep '^solve ' "$log" | tail -1 | grep -Eq "$solve_re" || { echo "malformed solve line"; exit 1; }
xdotool mousemove --window "$wid" 900 300 keydown --window "$wid" F12
sleep 0.3
xdotool keyup --window "$wid" F12
for _ in $(seq 1 50); do grep -q "^screenshot path=" "$log" && break; sleep 0.1; done
shot=$(grep -m1 "^screenshot path=" "$log" | sed 's/^screenshot path=//') || true
[ -n "$shot" ] || { echo "F12 did not log 'screenshot path=...'; log was:"; cat "$log"; exit 1; }
stop
trap - EXIT
case "$shot" in /*) ;; *) shot="$out/$shot" ;; esac
echo "F12 screenshot: $shot"
"$check" "$shot" size 1280 720 \
  busy plot 0.03 0.15 0.42 0.55 0.02 \
  hue marker 0.0 0.05 0.45 0.75 50 62 0.0003 \
  hue skeleton 0.46 0.05 0.99 0.75 15 45 0.002
