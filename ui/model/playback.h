// Playback of one motion: play/pause, loop, speed, frame stepping, and a normalised phase
// that survives a change of motion (so dragging in the plot morphs without restarting).
#pragma once

namespace manimo::ui {

// Valid when frame_count >= 0, frame_time_s > 0 and 0 <= time_s <= duration.
// A cyclic motion's last frame is followed by its first, so its duration is
// frame_count * frame_time_s and it wraps seamlessly; a one-shot motion lasts
// (frame_count - 1) * frame_time_s and, when looping, restarts from frame 0.
struct Playback {
  bool playing = true;
  bool loop = true;
  bool cyclic = false;
  double speed = 1.0;
  double time_s = 0;
  int frame_count = 0;
  double frame_time_s = 1.0 / 30.0;
  int loops_completed = 0;  // wraps of a cyclic motion (the scene offsets the root by it)
};

double playback_duration_s(const Playback& p);
// Advances by dt_s * speed when playing; wraps or stops at the end.
void playback_advance(Playback& p, double dt_s);
// time_s / duration in [0, 1); 0 for an empty motion.
double playback_phase(const Playback& p);
void playback_set_phase(Playback& p, double phase);
// Switches to a new motion length, keeping the phase (and the play state).
void playback_set_motion(Playback& p, int frame_count, double frame_time_s, bool cyclic);
// Moves by whole frames (pauses, as frame stepping does in editors); wraps when looping.
void playback_step(Playback& p, int frames);
// The position between two frames: pose = lerp(frame_a, frame_b, t).
struct FramePosition {
  int frame_a = 0, frame_b = 0;
  double t = 0;
};
FramePosition playback_frame_position(const Playback& p);
// The whole frame being shown (for the timeline's frame number): floor(time / frame time).
int playback_frame(const Playback& p);

}  // namespace manimo::ui
