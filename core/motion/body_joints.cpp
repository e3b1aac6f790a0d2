#include "core/motion/body_joints.h"

#include <algorithm>
#include <cctype>
#include <string>

namespace manimo {

namespace {
std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}
}  // namespace

int moving_root_joint(const Motion& m) {
  int r = 0;
  while (r < m.joint_count()) {
    const std::vector<int> kids = m.skeleton().children(r);
    if (kids.size() != 1) break;
    bool moves = false;
    for (int f = 1; f < m.frame_count && !moves; ++f)
      moves = !m.translation(f, r).isApprox(m.translation(0, r), 1e-9) ||
              !m.rotation(f, r).coeffs().isApprox(m.rotation(0, r).coeffs(), 1e-9);
    if (moves) break;
    r = kids[0];
  }
  return r < m.joint_count() ? r : 0;
}

int right_wrist_joint(const Skeleton& s) {
  int best = -1, best_rank = 99;
  for (int j = 0; j < s.joint_count(); ++j) {
    const std::string n = lower(s.joints[j].name);
    // RightHand, r_hand, rhand; Hand_R (the Bandai clips), hand.r (Blender), hand-r.
    const auto ends_with = [&n](const char* suffix) {
      const size_t k = std::char_traits<char>::length(suffix);
      return n.size() >= k && n.compare(n.size() - k, k, suffix) == 0;
    };
    const bool right = n.find("right") != std::string::npos || n.rfind("r", 0) == 0 ||
                       ends_with("_r") || ends_with(".r") || ends_with("-r");
    if (!right) continue;
    int rank = 99;
    if (n.find("wrist") != std::string::npos)
      rank = 0;
    else if (n.find("hand") != std::string::npos && n.find("thumb") == std::string::npos)
      rank = 1;
    if (rank < best_rank) best_rank = rank, best = j;
  }
  return best;
}

}  // namespace manimo
