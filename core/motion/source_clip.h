#pragma once
#include <string>

#include "core/motion/clip_convention.h"
#include "core/motion/motion.h"

namespace manimo {

// One input clip as the engine sees it.
struct SourceClip {
  std::string name;  // file stem
  std::string file;  // path it came from ("" for generated clips)
  Motion motion;
  ClipConvention convention = {};  // the file's axes and unit; `motion` is already Y-up, cm
};

}  // namespace manimo
