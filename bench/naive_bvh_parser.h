// The "naive" reference for the BVH parse benchmark: the parser most people write first,
// std::istringstream and operator>> for every token, building the same Motion as
// core/bvh/bvh.h (Euler channels to quaternions with core/motion/rotation.h). It handles only
// well-formed files like the Bandai clips (no quirks, no line numbers in errors), so it is a
// speed reference, not a reader.
#pragma once
#include <string>

#include "core/base/result.h"
#include "core/motion/motion.h"

namespace manimo::bench {

Result<Motion> parse_bvh_naive(const std::string& text);

}  // namespace manimo::bench
