#!/usr/bin/env bash
# Real-window test: the 3D view drawn straight into the window (the default: from an ImGui
# draw callback, into the preserved back buffer, into the compositor's canvas with
# --ui-canvas, or with --full-redraw) shows the same picture as the view rendered into a
# texture the ui shows as an image (--view-texture). The benchmark scene (two skeletons,
# trails, 5000 plot points) advances by a fixed step a frame, so every run draws the same frames.
# Run under an X server (CTest wraps it in xvfb-run). Args: MANIMO GUI_PNG_CHECK OUT_DIR
set -euo pipefail
manimo="$1" check="$2" out="$3"
mkdir -p "$out"
export XDG_CONFIG_HOME="$out/config" XDG_CACHE_HOME="$out/cache"
run() {  # NAME [OPTIONS...]: a screenshot of the benchmark scene's 10th settled frame
  local name="$1"; shift
  rm -f "$out/$name.png"
  "$manimo" --width 1280 --height 720 --bench-frames 100000 --bench-step 0.0166667 \
    --screenshot "$out/$name.png" "$@" >"$out/$name.log" 2>"$out/$name.err" || {
    echo "manimo $* failed:"; cat "$out/$name.err"; exit 1; }
}
# How each run draws the view, from the benchmark's summary line.
drawn() { "$manimo" --width 1280 --height 720 --bench-frames 3 "$@" | grep -o 'view_drawn=[a-z_]*'; }
[ "$(drawn)" = view_drawn=into_window ] || { echo "the view is not drawn into the window"; exit 1; }
[ "$(drawn --ui-canvas)" = view_drawn=into_window ] || { echo "--ui-canvas: not into the window"; exit 1; }
[ "$(drawn --view-texture)" = view_drawn=texture ] || { echo "--view-texture: not a texture"; exit 1; }
run direct
run canvas --ui-canvas
run full --full-redraw
run texture --view-texture
# The view (right of the plot, above the playback panel) holds the ground and both skeletons
# (orange: render::kSynthesisedColor, blue: kPreviewColor).
"$check" "$out/direct.png" size 1280 720 \
  busy view 0.46 0.06 0.99 0.79 0.30 \
  hue synthesised 0.46 0.06 0.99 0.79 15 40 0.002 \
  hue preview 0.46 0.06 0.99 0.79 195 225 0.002
# The same picture every way: a few silhouette pixels may round differently where the view's
# corner is not at the framebuffer's origin; the whole window otherwise within 2 of 255.
for other in canvas full texture; do
  "$check" "$out/direct.png" match "$other" "$out/$other.png" 0.46 0.06 0.99 0.79 2 0.999 \
    match "$other-window" "$out/$other.png" 0 0 1 1 2 0.999
done
