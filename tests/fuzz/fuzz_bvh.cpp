// libFuzzer target: the BVH reader. Any bytes must give a motion or a one-line error;
// a motion that the writer accepts must read back with the same frame and joint counts.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/bvh/bvh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto r = manimo::parse_bvh(text, "fuzz.bvh");
  if (!r) {
    if (r.error().empty() || r.error().find('\n') != std::string::npos) std::abort();
    return 0;
  }
  const manimo::Motion& m = r->motion;
  if (m.frame_count < 1 || !manimo::validate_bvh_motion(m)) return 0;
  auto again = manimo::parse_bvh(manimo::format_bvh(m), "again.bvh");
  if (!again || again->motion.frame_count != m.frame_count ||
      again->motion.joint_count() != m.joint_count())
    std::abort();
  return 0;
}
