// BVH import and export. The reader is tolerant of what real exporters write and strict
// about structure; every failure is one line "FILE:LINE: what is wrong".
//
// Reading: joints come out in file order (parents first). A file may hold several ROOT
// hierarchies (Blender writes one per root bone): each ROOT is a joint without a parent. A joint's
// position channels give its local translation (replacing its OFFSET, which stays in
// Skeleton::joints[j].offset); joints without them get their OFFSET as translation. Rotation
// channels become one quaternion per joint in file order (euler_to_quat); no rotation channels =
// identity. Tolerated: tab/space runs, CRLF and lone CR, a UTF-8 BOM, blank lines, no final
// newline, keywords and channel names in any case, "End Site"/"End site"/"End Site NAME", joint
// names with spaces, colons or dots (the rest of the line), a brace on the name's line, numbers in
// scientific notation or with a leading '+', "Frames:"/"Frame Time:" spacing variants.
// A declared frame count that differs from the complete frame lines present, or a cut-off
// last frame line, loads the complete frames and adds a warning.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "core/base/result.h"
#include "core/motion/motion.h"

namespace manimo {

struct BvhReadResult {
  Motion motion;                      // frame_count may be 0 ("Frames: 0": a skeleton only)
  std::vector<std::string> warnings;  // "FILE:LINE: ..." lines (e.g. frame count mismatch)
  int frames_line = 0;                // line of "Frames:", for later messages about the motion
};

// `name` is used in messages (normally the file path).
Result<BvhReadResult> parse_bvh(std::string_view text, const std::string& name);
Result<BvhReadResult> read_bvh(const std::string& path);
// read_bvh for callers that need motion: refuses "Frames: 0" with a FILE:LINE: message.
Result<BvhReadResult> read_bvh_clip(const std::string& path);

// The source hierarchy, names, offsets, End Sites and channel order are preserved; position
// channels come from the motion's translations; Euler angles are continuous from frame to
// frame (the first frame nearest to zero); numbers keep enough digits to round-trip.
// Precondition: validate_bvh_motion(motion) is ok.
std::string format_bvh(const Motion& motion);
// Atomic; refuses (one line naming the path) a motion the file cannot represent.
Status write_bvh(const std::string& path, const Motion& motion);

// Ok when the motion can be written as BVH; otherwise what is wrong, naming frame and joint:
// inconsistent array sizes, a non-positive frame time, non-finite values, or a pose the
// channels cannot express (a rotation on a joint without rotation channels, a translation
// other than the OFFSET on a joint without position channels).
Status validate_bvh_motion(const Motion& motion);

}  // namespace manimo
