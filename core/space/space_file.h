// The space file: a versioned binary file holding a whole Space.
//
// Layout (little-endian):
//   "MANIMO-SPACE"  12-byte magic
//   u32 version     (kSpaceFileVersion)
//   u64 payload size in bytes
//   u64 FNV-1a 64 checksum of the payload
//   payload: parameters, skeleton, clips (names, files, labels, cycles, the preprocessed
//            motions as doubles), dense-sample recipes, coordinates (final, clips-only,
//            resampling-time), residual variances, notes.
// Dense samples are stored as recipes (indices of earlier samples + weights), not as
// motions: a 2000-sample walk space is ~2 MB instead of ~80 MB, and replaying the recipes
// on load (the same blend code, in the same order) reproduces the built motions bit for
// bit in a few tens of milliseconds.
// Writing is atomic. Reading checks magic, version, size and checksum, then every count
// and value, so a truncated or corrupt file gives one clear line, never a crash or NaN.
#pragma once
#include <string>

#include "core/base/result.h"
#include "core/space/space.h"

namespace manimo {

constexpr unsigned kSpaceFileVersion = 1;

std::string encode_space(const Space& space);
// `name` is used in messages (normally the path).
Result<Space> decode_space(const std::string& bytes, const std::string& name);

Status save_space(const std::string& path, const Space& space);
Result<Space> load_space(const std::string& path);

}  // namespace manimo
