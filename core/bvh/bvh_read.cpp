// BVH reader: a hand-written parser over one in-memory buffer (fast: no stream per token).
// Keywords are read as words across lines; their arguments (OFFSET numbers, CHANNELS names,
// joint names) must sit on the keyword's line. Tolerant of whitespace, case and line-ending
// quirks; strict about structure.
#include <algorithm>
#include <array>
#include <charconv>
#include <climits>
#include <cmath>
#include <exception>
#include <filesystem>
#include <unordered_map>

#include "core/base/atomic_file.h"
#include "core/base/number_text.h"
#include "core/bvh/bvh.h"
#include "core/bvh/bvh_lexer.h"
#include "core/motion/frame_time.h"
#include "core/motion/rotation.h"

namespace manimo {

namespace {

enum class NumberStatus { ok, not_number, not_finite };

NumberStatus parse_double(std::string_view word, double& out) {
  const char* first = word.data();
  const char* last = word.data() + word.size();
  // from_chars refuses a leading '+', which some exporters write.
  if (first != last && *first == '+' && first + 1 != last && first[1] != '-' && first[1] != '+')
    ++first;
  const auto r = std::from_chars(first, last, out);
  if (r.ptr != last || first == last) {
    return NumberStatus::not_number;
  }
  if (r.ec == std::errc::result_out_of_range || !std::isfinite(out))
    return NumberStatus::not_finite;
  if (r.ec != std::errc()) return NumberStatus::not_number;
  return NumberStatus::ok;
}

bool parse_int(std::string_view word, long long& out) {
  const auto r = std::from_chars(word.data(), word.data() + word.size(), out);
  return !word.empty() && r.ec == std::errc() && r.ptr == word.data() + word.size();
}

bool parse_channel(std::string_view word, Channel& out) {
  static const std::array<Channel, 6> all = {Channel::Xposition, Channel::Yposition,
                                             Channel::Zposition, Channel::Xrotation,
                                             Channel::Yrotation, Channel::Zrotation};
  for (Channel c : all)
    if (iequals(word, channel_name(c))) {
      out = c;
      return true;
    }
  return false;
}

// Per joint: where its channels sit in a frame line, decided once from the hierarchy.
struct ChannelLayout {
  int first = 0;                  // index of the joint's first value in a frame line
  std::array<int, 3> rot_axes{};  // rotation axes in file order
  std::array<int, 3> rot_slot{};  // value index of each rotation channel, file order
  std::array<int, 3> pos_slot{};  // value index of X, Y, Z position
  bool has_rot = false;
  bool has_pos = false;
};

// One open "{ ... }" block while reading the hierarchy.
struct OpenBlock {
  int joint = -1;  // the joint this block belongs to (for an End Site: its owner)
  bool end_site = false;
  bool has_offset = false;
  bool has_channels = false;
  bool has_children = false;
  int open_line = 0;
};

// Real skeletons nest a few dozen levels; far deeper is a broken file, and refusing it
// keeps the writer's indentation and every depth walk bounded.
constexpr size_t kMaxDepth = 1000;
// Frame lines of a skeleton without channels are empty, so nothing bounds their count.
constexpr long long kMaxEmptyFrames = 1000000;

class BvhParser {
 public:
  BvhParser(std::string_view text, const std::string& name) : lex_(text), name_(name) {}

  Result<BvhReadResult> run() {
    if (!lex_.skip_to_content()) return fail(lex_.line, "empty file");
    if (!parse_hierarchy()) return Error{error_};
    out_.motion.set_skeleton(std::move(skeleton_));
    if (!parse_motion_header()) return Error{error_};
    if (!parse_frames()) return Error{error_};
    return std::move(out_);
  }

