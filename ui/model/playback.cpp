#include "ui/model/playback.h"

#include <algorithm>
#include <cmath>

#include "core/motion/frame_time.h"

namespace manimo::ui {

double playback_duration_s(const Playback& p) {
  if (p.frame_count <= 0) return 0;
  return (p.cyclic ? p.frame_count : p.frame_count - 1) * p.frame_time_s;
}

void playback_advance(Playback& p, double dt_s) {
  const double duration = playback_duration_s(p);
  if (!p.playing || duration <= 0 || !(dt_s > 0)) return;
  p.time_s += dt_s * p.speed;
  if (p.time_s >= duration) {
    if (p.loop || p.cyclic) {
      const double wraps = std::floor(p.time_s / duration);
      p.time_s -= wraps * duration;
      if (p.cyclic) p.loops_completed += static_cast<int>(wraps);
    } else {
      p.time_s = duration;
      p.playing = false;
    }
  } else if (p.time_s < 0) {  // negative speed plays backwards
    if (p.loop || p.cyclic) {
      const double wraps = std::ceil(-p.time_s / duration);
      p.time_s += wraps * duration;
      if (p.cyclic) p.loops_completed -= static_cast<int>(wraps);
    } else {
      p.time_s = 0;
      p.playing = false;
    }
  }
}

double playback_phase(const Playback& p) {
  const double duration = playback_duration_s(p);
  if (duration <= 0) return 0;
  return std::clamp(p.time_s / duration, 0.0, 1.0);
}

void playback_set_phase(Playback& p, double phase) {
  p.time_s = std::clamp(phase, 0.0, 1.0) * playback_duration_s(p);
}

void playback_set_motion(Playback& p, int frame_count, double frame_time_s, bool cyclic) {
  const double phase = playback_phase(p);
  p.frame_count = std::max(0, frame_count);
  // Files with absurd frame times are refused on reading; clamp anyway, so durations and
  // times stay finite whatever a caller passes.
  p.frame_time_s =
      frame_time_s > 0 ? std::clamp(frame_time_s, kMinFrameTimeS, kMaxFrameTimeS) : 1.0 / 30.0;
  p.cyclic = cyclic;
  playback_set_phase(p, phase);
}

void playback_step(Playback& p, int frames) {
  p.playing = false;
  if (p.frame_count <= 0) return;
  const int span = p.cyclic ? p.frame_count : p.frame_count - 1;
  if (span <= 0) return;
  int f = playback_frame(p) + frames;
  if (p.loop || p.cyclic)
    f = ((f % span) + span) % span;
  else
    f = std::clamp(f, 0, span);
  p.time_s = f * p.frame_time_s;
}

FramePosition playback_frame_position(const Playback& p) {
  FramePosition fp;
  if (p.frame_count <= 0) return fp;
  double f = p.time_s / p.frame_time_s;
  if (!std::isfinite(f)) f = 0;  // never convert NaN or infinity to a frame index
  fp.frame_a = static_cast<int>(std::clamp(std::floor(f), 0.0, p.frame_count - 1.0));
  fp.t = std::clamp(f - fp.frame_a, 0.0, 1.0);
  fp.frame_b = fp.frame_a + 1;
  if (fp.frame_b >= p.frame_count) {
    if (p.cyclic) {
      fp.frame_b = 0;
    } else {
      fp.frame_b = p.frame_count - 1;
      fp.t = 0;
    }
  }
  return fp;
}

int playback_frame(const Playback& p) {
  if (p.frame_count <= 0) return 0;
  double t = p.time_s / p.frame_time_s;
  if (!std::isfinite(t)) t = 0;
  // The frame being shown (the pose blends from it towards the next), not the nearest one:
  // rounding would name frame 0 over the last frame's span of a cycle. The small bias keeps
  // a time set to a whole frame (frame * frame_time_s) on that frame. Clamped in double
  // first: a frame index past INT_MAX is no frame.
  const int f = static_cast<int>(std::floor(std::clamp(t, -2e9, 2e9) + 1e-6));
  return p.cyclic ? ((f % p.frame_count) + p.frame_count) % p.frame_count
                  : std::clamp(f, 0, p.frame_count - 1);
}

}  // namespace manimo::ui
