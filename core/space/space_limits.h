// The largest space Manimo builds or opens (docs/RELIABILITY.md). Dense samples are stored
// as recipes of a few bytes and replayed on load, so without a limit on the decoded size a
// small file could ask for gigabytes.
#pragma once
#include <cstdint>
#include <string>

namespace manimo {

// The longest clips a space holds (build/embed --frames, a space file's frame count), and
// the most samples (clips + dense samples) a space file may hold.
constexpr int kMaxSpaceFrames = 10000;
constexpr int kMaxSpaceSamples = 20000;
// The memory the decoded motions of a space may take: samples x frames x joints x 56 bytes.
// 256 MiB: what every command can replay and use within 2 s of CPU on a 2-core machine
// (docs/RELIABILITY.md has the figures; 512 MiB took 2.1-2.3 s in `strip`).
constexpr std::uint64_t kMaxSpaceMotionBytes = 256ull << 20;

// Dense sets up to this many samples are re-embedded by exact ISOMAP (its distance and
// geodesic matrices take 16 n^2 bytes: 244 MiB here); larger ones by landmark ISOMAP with
// kReembedLandmarks landmarks (memory O(n (k + M)); core/embed/large_isomap.h).
constexpr int kMaxExactReembedSamples = 4000;
constexpr int kReembedLandmarks = 300;

// Ok when `samples` motions of `frames` x `joints` fit the limits above, else why not, with
// the numbers ("N samples x F frames x J joints of motion take X MiB; ...").
Status validate_space_size(std::uint64_t samples, int frames, int joints);

}  // namespace manimo