 private:
  BvhLexer lex_;
  const std::string& name_;
  BvhReadResult out_;
  std::string error_;
  std::vector<OpenBlock> stack_;
  std::vector<int> joint_line_;                       // line where each joint was declared
  std::unordered_map<std::string, int> joint_index_;  // name -> joint (Skeleton::find is linear)
  std::vector<ChannelLayout> layout_;
  int channel_total_ = 0;
  long long declared_frames_ = 0;
  int frames_line_ = 0;

  Skeleton skeleton_;  // built by the hierarchy, then shared by the motion

  Skeleton& skeleton() { return skeleton_; }  // only while reading the hierarchy

  Error fail(int line, const std::string& what) {
    error_ = name_ + ":" + std::to_string(line) + ": " + what;
    return Error{error_};
  }
  bool failed(int line, const std::string& what) {
    fail(line, what);
    return false;
  }

  std::string block_name(const OpenBlock& b) {
    const std::string& j = skeleton().joints[b.joint].name;
    return b.end_site ? "the End Site of joint '" + j + "'" : "joint '" + j + "'";
  }

  // Reads "{" (or notes it was already on the name line) and pushes the block.
  bool open_block(bool brace_on_line, int joint, bool end_site, const char* what) {
    const int decl_line = lex_.word_line;
    if (!brace_on_line) {
      const std::string_view w = lex_.next_word();
      if (w != "{")
        return failed(lex_.word_line,
                      std::string("expected '{' after ") + what + ", found " +
                          (w.empty() ? std::string("the end of the file") : quoted(w)));
    }
    stack_.push_back({joint, end_site, false, false, false, decl_line});
    return true;
  }

  bool begin_joint(int parent, const char* keyword) {
    const int line = lex_.line;
    bool brace = false;
    const std::string_view name = lex_.name_until_brace(brace);
    if (name.empty()) return failed(line, std::string(keyword) + " without a joint name");
    if (stack_.size() >= kMaxDepth)
      return failed(line, "joints nested more than " + std::to_string(kMaxDepth) +
                              " levels deep (unbalanced braces?)");
    const auto [it, inserted] = joint_index_.emplace(std::string(name), skeleton().joint_count());
    if (!inserted)
      return failed(line, "duplicate joint name '" + std::string(name) +
                              "' (first declared at line " +
                              std::to_string(joint_line_[it->second]) + ")");
    Joint j;
    j.name = std::string(name);
    j.parent = parent;
    skeleton().joints.push_back(std::move(j));
    joint_line_.push_back(line);
    layout_.emplace_back();
    const std::string what = std::string(keyword) + " '" + std::string(name) + "'";
    return open_block(brace, skeleton().joint_count() - 1, false, what.c_str());
  }

  bool read_offset(OpenBlock& b, Eigen::Vector3d& offset) {
    const int line = lex_.word_line;
    if (b.has_offset) return failed(line, "second OFFSET in " + block_name(b));
    for (int i = 0; i < 3; ++i) {
      const std::string_view w = lex_.next_word_on_line();
      if (w.empty())
        return failed(
            line, "OFFSET of " + block_name(b) + " needs 3 numbers, found " + std::to_string(i));
      double v = 0;
      const NumberStatus s = parse_double(w, v);
      if (s == NumberStatus::not_number)
        return failed(line, "non-numeric value " + quoted(w) + " in OFFSET of " + block_name(b));
      if (s == NumberStatus::not_finite)
        return failed(line, "value " + quoted(w) + " in OFFSET of " + block_name(b) +
                                " is not a finite number");
      offset[i] = v;
    }
    b.has_offset = true;
    return true;
  }

