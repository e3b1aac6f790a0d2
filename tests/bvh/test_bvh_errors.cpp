// Malformed BVH input: every failure is exactly one line "FILE:LINE: what is wrong", and no
// input (however broken) crashes the reader.
#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>
#include <random>

#include "bvh_small_fixture.h"
#include "core/base/atomic_file.h"
#include "core/bvh/bvh.h"
#include "test_support.h"

using namespace manimo;

namespace {

// Line numbers of the valid base file, for reading the expected messages below:
//  1 HIERARCHY           8 OFFSET 0 10 0       15 }
//  2 ROOT hips           9 CHANNELS 3 ...      16 MOTION
//  3 {                  10 End Site            17 Frames: 2
//  4 OFFSET 0 0 0       11 {                   18 Frame Time: 0.0333333
//  5 CHANNELS 6 ...     12 OFFSET 0 2 0        19 1 2 3 0 0 0 90 0 0
//  6 JOINT spine        13 }                   20 -1 0 0.5 0 0 90 0 45 0
//  7 {                  14 }
const char* const kBase = manimo::test::kSmallBvh;

// kBase with one piece of text replaced (which must occur exactly once).
std::string edit(const std::string& from, const std::string& to) {
  std::string s = kBase;
  const size_t pos = s.find(from);
  REQUIRE_MESSAGE(pos != std::string::npos, from);
  REQUIRE_MESSAGE(s.find(from, pos + 1) == std::string::npos, from);
  return s.replace(pos, from.size(), to);
}

// With MANIMO_BAD_BVH_DIR set, every malformed input below is also written there as
// bad_NNN.bvh, for the release binary's audit (scripts/audit_inputs.py).
void keep_for_audit(const std::string& text) {
  static int count = 0;
  const char* dir = std::getenv("MANIMO_BAD_BVH_DIR");
  if (dir == nullptr || *dir == '\0') return;
  char name[32];
  std::snprintf(name, sizeof name, "/bad_%03d.bvh", count++);
  REQUIRE(write_file_atomically(dir + std::string(name), text).ok());
}

std::string error_of(const std::string& text) {
  keep_for_audit(text);
  const auto r = parse_bvh(text, "t.bvh");
  REQUIRE_MESSAGE(!r.ok(), "expected an error for:\n" << text);
  CHECK(r.error().find('\n') == std::string::npos);
  return r.error();
}

}  // namespace

TEST_CASE("the base file is valid") { CHECK(parse_bvh(kBase, "t.bvh").ok()); }

TEST_CASE("empty file") {
  CHECK(error_of("") == "t.bvh:1: empty file");
  CHECK(error_of("\xEF\xBB\xBF") == "t.bvh:1: empty file");
  CHECK(error_of("\n  \t\r\n\n") == "t.bvh:4: empty file");
}

TEST_CASE("not a BVH file") {
  CHECK(error_of("ROOT hips\n{\n") ==
        "t.bvh:1: expected HIERARCHY at the start of the file, found 'ROOT'");
  CHECK(error_of(std::string("\x01\x02garbage\x7f", 10)) ==
        "t.bvh:1: expected HIERARCHY at the start of the file, found '??garbage?'");
  CHECK(error_of("HIERARCHY\n") == "t.bvh:2: no ROOT joint after HIERARCHY (end of file)");
  CHECK(error_of("HIERARCHY\nJOINT a\n") ==
        "t.bvh:2: expected ROOT after HIERARCHY, found 'JOINT'");
}

TEST_CASE("unknown keyword") {
  CHECK(error_of(edit("\t\tOFFSET 0 10 0\n", "\t\tOFFSET 0 10 0\n\t\tSCALE 2\n")) ==
        "t.bvh:9: unknown keyword 'SCALE' in joint 'spine'");
  CHECK(error_of(edit("\t\t\tOFFSET 0 2 0\n", "\t\t\tOFFSET 0 2 0\n\t\t\tCOLOR red\n")) ==
        "t.bvh:13: unknown keyword 'COLOR' in the End Site of joint 'spine'");
}

TEST_CASE("missing OFFSET") {
  CHECK(error_of(edit("\t\tOFFSET 0 10 0\n", "")) == "t.bvh:6: joint 'spine' has no OFFSET");
  CHECK(error_of(edit("\t\t\tOFFSET 0 2 0\n", "")) ==
        "t.bvh:10: the End Site of joint 'spine' has no OFFSET");
}

