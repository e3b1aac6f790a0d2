// Playback: advance, loop and wrap, phase kept across motion changes, frame stepping.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "ui/model/playback.h"

using namespace manimo::ui;

TEST_CASE("one-shot motion: duration is (frames-1) * dt, stops at the end without loop") {
  Playback p;
  playback_set_motion(p, 31, 1.0 / 30, false);
  CHECK(playback_duration_s(p) == doctest::Approx(1.0));
  p.loop = false;
  playback_advance(p, 0.5);
  CHECK(playback_phase(p) == doctest::Approx(0.5));
  CHECK(playback_frame(p) == 15);
  playback_advance(p, 0.75);
  CHECK(p.time_s == doctest::Approx(1.0));
  CHECK_FALSE(p.playing);
  CHECK(playback_frame(p) == 30);
}

TEST_CASE("looping wraps; a cyclic motion counts its loops and interpolates last->first") {
  Playback p;
  playback_set_motion(p, 30, 1.0 / 30, true);
  CHECK(playback_duration_s(p) == doctest::Approx(1.0));
  playback_advance(p, 2.25);
  CHECK(p.time_s == doctest::Approx(0.25));
  CHECK(p.loops_completed == 2);
  p.time_s = 29.5 / 30;
  FramePosition fp = playback_frame_position(p);
  CHECK(fp.frame_a == 29);
  CHECK(fp.frame_b == 0);
  CHECK(fp.t == doctest::Approx(0.5));
  Playback q;
  playback_set_motion(q, 11, 0.1, false);
  playback_advance(q, 1.25);  // one-shot with loop: restarts
  CHECK(q.time_s == doctest::Approx(0.25));
  CHECK(q.loops_completed == 0);
}

TEST_CASE("speed and pause") {
  Playback p;
  playback_set_motion(p, 101, 0.01, false);
  p.speed = 2;
  playback_advance(p, 0.1);
  CHECK(p.time_s == doctest::Approx(0.2));
  p.playing = false;
  playback_advance(p, 0.1);
  CHECK(p.time_s == doctest::Approx(0.2));
  p.playing = true;
  p.speed = -1;
  playback_advance(p, 0.3);  // backwards past the start wraps to the end
  CHECK(p.time_s == doctest::Approx(0.9));
}

TEST_CASE("changing the motion keeps the phase (drag morphing)") {
  Playback p;
  playback_set_motion(p, 61, 1.0 / 60, false);
  playback_advance(p, 0.4);                     // phase 0.4 of 1 s
  playback_set_motion(p, 91, 1.0 / 60, false);  // 1.5 s
  CHECK(playback_phase(p) == doctest::Approx(0.4));
  CHECK(p.time_s == doctest::Approx(0.6));
  CHECK(p.playing);
}

TEST_CASE("frame step pauses and wraps when looping, clamps otherwise") {
  Playback p;
  playback_set_motion(p, 10, 0.1, false);  // frames 0..9
  playback_step(p, 1);
  CHECK_FALSE(p.playing);
  CHECK(playback_frame(p) == 1);
  playback_step(p, -2);  // looping: wraps to the last step
  CHECK(playback_frame(p) == 8);
  p.loop = false;
  playback_step(p, 5);
  CHECK(playback_frame(p) == 9);
  Playback empty;
  playback_step(empty, 1);
  CHECK(playback_frame(empty) == 0);
  CHECK(playback_phase(empty) == 0);
}

TEST_CASE("the timeline names the frame shown: the last frame of a cycle is not frame 0") {
  Playback p;
  playback_set_motion(p, 33, 1.0 / 30, true);  // a 1.10 s cycle
  p.time_s = 1.09;                             // between frame 32 and the wrap to frame 0
  CHECK(playback_frame(p) == 32);
  CHECK(playback_frame_position(p).frame_a == 32);
  p.time_s = 1.0999;
  CHECK(playback_frame(p) == 32);
  p.time_s = 5 * p.frame_time_s;  // a time set from a frame number stays on that frame
  CHECK(playback_frame(p) == 5);
  p.time_s = 0.5 * p.frame_time_s;
  CHECK(playback_frame(p) == 0);
}

TEST_CASE("an absurd frame time (1e308) gives finite positions, never NaN") {
  Playback p;
  playback_set_motion(p, 10, 1e308, false);
  CHECK(std::isfinite(p.frame_time_s));
  CHECK(std::isfinite(p.time_s));
  const FramePosition fp = playback_frame_position(p);
  CHECK(fp.frame_a >= 0);
  CHECK(fp.frame_a < 10);
  CHECK(std::isfinite(fp.t));
  p.time_s = std::numeric_limits<double>::quiet_NaN();  // however it came to be
  const FramePosition nan = playback_frame_position(p);
  CHECK(nan.frame_a == 0);
  CHECK(nan.t == 0.0);
  CHECK(playback_frame(p) == 0);
}