  bool read_channels(OpenBlock& b) {
    const int line = lex_.word_line;
    const std::string who = block_name(b);
    if (b.end_site) return failed(line, "CHANNELS in " + who + " (an End Site has no channels)");
    if (b.has_channels) return failed(line, "second CHANNELS line in " + who);
    if (b.has_children)
      return failed(line,
                    "CHANNELS of " + who + " come after its child joints; they must come first");
    const std::string_view count_word = lex_.next_word_on_line();
    long long count = -1;
    if (count_word.empty()) return failed(line, "CHANNELS of " + who + " without a channel count");
    if (!parse_int(count_word, count))
      return failed(line,
                    "channel count " + quoted(count_word) + " of " + who + " is not a number");
    if (count != 0 && count != 3 && count != 6)
      return failed(line,
                    "channel count " + std::to_string(count) + " of " + who + " must be 0, 3 or 6");
    Joint& joint = skeleton().joints[b.joint];
    ChannelLayout& lay = layout_[b.joint];
    lay.first = channel_total_;
    int rot_n = 0;
    std::array<bool, 6> seen{};
    for (int i = 0; i < count; ++i) {
      const std::string_view w = lex_.next_word_on_line();
      if (w.empty())
        return failed(line, "CHANNELS " + std::to_string(count) + " of " + who + " names only " +
                                std::to_string(i) + " channels");
      Channel c;
      if (!parse_channel(w, c))
        return failed(line, "unknown channel " + quoted(w) + " in " + who +
                                " (expected Xposition ... Zrotation)");
      if (seen[static_cast<int>(c)])
        return failed(line, "channel " + std::string(channel_name(c)) + " appears twice in " + who);
      seen[static_cast<int>(c)] = true;
      joint.channels.push_back(c);
      if (channel_is_rotation(c)) {
        lay.rot_axes[rot_n] = channel_axis(c);
        lay.rot_slot[rot_n] = channel_total_ + i;
        ++rot_n;
      } else {
        lay.pos_slot[channel_axis(c)] = channel_total_ + i;
      }
    }
    const int pos_n = static_cast<int>(count) - rot_n;
    if ((rot_n != 0 && rot_n != 3) || (pos_n != 0 && pos_n != 3))
      return failed(line, "channels of " + who + " must be 3 rotations and/or 3 positions, found " +
                              std::to_string(rot_n) + " rotation and " + std::to_string(pos_n) +
                              " position channels");
    // Extra names on the line mean the count is wrong.
    const size_t save = lex_.pos;
    const std::string_view extra = lex_.next_word_on_line();
    Channel dummy;
    if (!extra.empty() && parse_channel(extra, dummy))
      return failed(line, "CHANNELS " + std::to_string(count) + " of " + who + " names more than " +
                              std::to_string(count) + " channels");
    lex_.pos = save;
    lay.has_rot = rot_n == 3;
    lay.has_pos = pos_n == 3;
    channel_total_ += static_cast<int>(count);
    b.has_channels = true;
    return true;
  }

  // After "End" (followed by "Site") or "EndSite".
  bool begin_end_site(OpenBlock& b, bool site_read) {
    const int line = lex_.word_line;
    if (!site_read) {
      const std::string_view site = lex_.next_word_on_line();
      if (!iequals(site, "Site"))
        return failed(line, "expected 'End Site', found 'End" +
                                (site.empty() ? "" : " " + std::string(site)) + "'");
    }
    if (b.end_site) return failed(line, "End Site inside " + block_name(b));
    Joint& joint = skeleton().joints[b.joint];
    if (joint.has_end_site) return failed(line, "second End Site in " + block_name(b));
    if (!b.has_channels)
      return failed(line, "joint '" + joint.name + "' has no CHANNELS line before its End Site");
    bool brace = false;
    const std::string_view name = lex_.name_until_brace(brace);
    joint.has_end_site = true;
    joint.end_site_name = std::string(name);
    b.has_children = true;
    const int joint_index = b.joint;  // `b` may dangle once the stack grows
    return open_block(brace, joint_index, true, "End Site");
  }

  bool close_block() {
    const OpenBlock b = stack_.back();
    if (!b.has_offset) return failed(b.open_line, block_name(b) + " has no OFFSET");
    if (!b.end_site && !b.has_channels)
      return failed(b.open_line, block_name(b) + " has no CHANNELS line");
    stack_.pop_back();
    return true;
  }

