// The space file: a versioned binary file holding a whole Space.
//
// Layout (little-endian):
//   "MANIMO-SPACE"  12-byte magic
//   u32 version     (kSpaceFileVersion)
//   u64 payload size in bytes
//   u64 FNV-1a 64 checksum of the payload
//   payload: parameters, skeleton, clips (names, files, labels, cycles, frame times, the
//            preprocessed motions as doubles), dense-sample recipes, coordinates (final,
//            clips-only, resampling-time), residual variances, notes, the source
//            convention, the placed-sample count, the projection terms (projection_terms.h),
//            the kept effector's joint name.
// Dense samples are stored as recipes (indices of earlier samples + weights), not as
// motions: a 2000-sample walk space is ~2 MB instead of ~80 MB, and replaying the recipes
// on load (the same blend code, in the same order) reproduces the built motions bit for
// bit in a few tens of milliseconds.
// Writing is atomic. Reading checks magic, version, size and checksum, then every count
// and value, so a truncated or corrupt file gives one clear line, never a crash or NaN.
// Limits (docs/RELIABILITY.md), all checked without overflow before anything is allocated:
// the file size, the frame time (core/motion/motion.h), the frame and sample counts and the
// memory the decoded motions take (core/space/space.h), the sources of one recipe. A file
// past one is refused with its numbers.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/base/result.h"
#include "core/space/space.h"

namespace manimo {

// Versions this build reads: 1 (the first layout); 2 (1 + the source convention, u8 up
// axis and u8 unit, after the notes); 3 (2 + each clip's own frame time before its
// frames, as clips keep their cycle duration, and an i32 count of placed samples, the
// trailing ones that fill holes in the hull, after the convention); 4 (3 + the projection
// terms at the end: i32 embedded sample count n, 0 when none are stored; then per sample i
// a u32 count and (i32 j > i, f64 weight) per graph edge; u32 n and n f64 geodesic means;
// u32 n, u32 dims and n x dims f64 axis weights (row-major); u32 dims and dims f64 offset;
// u32 pivot count P and P i32 clip indices; P x n f64 pivot distances, row by row).
// 5 (4 + the kept effector at the end: a string, the joint's name, "" when the space blends
// by eqs. (4)-(5) alone; core/space/effector_blend.h).
// It writes version 5. Spaces of versions 1-3 are projected by re-running their ISOMAP;
// spaces of versions 1-4 keep no effector.
constexpr unsigned kSpaceFileVersionFirst = 1;
constexpr unsigned kSpaceFileVersionWithConvention = 2;
constexpr unsigned kSpaceFileVersionClipFrameTimes = 3;
constexpr unsigned kSpaceFileVersionProjectionTerms = 4;
constexpr unsigned kSpaceFileVersionKeptEffector = 5;
constexpr unsigned kSpaceFileVersion = kSpaceFileVersionKeptEffector;  // written

constexpr std::size_t kSpaceFileHeaderBytes = 32;
constexpr std::uint64_t kMaxSpaceFileBytes = 128ull << 20;
constexpr int kMaxRecipeSources = 16;  // resampling blends dims + 1 <= 11

// The header (magic, version, payload size and checksum) followed by `payload`.
std::string space_file_with_payload(std::string_view payload, unsigned version = kSpaceFileVersion);

// What loading does with the dense samples: Replay them all (the space is complete), or
// leave them pending (Space::pending) for sample_replay.h to replay the ones a command
// needs; every field is read and checked either way.
enum class DenseSamples { Replay, OnDemand };

// Writes version kSpaceFileVersion. A space with pending samples is written the same (its
// recipes are all there).
std::string encode_space(const Space& space);
// `name` is used in messages (normally the path).
Result<Space> decode_space(const std::string& bytes, const std::string& name,
                           DenseSamples dense = DenseSamples::Replay);

Status save_space(const std::string& path, const Space& space);
Result<Space> load_space(const std::string& path, DenseSamples dense = DenseSamples::Replay);

}  // namespace manimo
