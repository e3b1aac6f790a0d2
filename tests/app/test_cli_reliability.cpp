// The command line on hostile input: names and paths that are not UTF-8, absurd numbers,
// outputs that cannot be written, several bad inputs at once. Every case is an answer
// (a result or a one-line error, exit 1), never an abort.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/base/atomic_file.h"
#include "core/bvh/bvh.h"
#include "core/space/space_file.h"
#include "space_test_data.h"
#include "test_support.h"

using namespace manimo;
using namespace manimo::test;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const std::string kLatin1 = "caf\xE9";            // "café" as Latin-1: not UTF-8
const std::string kReplacement = "\xEF\xBF\xBD";  // U+FFFD
const std::string kNote = "note: some names or paths are not UTF-8";

std::string q(const std::string& s) { return "'" + s + "'"; }
std::string grab(const std::string& name) {
  return source_dir() + "/assets/demo/grab/" + name + ".bvh";
}

std::string last_line(std::string err) {
  while (!err.empty() && err.back() == '\n') err.pop_back();
  const size_t nl = err.rfind('\n');
  return err.substr(nl == std::string::npos ? 0 : nl + 1);
}

void check_error(const RunResult& r, const std::string& message) {
  CHECK(r.exit_code == 1);
  CHECK(r.out == "");
  CHECK(last_line(r.err) == message);
}

// Four demo grabs copied under Latin-1 file names, and a space built from them.
struct Latin1Set {
  std::string dir, clips, space;
};
const Latin1Set& latin1_set() {
  static const Latin1Set set = [] {
    Latin1Set s;
    s.dir = temp_dir("cli-latin1");
    s.clips = s.dir + "/" + kLatin1 + "_clips";
    fs::create_directory(s.clips);
    for (const char* n : {"grab_high_left", "grab_high_right", "grab_low_left", "grab_low_right"})
      fs::copy_file(grab(n), s.clips + "/" + kLatin1 + "_" + n + ".bvh");
    s.space = s.dir + "/" + kLatin1 + ".space";
    const RunResult r =
        run_manimo("build " + q(s.clips) + " -o " + q(s.space) + " --samples 40 --cycle none");
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    CHECK(r.err.find("build: " + kNote) != std::string::npos);
    const json j = json::parse(r.out);  // valid JSON: the path's bad byte is U+FFFD
    CHECK(j["space"] == s.dir + "/caf" + kReplacement + ".space");
    REQUIRE(fs::exists(s.space));  // written at the exact bytes given
    return s;
  }();
  return set;
}

}  // namespace

TEST_CASE("clips with Latin-1 names: info, synth and project answer in valid JSON") {
  const Latin1Set& s = latin1_set();
  const RunResult info = run_manimo("info " + q(s.space));
  REQUIRE_MESSAGE(info.exit_code == 0, info.err);
  CHECK(info.err.find("info: " + kNote) != std::string::npos);
  const json i = json::parse(info.out);
  CHECK(i["clips"][0]["name"] == "caf" + kReplacement + "_grab_high_left");
  CHECK(i["space"] == s.dir + "/caf" + kReplacement + ".space");

  const std::string out = s.dir + "/" + kLatin1 + "_out.bvh";  // a non-UTF-8 -o path
  // At the first clip's point, so its (replaced) name is the first neighbour.
  char at[100];
  std::snprintf(at, sizeof at, "%.17g,%.17g", i["clips"][0]["coordinates"][0].get<double>(),
                i["clips"][0]["coordinates"][1].get<double>());
  const RunResult synth = run_manimo("synth " + q(s.space) + " --at " + at + " -o " + q(out));
  REQUIRE_MESSAGE(synth.exit_code == 0, synth.err);
  CHECK(synth.err.find("synth: " + kNote) != std::string::npos);
  const json j = json::parse(synth.out);
  CHECK(j["file"] == s.dir + "/caf" + kReplacement + "_out.bvh");
  CHECK(j["neighbors"][0]["name"] == "caf" + kReplacement + "_grab_high_left");
  CHECK(read_bvh(out).ok());

  const std::string clip = s.clips + "/" + kLatin1 + "_grab_low_left.bvh";
  const RunResult project = run_manimo("project " + q(s.space) + " " + q(clip));
  REQUIRE_MESSAGE(project.exit_code == 0, project.err);
  const json p = json::parse(project.out);
  CHECK(p["nearest"] == "caf" + kReplacement + "_grab_low_left");
}