  bool parse_hierarchy() {
    std::string_view w = lex_.next_word();
    if (!iequals(w, "HIERARCHY"))
      return failed(lex_.word_line,
                    "expected HIERARCHY at the start of the file, found " + quoted(w));
    w = lex_.next_word();
    if (w.empty()) return failed(lex_.word_line, "no ROOT joint after HIERARCHY (end of file)");
    if (!iequals(w, "ROOT"))
      return failed(lex_.word_line, "expected ROOT after HIERARCHY, found " + quoted(w));
    if (!begin_joint(-1, "ROOT")) return false;

    while (true) {
      if (stack_.empty()) {
        // Another hierarchy (Blender writes one per root bone) or the end of this part.
        const size_t save_pos = lex_.pos;
        const int save_line = lex_.line;
        w = lex_.next_word();
        if (!iequals(w, "ROOT")) {
          lex_.pos = save_pos;
          lex_.line = save_line;
          break;
        }
        if (!begin_joint(-1, "ROOT")) return false;
        continue;
      }
      w = lex_.next_word();
      const int line = lex_.word_line;
      if (w.empty()) {
        const OpenBlock& b = stack_.back();
        return failed(line, "unbalanced braces: end of file with " + std::to_string(stack_.size()) +
                                " '{' not closed (" + block_name(b) + " opened at line " +
                                std::to_string(b.open_line) + ")");
      }
      OpenBlock& b = stack_.back();
      if (iequals(w, "OFFSET")) {
        Joint& j = skeleton().joints[b.joint];
        if (!read_offset(b, b.end_site ? j.end_site_offset : j.offset)) return false;
      } else if (iequals(w, "CHANNELS")) {
        if (!read_channels(b)) return false;
      } else if (iequals(w, "JOINT")) {
        if (b.end_site) return failed(line, "JOINT inside " + block_name(b));
        if (!b.has_channels)
          return failed(line, block_name(b) + " has no CHANNELS line before its child joints");
        b.has_children = true;
        if (!begin_joint(b.joint, "JOINT")) return false;
      } else if (iequals(w, "End") || iequals(w, "EndSite")) {
        if (!begin_end_site(b, w.size() == 7)) return false;
      } else if (w == "}") {
        if (!close_block()) return false;
      } else if (w == "{") {
        return failed(line, "unbalanced braces: unexpected '{' in " + block_name(b));
      } else if (iequals(w, "ROOT")) {
        return failed(line, "ROOT inside " + block_name(b) + " (a joint inside a joint is JOINT)");
      } else if (iequals(w, "MOTION")) {
        return failed(line, "unbalanced braces: MOTION while " + std::to_string(stack_.size()) +
                                " '{' are not closed (" + block_name(b) + " opened at line " +
                                std::to_string(b.open_line) + ")");
      } else {
        double v;
        if (parse_double(w, v) != NumberStatus::not_number)
          return failed(line, "unexpected number " + quoted(w) + " in " + block_name(b));
        return failed(line, "unknown keyword " + quoted(w) + " in " + block_name(b));
      }
    }
    return true;
  }

