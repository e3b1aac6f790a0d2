// `manimo info` and `manimo convert`, run as the user runs them.
#include <doctest/doctest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/base/atomic_file.h"
#include "core/bvh/bvh.h"
#include "test_support.h"

using namespace manimo;

namespace {

std::string q(const std::string& path) { return "'" + path + "'"; }

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

const char* const kSmall =
    "HIERARCHY\nROOT hips\n{\n\tOFFSET 0 0 0\n\tCHANNELS 6 Xposition Yposition Zposition "
    "Zrotation Xrotation Yrotation\n\tEnd Site\n\t{\n\t\tOFFSET 0 1 0\n\t}\n}\n"
    "MOTION\nFrames: 3\nFrame Time: 0.0166666666666667\n"
    "0 0 0 0 0 0\n1 0 0 0 0 10\n2 0 0 0 0 20\n";

}  // namespace

TEST_CASE("info prints one JSON object per file with the documented keys") {
  const auto r = test::run_manimo("info " + q(test::fixture("chain.bvh")));
  CHECK(r.exit_code == 0);
  CHECK(r.err == "");
  const auto lines = lines_of(r.out);
  REQUIRE(lines.size() == 1);
  CHECK(lines[0] == "{\"file\":\"" + test::fixture("chain.bvh") +
                        "\",\"joints\":4,\"frames\":2,\"fps\":30.0,\"duration_s\":0.066667,"
                        "\"channels\":15,\"format\":\"BVH\",\"up\":\"y\",\"unit\":\"cm\","
                        "\"hierarchies\":1}");
}

TEST_CASE("info succeeds on all 92 Bandai files: 22 joints, 30 fps each") {
  MANIMO_REQUIRE_BANDAI(dir);
  const auto files = test::bandai_files();
  REQUIRE(files.size() == 92);
  std::string args = "info";
  for (const auto& f : files) args += " " + q(f);
  const auto r = test::run_manimo(args);
  CHECK(r.exit_code == 0);
  CHECK(r.err == "");
  const auto lines = lines_of(r.out);
  REQUIRE(lines.size() == 92);
  for (size_t i = 0; i < files.size(); ++i) {
    const auto j = nlohmann::json::parse(lines[i]);
    CHECK(j["file"] == files[i]);
    CHECK(j["joints"] == 22);
    CHECK(j["fps"] == 30.0);
    CHECK(j["channels"] == 132);
    const int frames = j["frames"];
    CHECK(frames >= 46);
    CHECK(frames <= 466);
    CHECK(j["duration_s"].get<double>() == doctest::Approx(frames * 0.0333333).epsilon(1e-6));
  }
}

TEST_CASE("info goes on after a bad file and exits 1; errors are one line on stderr") {
  const std::string dir = test::temp_dir("cli-info");
  const std::string bad = dir + "/bad.bvh";
  REQUIRE(write_file_atomically(bad, "HIERARCHY\nROOT a\n{\n OFFSET 0 0\n").ok());
  const std::string good = test::fixture("chain.bvh");
  const auto r = test::run_manimo("info " + q(bad) + " " + q(dir + "/missing.bvh") + " " + q(good));
  CHECK(r.exit_code == 1);
  CHECK(r.err == bad + ":4: OFFSET of joint 'a' needs 3 numbers, found 2\n" + dir +
                     "/missing.bvh: cannot open: No such file or directory\n");
  const auto lines = lines_of(r.out);
  REQUIRE(lines.size() == 1);
  CHECK(nlohmann::json::parse(lines[0])["file"] == good);
  std::filesystem::remove_all(dir);
}

TEST_CASE("info: the .bvh extension in any case; warnings go to stderr") {
  const std::string dir = test::temp_dir("cli-info-warn");
  const std::string path = dir + "/Clip With Spaces.BVH";
  std::string text = kSmall;
  text.replace(text.find("Frames: 3"), 9, "Frames: 4");
  REQUIRE(write_file_atomically(path, text).ok());
  const auto r = test::run_manimo("info " + q(path));
  CHECK(r.exit_code == 0);
  CHECK(r.err == "warning: " + path + ":12: Frames: says 4 but 3 frame lines follow; loaded 3\n");
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["frames"] == 3);
  CHECK(j["fps"] == 60.0);
  CHECK(j["duration_s"] == 0.05);
  CHECK(j["joints"] == 1);
  CHECK(j["channels"] == 6);
  std::filesystem::remove_all(dir);
}