TEST_CASE("OFFSET with too few or too many numbers, or a second OFFSET") {
  CHECK(error_of(edit("OFFSET 0 10 0", "OFFSET 0 10")) ==
        "t.bvh:8: OFFSET of joint 'spine' needs 3 numbers, found 2");
  CHECK(error_of(edit("OFFSET 0 10 0", "OFFSET 0 10 0 5")) ==
        "t.bvh:8: unexpected number '5' in joint 'spine'");
  CHECK(error_of(edit("\t\tOFFSET 0 10 0\n", "\t\tOFFSET 0 10 0\n\t\tOFFSET 0 10 0\n")) ==
        "t.bvh:9: second OFFSET in joint 'spine'");
}

TEST_CASE("non-numeric and non-finite OFFSET values") {
  CHECK(error_of(edit("OFFSET 0 10 0", "OFFSET 0 ten 0")) ==
        "t.bvh:8: non-numeric value 'ten' in OFFSET of joint 'spine'");
  CHECK(error_of(edit("OFFSET 0 10 0", "OFFSET 0 1,5 0")) ==
        "t.bvh:8: non-numeric value '1,5' in OFFSET of joint 'spine'");
  CHECK(error_of(edit("OFFSET 0 10 0", "OFFSET 0 nan 0")) ==
        "t.bvh:8: value 'nan' in OFFSET of joint 'spine' is not a finite number");
  CHECK(error_of(edit("OFFSET 0 10 0", "OFFSET 0 -inf 0")) ==
        "t.bvh:8: value '-inf' in OFFSET of joint 'spine' is not a finite number");
}

TEST_CASE("channel count not 0, 3 or 6") {
  CHECK(error_of(edit("CHANNELS 3 Zrotation", "CHANNELS 4 Zrotation")) ==
        "t.bvh:9: channel count 4 of joint 'spine' must be 0, 3 or 6");
  CHECK(error_of(edit("CHANNELS 3 Zrotation", "CHANNELS three Zrotation")) ==
        "t.bvh:9: channel count 'three' of joint 'spine' is not a number");
  CHECK(error_of(edit("CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS")) ==
        "t.bvh:9: CHANNELS of joint 'spine' without a channel count");
}

TEST_CASE("channel count not matching the channel names") {
  CHECK(error_of(edit("CHANNELS 3 Zrotation", "CHANNELS 6 Zrotation")) ==
        "t.bvh:9: CHANNELS 6 of joint 'spine' names only 3 channels");
  CHECK(error_of(edit("CHANNELS 3 Zrotation Xrotation Yrotation",
                      "CHANNELS 3 Zrotation Xrotation Yrotation Xposition")) ==
        "t.bvh:9: CHANNELS 3 of joint 'spine' names more than 3 channels");
}

TEST_CASE("bad channel names and layouts") {
  CHECK(error_of(
            edit("Zrotation Xrotation Yrotation\n\t\tEnd", "Zrotation Xrot Yrotation\n\t\tEnd")) ==
        "t.bvh:9: unknown channel 'Xrot' in joint 'spine' (expected Xposition ... Zrotation)");
  CHECK(error_of(edit("Zrotation Xrotation Yrotation\n\t\tEnd",
                      "Zrotation Zrotation Yrotation\n\t\tEnd")) ==
        "t.bvh:9: channel Zrotation appears twice in joint 'spine'");
  CHECK(
      error_of(edit("Zrotation Xrotation Yrotation\n\t\tEnd",
                    "Xposition Xrotation Yrotation\n\t\tEnd")) ==
      "t.bvh:9: channels of joint 'spine' must be 3 rotations and/or 3 positions, found 2 rotation "
      "and 1 position channels");
}

TEST_CASE("missing, misplaced or repeated CHANNELS") {
  CHECK(error_of(edit("\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n", "")) ==
        "t.bvh:9: joint 'spine' has no CHANNELS line before its End Site");
  CHECK(error_of(edit("\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n",
                      "")) == "t.bvh:5: joint 'hips' has no CHANNELS line before its child joints");
  CHECK(error_of("HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n}\nMOTION\nFrames: 0\nFrame Time: 1\n") ==
        "t.bvh:2: joint 'a' has no CHANNELS line");
  CHECK(error_of(edit("\t\t\tOFFSET 0 2 0\n", "\t\t\tOFFSET 0 2 0\n\t\t\tCHANNELS 0\n")) ==
        "t.bvh:13: CHANNELS in the End Site of joint 'spine' (an End Site has no channels)");
  CHECK(error_of(edit("\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n",
                      "\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n\t\tCHANNELS 0\n")) ==
        "t.bvh:10: second CHANNELS line in joint 'spine'");
  CHECK(error_of("HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 0\n JOINT b\n {\n  OFFSET 0 0 0\n"
                 "  CHANNELS 0\n  JOINT c\n  {\n   OFFSET 0 0 0\n   CHANNELS 0\n  }\n  CHANNELS 3 "
                 "Xrotation Yrotation Zrotation\n }\n}\n") ==
        "t.bvh:15: second CHANNELS line in joint 'b'");
}