  // Reads "LABEL: value" lines such as "Frames: 10" or "Frame Time:\t0.033". The label is
  // compared without case and blanks; the colon may be missing or stuck to either word.
  bool read_label_line(const char* label, const char* shown, std::string_view& value, int& line) {
    if (!lex_.skip_to_content())
      return failed(lex_.line,
                    std::string("missing '") + shown + "' line after MOTION (end of file)");
    line = lex_.line;
    const std::string_view text = lex_.rest_of_line();
    lex_.next_line();
    size_t split = text.find(':');
    std::string_view left, right;
    if (split != std::string_view::npos) {
      left = text.substr(0, split);
      right = text.substr(split + 1);
    } else {
      split = text.find_last_of(" \t\f\v");
      left = split == std::string_view::npos ? text : text.substr(0, split);
      right = split == std::string_view::npos ? std::string_view() : text.substr(split + 1);
    }
    std::string key;
    for (char c : left)
      if (!BvhLexer::is_blank(c))
        key += (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
    if (key != label)
      return failed(line, std::string("expected '") + shown + "', found " + quoted(text));
    while (!right.empty() && BvhLexer::is_blank(right.front())) right.remove_prefix(1);
    value = right;
    return true;
  }

  bool parse_motion_header() {
    const std::string_view w = lex_.next_word();
    const int line = lex_.word_line;
    if (w.empty()) return failed(line, "missing MOTION section after the hierarchy");
    if (w == "}") return failed(line, "unbalanced braces: '}' without a matching '{'");
    if (!iequals(w, "MOTION"))
      return failed(line, "expected MOTION after the hierarchy, found " + quoted(w));
    if (!lex_.at_line_end())
      return failed(line, "unexpected " + quoted(lex_.rest_of_line()) + " after MOTION");
    lex_.next_line();

    std::string_view value;
    if (!read_label_line("frames", "Frames:", value, frames_line_)) return false;
    out_.frames_line = frames_line_;
    const bool digits = !value.empty() && std::all_of(value.begin(), value.end(),
                                                      [](char c) { return c >= '0' && c <= '9'; });
    if (digits && (!parse_int(value, declared_frames_) || declared_frames_ > INT_MAX))
      return failed(frames_line_, "frame count " + quoted(value) + " is too large (at most " +
                                      std::to_string(INT_MAX) + ")");
    if (!parse_int(value, declared_frames_) || declared_frames_ < 0)
      return failed(frames_line_,
                    "frame count " + quoted(value) + " is not a non-negative integer");
    int time_line = 0;
    if (!read_label_line("frametime", "Frame Time:", value, time_line)) return false;
    double dt = 0;
    const NumberStatus s = parse_double(value, dt);
    if (s == NumberStatus::not_number)
      return failed(time_line, "frame time " + quoted(value) + " is not a number");
    if (s == NumberStatus::not_finite || dt <= 0)
      return failed(time_line,
                    "frame time " + quoted(value) + " must be a positive number of seconds");
    if (dt < kMinFrameTimeS || dt > kMaxFrameTimeS)
      return failed(time_line, "frame time " + quoted(value) + " is out of range (" +
                                   number_text(kMinFrameTimeS) + " to " +
                                   number_text(kMaxFrameTimeS) + " seconds)");
    out_.motion.frame_time_s = dt;
    return true;
  }

  // Appends one frame's rotations and translations from its channel values.
  void store_frame(const std::vector<double>& v) {
    Motion& m = out_.motion;
    const Skeleton& sk = m.skeleton();
    for (int j = 0; j < sk.joint_count(); ++j) {
      const ChannelLayout& lay = layout_[j];
      if (lay.has_rot)
        m.rotations.push_back(euler_to_quat(
            lay.rot_axes, {v[lay.rot_slot[0]], v[lay.rot_slot[1]], v[lay.rot_slot[2]]}));
      else
        m.rotations.push_back(Eigen::Quaterniond::Identity());
      // Position channels replace the OFFSET (Bandai's Hips: absolute positions).
      if (lay.has_pos)
        m.translations.emplace_back(v[lay.pos_slot[0]], v[lay.pos_slot[1]], v[lay.pos_slot[2]]);
      else
        m.translations.push_back(sk.joints[j].offset);
    }
    ++m.frame_count;
  }

  bool parse_frames() {
    const int expected = channel_total_;
    std::vector<double> values(static_cast<size_t>(expected));
    Motion& m = out_.motion;
    const size_t cap =
        std::min<size_t>(static_cast<size_t>(declared_frames_),
                         lex_.text.size() / (2 * static_cast<size_t>(expected) + 1) + 1);
    m.rotations.reserve(cap * m.joint_count());
    m.translations.reserve(cap * m.joint_count());

    int short_line = 0, short_count = 0;
    while (lex_.skip_to_content()) {
      const int line = lex_.line;
      if (short_line != 0)  // a short line followed by more frames
        return failed(short_line, "frame line has " + std::to_string(short_count) +
                                      " values, expected " + std::to_string(expected));
      int n = 0;
      for (std::string_view w = lex_.next_word_on_line(); !w.empty();
           w = lex_.next_word_on_line()) {
        double v = 0;
        const NumberStatus s = parse_double(w, v);
        if (s == NumberStatus::not_number)
          return failed(line, "non-numeric value " + quoted(w) + " in frame " +
                                  std::to_string(m.frame_count + 1));
        if (s == NumberStatus::not_finite)
          return failed(line, "value " + quoted(w) + " in frame " +
                                  std::to_string(m.frame_count + 1) + " is not a finite number");
        if (n < expected) values[n] = v;
        ++n;
      }
      lex_.skip_newline();
      if (n > expected)
        return failed(line, "frame line has " + std::to_string(n) + " values, expected " +
                                std::to_string(expected));
      if (n < expected) {
        short_line = line;
        short_count = n;
        continue;
      }
      store_frame(values);
    }
    if (expected == 0) {
      // No channels at all: frame lines are empty, so the declared count is all there is.
      if (declared_frames_ > kMaxEmptyFrames)
        return failed(frames_line_, "Frames: " + std::to_string(declared_frames_) +
                                        " for a skeleton without channels");
      while (m.frame_count < declared_frames_) store_frame(values);
      return true;
    }
    const long long present = m.frame_count;
    if (short_line != 0 && present == 0)
      return failed(short_line, "too few frames: Frames: says " + std::to_string(declared_frames_) +
                                    " but the only frame line has " + std::to_string(short_count) +
                                    " of " + std::to_string(expected) + " values");
    if (short_line != 0) {
      // Only the last line is short: a cut-off file. Keep the complete frames if the file
      // promised more; otherwise the line is simply wrong.
      if (present >= declared_frames_)
        return failed(short_line, "frame line has " + std::to_string(short_count) +
                                      " values, expected " + std::to_string(expected));
      out_.warnings.push_back(name_ + ":" + std::to_string(short_line) +
                              ": last frame line is incomplete (" + std::to_string(short_count) +
                              " of " + std::to_string(expected) + " values); loaded the " +
                              std::to_string(present) + " complete frames of " +
                              std::to_string(declared_frames_) + " declared");
      return true;
    }
    if (present == 0 && declared_frames_ > 0)
      return failed(lex_.line, "too few frames: Frames: says " + std::to_string(declared_frames_) +
                                   " but no frame lines follow");
    if (present != declared_frames_)
      out_.warnings.push_back(name_ + ":" + std::to_string(frames_line_) + ": Frames: says " +
                              std::to_string(declared_frames_) + " but " + std::to_string(present) +
                              " frame lines follow; loaded " + std::to_string(present));
    return true;
  }
};

}  // namespace

Result<BvhReadResult> parse_bvh(std::string_view text, const std::string& name) {
  try {
    return BvhParser(text, name).run();
  } catch (const std::exception& e) {
    return Error{name + ": cannot read: " + e.what()};
  }
}

Result<BvhReadResult> read_bvh_clip(const std::string& path) {
  Result<BvhReadResult> r = read_bvh(path);
  if (r && r->motion.frame_count == 0)
    return Error{path + ":" + std::to_string(r->frames_line) +
                 ": no frames (Frames: 0); a skeleton without motion cannot be used here"};
  return r;
}

Result<BvhReadResult> read_bvh(const std::string& path) {
  try {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
      return Error{path + ": is a directory, not a BVH file"};
    Result<std::string> text = read_file(path);
    if (!text) return Error{text.error()};
    return parse_bvh(*text, path);
  } catch (const std::exception& e) {
    return Error{path + ": cannot read: " + e.what()};
  }
}

}  // namespace manimo