TEST_CASE("strip, quantities, solve and convert with non-UTF-8 names and paths print valid UTF-8") {
  const Latin1Set& s = latin1_set();
  const std::string bad = "caf" + kReplacement;
  // strip: the -o folder is not UTF-8; every line names its file (before: type_error.316).
  const std::string strip_dir = s.dir + "/" + kLatin1 + "_strip";
  const RunResult info = run_manimo("info " + q(s.space));
  REQUIRE(info.exit_code == 0);
  const json i = json::parse(info.out);
  char from[100], to[100];
  std::snprintf(from, sizeof from, "%.17g,%.17g", i["clips"][0]["coordinates"][0].get<double>(),
                i["clips"][0]["coordinates"][1].get<double>());
  std::snprintf(to, sizeof to, "%.17g,%.17g", i["clips"][1]["coordinates"][0].get<double>(),
                i["clips"][1]["coordinates"][1].get<double>());
  const RunResult strip = run_manimo("strip " + q(s.space) + " --from " + from + " --to " + to +
                                     " --count 2 -o " + q(strip_dir));
  REQUIRE_MESSAGE(strip.exit_code == 0, strip.err);
  CHECK(strip.err.find("strip: " + kNote) != std::string::npos);
  const size_t nl = strip.out.find('\n');
  REQUIRE(nl != std::string::npos);
  CHECK(json::parse(strip.out.substr(0, nl))["file"] == s.dir + "/" + bad + "_strip/strip_00.bvh");
  CHECK(read_bvh(strip_dir + "/strip_01.bvh").ok());

  // quantities of the space: one line per clip, named by its (replaced) Latin-1 name.
  const RunResult qs = run_manimo("quantities " + q(s.space));
  REQUIRE_MESSAGE(qs.exit_code == 0, qs.err);
  CHECK(qs.err.find("quantities: " + kNote) != std::string::npos);
  CHECK(json::parse(qs.out.substr(0, qs.out.find('\n')))["motion"] == bad + "_grab_high_left");
  // quantities of a clip file whose path is not UTF-8.
  const std::string clip = s.clips + "/" + kLatin1 + "_grab_low_left.bvh";
  const RunResult qc = run_manimo("quantities " + q(clip));
  REQUIRE_MESSAGE(qc.exit_code == 0, qc.err);
  CHECK(json::parse(qc.out)["motion"] ==
        s.dir + "/" + bad + "_clips/" + bad + "_grab_low_left.bvh");

  // solve -o a non-UTF-8 path.
  const std::string solved = s.dir + "/" + kLatin1 + "_solved.bvh";
  const RunResult sv =
      run_manimo("solve " + q(s.space) + " --target wrist_end=-30,130,40 -o " + q(solved));
  REQUIRE_MESSAGE(sv.exit_code == 0, sv.err);
  CHECK(json::parse(sv.out)["file"] == s.dir + "/" + bad + "_solved.bvh");
  CHECK(read_bvh(solved).ok());

  // convert: its one stdout line names the output, replaced (before: the raw bytes).
  const std::string converted = s.dir + "/" + kLatin1 + "_converted.bvh";
  const RunResult cv = run_manimo("convert " + q(clip) + " " + q(converted));
  REQUIRE_MESSAGE(cv.exit_code == 0, cv.err);
  CHECK(cv.out.rfind(s.dir + "/" + bad + "_converted.bvh: wrote ", 0) == 0);
  CHECK(read_bvh(converted).ok());
}

TEST_CASE("names that are not UTF-8 inside a space file are shown replaced, not fatal") {
  Space s = synthetic_space();
  s.clips[0].name = "walk_\xFF\xFE";
  s.clips[1].file = "/data/" + kLatin1 + ".bvh";
  s.skeleton.joints[0].name = "hips\xC0";
  {
    const SharedSkeleton shared = share_skeleton(s.skeleton);
    for (Motion& m : s.samples) m.set_skeleton(shared);
  }
  s.notes = {"note \xE9"};
  const std::string path = temp_dir("cli-bad-names") + "/names.space";
  REQUIRE(save_space(path, s).ok());
  const RunResult r = run_manimo("info " + q(path));
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const json j = json::parse(r.out);
  CHECK(j["clips"][0]["name"] == "walk_" + kReplacement + kReplacement);
  CHECK(j["clips"][1]["file"] == "/data/caf" + kReplacement + ".bvh");
  CHECK(j["notes"][0] == "note " + kReplacement);
}

TEST_CASE("build --frames has an upper bound, checked before any work") {
  const std::string out = " -o " + q(temp_dir("cli-frames") + "/x.space");
  for (const char* frames : {"2000000000", "100000", "10001"})
    check_error(run_manimo("build " + q(grab("grab_low_left")) + out + " --frames " + frames),
                std::string("frames must be between 2 and 10000 (got ") + frames + ")");
  const RunResult embed = run_manimo("embed " + q(grab("grab_low_left")) + " --frames 100000");
  CHECK(embed.exit_code == 2);  // a usage error
  CHECK(last_line(embed.err) ==
        "manimo: --frames: Value 100000 not in range 2 to 10000 (see 'manimo embed --help')");
}

