// The frame times Manimo accepts from any file (100 kHz to one frame per 10 s): real
// captures are 1/30 to 1/240 s; outside this, durations and frame rates stop meaning
// anything (1e308 gave "fps 0, duration null" and a NaN frame index in playback).
#pragma once

namespace manimo {

constexpr double kMinFrameTimeS = 1e-5;
constexpr double kMaxFrameTimeS = 10.0;

}  // namespace manimo