TEST_CASE("duplicate joint name") {
  CHECK(error_of(edit("JOINT spine", "JOINT hips")) ==
        "t.bvh:6: duplicate joint name 'hips' (first declared at line 2)");
}

TEST_CASE("joint without a name") {
  CHECK(error_of(edit("JOINT spine", "JOINT  \t")) == "t.bvh:6: JOINT without a joint name");
  CHECK(error_of(edit("ROOT hips\n{", "ROOT {")) == "t.bvh:2: ROOT without a joint name");
}

TEST_CASE("unbalanced braces") {
  CHECK(error_of(edit("\t}\n}\nMOTION", "\t}\nMOTION")) ==
        "t.bvh:15: unbalanced braces: MOTION while 1 '{' are not closed (joint 'hips' opened at "
        "line 2)");
  CHECK(error_of(edit("}\nMOTION", "}\n}\nMOTION")) ==
        "t.bvh:16: unbalanced braces: '}' without a matching '{'");
  CHECK(error_of(edit("\tJOINT spine\n\t{\n", "\tJOINT spine\n")) ==
        "t.bvh:7: expected '{' after JOINT 'spine', found 'OFFSET'");
  CHECK(error_of(edit("\t\tEnd Site\n\t\t{\n", "\t\tEnd Site\n\t\t{\n\t\t{\n")) ==
        "t.bvh:12: unbalanced braces: unexpected '{' in the End Site of joint 'spine'");
  CHECK(error_of(std::string(kBase).substr(0, std::string(kBase).find("\t\t}\n"))) ==
        "t.bvh:13: unbalanced braces: end of file with 3 '{' not closed (the End Site of joint "
        "'spine' opened at line 10)");
  CHECK(error_of("HIERARCHY\nROOT a") ==
        "t.bvh:2: expected '{' after ROOT 'a', found the end of the file");
}

TEST_CASE("End Site mistakes") {
  CHECK(error_of(edit("End Site", "End Point")) ==
        "t.bvh:10: expected 'End Site', found 'End Point'");
  CHECK(error_of(edit("\t\t\tOFFSET 0 2 0\n", "\t\t\tOFFSET 0 2 0\n\t\t\tJOINT x\n")) ==
        "t.bvh:13: JOINT inside the End Site of joint 'spine'");
  CHECK(error_of(edit("\t\t\tOFFSET 0 2 0\n\t\t}\n",
                      "\t\t\tOFFSET 0 2 0\n\t\t}\n\t\tEnd Site\n\t\t{\n\t\t}\n")) ==
        "t.bvh:14: second End Site in joint 'spine'");
  CHECK(error_of(edit("\t\t\tOFFSET 0 2 0\n", "\t\t\tOFFSET 0 2 0\n\t\t\tEnd Site\n")) ==
        "t.bvh:13: End Site inside the End Site of joint 'spine'");
}

TEST_CASE("CHANNELS after the child joints") {
  CHECK(error_of("HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n End Site\n {\n  OFFSET 0 1 0\n }\n"
                 " CHANNELS 3 Xrotation Yrotation Zrotation\n}\n") ==
        "t.bvh:5: joint 'a' has no CHANNELS line before its End Site");
}

TEST_CASE("a second ROOT is a second hierarchy, held to the same rules") {
  CHECK(error_of(edit("}\nMOTION", "}\nROOT other\n{\n}\nMOTION")) ==
        "t.bvh:16: joint 'other' has no OFFSET");
  CHECK(error_of(edit("}\nMOTION", "}\nROOT hips\n{\n}\nMOTION"))
            .find("t.bvh:16: duplicate joint name 'hips'") == 0);
  CHECK(error_of(edit("\tJOINT spine", "\tROOT spine")) ==
        "t.bvh:6: ROOT inside joint 'hips' (a joint inside a joint is JOINT)");
}

TEST_CASE("missing MOTION") {
  const std::string hierarchy_only =
      std::string(kBase).substr(0, std::string(kBase).find("MOTION"));
  CHECK(error_of(hierarchy_only) == "t.bvh:16: missing MOTION section after the hierarchy");
  CHECK(error_of(edit("MOTION", "MOTON")) ==
        "t.bvh:16: expected MOTION after the hierarchy, found 'MOTON'");
  CHECK(error_of(edit("MOTION", "MOTION 5")) == "t.bvh:16: unexpected '5' after MOTION");
}