TEST_CASE("info hands paths that are not .bvh to the space-file summary") {
  const std::string dir = test::temp_dir("cli-info-space");
  // Not a space file either: whatever the space summary says, it is a failure, and the BVH
  // reader must not have tried it (no BVH message, no JSON line).
  const std::string path = dir + "/notes.txt";
  REQUIRE(write_file_atomically(path, "HIERARCHY\n").ok());
  const auto r = test::run_manimo("info " + q(path));
  CHECK(r.exit_code == 1);
  CHECK(r.out == "");
  CHECK(r.err.find("no ROOT joint") == std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("info without files is a usage error") {
  const auto r = test::run_manimo("info");
  CHECK(r.exit_code != 0);
  CHECK(r.err.find("files is required") != std::string::npos);
}

TEST_CASE("convert writes the file again (round trip)") {
  const std::string dir = test::temp_dir("cli-convert");
  const std::string out = dir + "/out file.bvh";
  const auto r = test::run_manimo("convert " + q(test::fixture("chain.bvh")) + " " + q(out));
  CHECK(r.exit_code == 0);
  CHECK(r.err == "");
  CHECK(r.out == out + ": wrote 4 joints, 2 frames\n");
  const auto written = read_file(out);
  const auto original = read_file(test::fixture("chain.bvh"));
  REQUIRE(written.ok());
  REQUIRE(original.ok());
  CHECK(*written == *original);
  std::filesystem::remove_all(dir);
}

TEST_CASE("convert a Bandai clip; the result reads back with the same summary") {
  MANIMO_REQUIRE_BANDAI(dir);
  const std::string tmp = test::temp_dir("cli-convert-bandai");
  const std::string in = dir + "/dataset-2_run_normal_004.bvh";
  const std::string out = tmp + "/run.bvh";
  const auto r = test::run_manimo("convert " + q(in) + " " + q(out));
  REQUIRE(r.exit_code == 0);
  const auto a = test::run_manimo("info " + q(in));
  const auto b = test::run_manimo("info " + q(out));
  auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  ja.erase("file");
  jb.erase("file");
  CHECK(ja == jb);
  std::filesystem::remove_all(tmp);
}

TEST_CASE("convert errors: one line, exit 1, nothing written") {
  const std::string dir = test::temp_dir("cli-convert-err");
  const std::string bad = dir + "/bad.bvh";
  const std::string out = dir + "/out.bvh";
  REQUIRE(write_file_atomically(bad, std::string(kSmall) + "1 2\n").ok());
  auto r = test::run_manimo("convert " + q(bad) + " " + q(out));
  CHECK(r.exit_code == 1);
  CHECK(r.err == bad + ":17: frame line has 2 values, expected 6\n");
  CHECK(r.out == "");
  CHECK(!std::filesystem::exists(out));

  r = test::run_manimo("convert " + q(dir + "/none.bvh") + " " + q(out));
  CHECK(r.exit_code == 1);
  CHECK(r.err == dir + "/none.bvh: cannot open: No such file or directory\n");

  r = test::run_manimo("convert " + q(test::fixture("chain.bvh")) + " " +
                       q(dir + "/no/dir/out.bvh"));
  CHECK(r.exit_code == 1);
  CHECK(r.err.rfind(dir + "/no/dir/out.bvh: cannot create a temporary file beside it: ", 0) == 0);
  CHECK(lines_of(r.err).size() == 1);

  r = test::run_manimo("convert " + q(bad));
  CHECK(r.exit_code != 0);
  CHECK(r.err.find("out is required") != std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("info and convert on the quirky fixture (BOM, CRLF, names with spaces)") {
  const std::string in = test::fixture("quirks.bvh");
  auto r = test::run_manimo("info " + q(in));
  CHECK(r.exit_code == 0);
  CHECK(r.out ==
        "{\"file\":\"" + in +
            "\",\"joints\":2,\"frames\":3,\"fps\":120.0,\"duration_s\":0.025,\"channels\":9,"
            "\"format\":\"BVH\",\"up\":\"y\",\"unit\":\"cm\",\"hierarchies\":1}\n");
  const std::string dir = test::temp_dir("cli-quirks");
  const std::string out = dir + "/clean.bvh";
  r = test::run_manimo("convert " + q(in) + " " + q(out));
  REQUIRE(r.exit_code == 0);
  const auto text = read_file(out);
  REQUIRE(text.ok());
  CHECK(text->find("ROOT mixamorig:Hips\n") != std::string::npos);
  CHECK(text->find("\tJOINT Left Up.Leg 01\n") != std::string::npos);
  CHECK(text->find("\t\tEnd Site Left Toe End\n") != std::string::npos);
  CHECK(text->find("Frame Time: 0.008333333333333333\n") != std::string::npos);
  CHECK(text->find('\r') == std::string::npos);
  std::filesystem::remove_all(dir);
}