TEST_CASE("absurd numbers get messages that say what is wrong") {
  const std::string out = " -o " + q(temp_dir("cli-absurd") + "/x.space");
  check_error(run_manimo("build " + q(grab("grab_low_left")) + out + " --time-limit inf"),
              "time-limit must be a finite number of seconds, 0 or more (got inf)");
  // A subnormal coordinate is a number like any other.
  const std::string dir = temp_dir("cli-subnormal");
  const RunResult r =
      run_manimo("synth " + q(latin1_set().space) + " --at 1e-320,0 -o " + q(dir + "/s.bvh"));
  CHECK_MESSAGE(r.exit_code == 0, r.err);
  check_error(
      run_manimo("synth " + q(latin1_set().space) + " --at 1e400,0 -o " + q(dir + "/s.bvh")),
      "--at: '1e400' is not a finite number");
}

TEST_CASE("a BVH with an absurd frame time is refused by name and line, not built") {
  const std::string dir = temp_dir("cli-frame-time");
  std::string text = *read_file(grab("grab_low_left"));
  const size_t at = text.find("Frame Time:");
  REQUIRE(at != std::string::npos);
  text.replace(at, text.find('\n', at) - at, "Frame Time: 1e308");
  const std::string bad = dir + "/slow.bvh";
  REQUIRE(write_file_atomically(bad, text).ok());
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  const std::string message = bad + ":" + std::to_string(line) +
                              ": frame time '1e308' is out of range (1e-05 to 10 seconds)";
  check_error(run_manimo("build " + q(bad) + " " + q(grab("grab_low_right")) + " -o " +
                         q(dir + "/x.space")),
              message);
  check_error(run_manimo("info " + q(bad)), message);
}

TEST_CASE("build checks its output before reading anything") {
  const std::string dir = temp_dir("cli-output");
  const RunResult missing =
      run_manimo("build " + q(grab("grab_low_left")) + " -o " + q(dir + "/missing_dir/x.space"));
  check_error(missing, dir + "/missing_dir/x.space: cannot write it: the folder " + dir +
                           "/missing_dir does not exist");
  CHECK(missing.err.find("build: reading") == std::string::npos);
  std::ofstream(dir + "/file") << "x";
  check_error(run_manimo("build " + q(grab("grab_low_left")) + " -o " + q(dir + "/file/x.space")),
              dir + "/file/x.space: cannot write it: " + dir + "/file is not a folder");
  fs::create_directory(dir + "/folder.space");
  check_error(run_manimo("build " + q(grab("grab_low_left")) + " -o " + q(dir + "/folder.space")),
              dir + "/folder.space: cannot write it: it is a folder");
  check_error(run_manimo("synth " + q(latin1_set().space) + " --at 0,0 -o " +
                         q(dir + "/missing_dir/x.bvh")),
              dir + "/missing_dir/x.bvh: cannot write it: the folder " + dir +
                  "/missing_dir does not exist");
}

TEST_CASE("build lists every unreadable input, not only the first") {
  const std::string dir = temp_dir("cli-bad-set");
  REQUIRE(write_file_atomically(dir + "/a.bvh", "HIERARCHY\nROOT a\n").ok());
  REQUIRE(write_file_atomically(dir + "/b.bvh", "not a bvh\n").ok());
  const RunResult r = run_manimo("build " + q(dir + "/a.bvh") + " " + q(grab("grab_low_left")) +
                                 " " + q(dir + "/b.bvh") + " -o " + q(dir + "/x.space"));
  check_error(r, "2 of 3 input files cannot be read (listed above)");
  CHECK(r.err.find(dir + "/a.bvh:") != std::string::npos);
  CHECK(r.err.find(dir + "/b.bvh:1:") != std::string::npos);
}

TEST_CASE("project on a space with a corrupt neighbour count names the file") {
  Space s = synthetic_space();
  s.neighbors_used = 100000;
  const std::string path = temp_dir("cli-neighbors") + "/k.space";
  REQUIRE(save_space(path, s).ok());
  check_error(run_manimo("project " + q(path) + " " + q(grab("grab_low_left"))),
              path + ": corrupt space file (neighbors_used 100000 is not between 1 and 59)");
}

TEST_CASE("a build of the largest sample count warns what it costs before starting") {
  const RunResult r =
      run_manimo("build " + q(temp_dir("cli-warn") + "/none.bvh") + " -o x.space --samples 10000");
  CHECK(r.exit_code == 1);
  CHECK(r.err.rfind("build: warning: --samples 10000", 0) == 0);
}