TEST_CASE("missing or bad Frames: line") {
  CHECK(error_of(edit("Frames: 2\n", "")) ==
        "t.bvh:17: expected 'Frames:', found 'Frame Time: 0.0333333'");
  CHECK(error_of(edit("Frames: 2", "Frames: -2")) ==
        "t.bvh:17: frame count '-2' is not a non-negative integer");
  CHECK(error_of(edit("Frames: 2", "Frames: 2.5")) ==
        "t.bvh:17: frame count '2.5' is not a non-negative integer");
  CHECK(error_of(edit("Frames: 2", "Frames:")) ==
        "t.bvh:17: frame count '' is not a non-negative integer");
  CHECK(error_of(edit("Frames: 2", "Frames: 99999999999999999999")) ==
        "t.bvh:17: frame count '99999999999999999999' is too large (at most 2147483647)");
  CHECK(error_of(edit("Frames: 2", "Frames: 4000000000")) ==
        "t.bvh:17: frame count '4000000000' is too large (at most 2147483647)");
  const std::string cut = std::string(kBase).substr(0, std::string(kBase).find("Frames"));
  CHECK(error_of(cut) == "t.bvh:17: missing 'Frames:' line after MOTION (end of file)");
}

TEST_CASE("zero, negative or non-numeric frame time") {
  CHECK(error_of(edit("0.0333333", "0")) ==
        "t.bvh:18: frame time '0' must be a positive number of seconds");
  CHECK(error_of(edit("0.0333333", "-0.033")) ==
        "t.bvh:18: frame time '-0.033' must be a positive number of seconds");
  CHECK(error_of(edit("0.0333333", "inf")) ==
        "t.bvh:18: frame time 'inf' must be a positive number of seconds");
  CHECK(error_of(edit("0.0333333", "fast")) == "t.bvh:18: frame time 'fast' is not a number");
  CHECK(error_of(edit("0.0333333", "1e308")) ==
        "t.bvh:18: frame time '1e308' is out of range (1e-05 to 10 seconds)");
  CHECK(error_of(edit("0.0333333", "1e-9")) ==
        "t.bvh:18: frame time '1e-9' is out of range (1e-05 to 10 seconds)");
  CHECK(error_of(edit("Frame Time: 0.0333333", "Frame Rate: 30")) ==
        "t.bvh:18: expected 'Frame Time:', found 'Frame Rate: 30'");
}

TEST_CASE("wrong channel count on a frame line") {
  CHECK(error_of(edit("1 2 3 0 0 0 90 0 0\n", "1 2 3 0 0 0 90 0 0 7\n")) ==
        "t.bvh:19: frame line has 10 values, expected 9");
  CHECK(error_of(edit("1 2 3 0 0 0 90 0 0\n", "1 2 3 0 0 0 90 0\n")) ==
        "t.bvh:19: frame line has 8 values, expected 9");
  // A short last line after all declared frames is not a cut-off file: it is wrong.
  CHECK(error_of(edit("Frames: 2", "Frames: 1") + "1 2 3\n") ==
        "t.bvh:21: frame line has 3 values, expected 9");
}

TEST_CASE("too few frames") {
  const std::string no_frames = std::string(kBase).substr(0, std::string(kBase).find("1 2 3"));
  CHECK(error_of(no_frames) ==
        "t.bvh:19: too few frames: Frames: says 2 but no frame lines follow");
}

TEST_CASE("non-numeric, NaN and infinite frame values") {
  CHECK(error_of(edit("1 2 3 0", "1 2 x 0")) == "t.bvh:19: non-numeric value 'x' in frame 1");
  CHECK(error_of(edit("0 45 0", "0 45deg 0")) == "t.bvh:20: non-numeric value '45deg' in frame 2");
  CHECK(error_of(edit("0 45 0", "0 nan 0")) ==
        "t.bvh:20: value 'nan' in frame 2 is not a finite number");
  CHECK(error_of(edit("0 45 0", "0 -NaN 0")) ==
        "t.bvh:20: value '-NaN' in frame 2 is not a finite number");
  CHECK(error_of(edit("0 45 0", "0 INF 0")) ==
        "t.bvh:20: value 'INF' in frame 2 is not a finite number");
  CHECK(error_of(edit("0 45 0", "0 1e999 0")) ==
        "t.bvh:20: value '1e999' in frame 2 is not a finite number");
  CHECK(error_of(edit("0 45 0", "0 0x10 0")) == "t.bvh:20: non-numeric value '0x10' in frame 2");
}

TEST_CASE("line numbers count CRLF and lone CR line endings once") {
  std::string crlf = edit("0 45 0", "0 nan 0");
  std::string cr = crlf;
  for (size_t p = 0; (p = crlf.find('\n', p)) != std::string::npos; p += 2)
    crlf.replace(p, 1, "\r\n");
  for (char& c : cr)
    if (c == '\n') c = '\r';
  CHECK(error_of(crlf) == "t.bvh:20: value 'nan' in frame 2 is not a finite number");
  CHECK(error_of(cr) == "t.bvh:20: value 'nan' in frame 2 is not a finite number");
}

TEST_CASE("missing file and directory") {
  const auto r = read_bvh("/nonexistent/dir/clip.bvh");
  REQUIRE(!r.ok());
  CHECK(r.error() == "/nonexistent/dir/clip.bvh: cannot open: No such file or directory");
  const std::string dir = test::temp_dir("bvh-errors");
  const auto d = read_bvh(dir);
  REQUIRE(!d.ok());
  CHECK(d.error() == dir + ": is a directory, not a BVH file");
  REQUIRE(write_file_atomically(dir + "/empty.bvh", "").ok());
  const auto e = read_bvh(dir + "/empty.bvh");
  REQUIRE(!e.ok());
  CHECK(e.error() == dir + "/empty.bvh:1: empty file");
}

TEST_CASE("fuzz: truncations and random corruption never crash; errors are one line") {
  const std::string base = kBase;
  for (size_t n = 0; n < base.size(); ++n) {
    const auto r = parse_bvh(base.substr(0, n), "t.bvh");
    if (!r.ok()) {
      CHECK(r.error().rfind("t.bvh:", 0) == 0);
      CHECK(r.error().find('\n') == std::string::npos);
    }
  }
  std::mt19937 rng(12345);
  static const char kAlphabet[] =
      "{} \t\r\n0123456789.-+eE:abcXYZrotationpositionOFFSETCHANNELSJOINTEnd Site\x00\xff";
  const std::string alphabet(kAlphabet, sizeof kAlphabet - 1);
  int errors = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::string s = base;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const size_t pos = rng() % s.size();
      switch (rng() % 3) {
        case 0:
          s[pos] = alphabet[rng() % alphabet.size()];
          break;
        case 1:
          s.erase(pos, 1 + rng() % 8);
          break;
        default:
          s.insert(pos, 1, alphabet[rng() % alphabet.size()]);
          break;
      }
      if (s.empty()) s = "x";
    }
    const auto r = parse_bvh(s, "t.bvh");
    if (!r.ok()) {
      ++errors;
      CHECK(r.error().rfind("t.bvh:", 0) == 0);
      CHECK(r.error().find('\n') == std::string::npos);
    } else {
      // Whatever was accepted is a consistent motion.
      const Motion& m = r->motion;
      CHECK(m.rotations.size() == static_cast<size_t>(m.frame_count) * m.joint_count());
      CHECK(m.translations.size() == m.rotations.size());
      CHECK(m.frame_time_s > 0);
    }
  }
  MESSAGE(errors << " of 3000 corrupted files were refused");
  CHECK(errors > 1000);
}

TEST_CASE("joints nested absurdly deep") {
  std::string text = "HIERARCHY\nROOT j0\n{\n OFFSET 0 0 0\n CHANNELS 0\n";
  for (int i = 1; i <= 1000; ++i)
    text += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\nCHANNELS 0\n";
  CHECK(error_of(text) ==
        "t.bvh:4002: joints nested more than 1000 levels deep (unbalanced braces?)");
}

TEST_CASE("too few frames: the only frame line is cut off") {
  CHECK(error_of(edit("1 2 3 0 0 0 90 0 0\n-1 0 0.5 0 0 90 0 45 0\n", "1 2 3 0")) ==
        "t.bvh:19: too few frames: Frames: says 2 but the only frame line has 4 of 9 values");
}

TEST_CASE("no channels at all and an absurd frame count") {
  CHECK(error_of("HIERARCHY\nROOT r\n{\n OFFSET 1 2 3\n CHANNELS 0\n}\nMOTION\nFrames: 2000000000\n"
                 "Frame Time: 0.1\n") ==
        "t.bvh:8: Frames: 2000000000 for a skeleton without channels");
  CHECK(error_of("HIERARCHY\nROOT r\n{\n OFFSET 1 2 3\n CHANNELS 0\n}\nMOTION\nFrames: 1\n"
                 "Frame Time: 0.1\n0\n") == "t.bvh:10: frame line has 1 values, expected 0");
}
