// The physical-control commands as other tools call them: quantities, solve, strip; every
// bad input gives one line on stderr and exit code 1.
#include <doctest/doctest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "test_support.h"

using namespace manimo::test;
using nlohmann::json;

namespace {
std::string demo(const std::string& rest) {
  return "'" + source_dir() + "/assets/demo/" + rest + "'";
}

std::vector<json> lines_of(const std::string& out) {
  std::vector<json> v;
  std::istringstream in(out);
  for (std::string l; std::getline(in, l);) v.push_back(json::parse(l));
  return v;
}

std::string last_line(std::string s) {
  while (!s.empty() && s.back() == '\n') s.pop_back();
  const size_t nl = s.rfind('\n');
  return s.substr(nl == std::string::npos ? 0 : nl + 1);
}
}  // namespace

TEST_CASE("quantities: one JSON line per clip, in the frame --target takes") {
  const RunResult r = run_manimo("quantities " + demo("grab/grab_high_right.bvh") + " " +
                                 demo("step_over/step_over_left_high_right_low.bvh"));
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const std::vector<json> l = lines_of(r.out);
  REQUIRE(l.size() == 2);
  CHECK(l[0]["wrist_end"][0].get<double>() == doctest::Approx(-50).epsilon(1e-4));
  CHECK(l[0]["wrist_end"][1].get<double>() == doctest::Approx(150).epsilon(1e-4));
  CHECK(l[0]["wrist_end"][2].get<double>() == doctest::Approx(40).epsilon(1e-4));
  CHECK(l[1]["foot_clearance_left"].get<double>() == doctest::Approx(50).epsilon(0.02));
  CHECK(l[1]["foot_clearance_right"].get<double>() == doctest::Approx(25).epsilon(0.02));
  for (const char* k : {"wrist_peak", "root_speed", "cadence", "turn_rate"})
    CHECK(l[0].contains(k));
  // A space: one line per source clip, or the motion at a point.
  const RunResult s = run_manimo("quantities " + demo("spaces/grab.space"));
  REQUIRE_MESSAGE(s.exit_code == 0, s.err);
  CHECK(lines_of(s.out).size() == 9);
  const RunResult at = run_manimo("quantities " + demo("spaces/grab.space") + " --at 0,0");
  REQUIRE_MESSAGE(at.exit_code == 0, at.err);
  CHECK(lines_of(at.out).at(0)["point"] == json::array({0.0, 0.0}));
}

TEST_CASE("solve writes the motion and prints the point, the achieved values and the error") {
  const std::string dir = temp_dir("cli-solve");
  const RunResult r = run_manimo("solve " + demo("spaces/grab.space") +
                                 " --target wrist_end=-30,130,40 -o '" + dir + "/a.bvh'");
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const json j = json::parse(r.out);
  CHECK(j["point"].size() == 2);
  CHECK(j["targets"][0]["target"] == "wrist_end=-30,130,40");
  CHECK(j["error"].get<double>() < 8);
  CHECK(j["exact"].is_null());
  CHECK(std::filesystem::exists(dir + "/a.bvh"));
  // The written motion measures what the line says.
  const RunResult q = run_manimo("quantities '" + dir + "/a.bvh'");
  REQUIRE(q.exit_code == 0);
  const json m = json::parse(q.out);
  for (int c = 0; c < 3; ++c)
    CHECK(m["wrist_end"][c].get<double>() ==
          doctest::Approx(j["achieved"]["wrist_end"][c].get<double>()).epsilon(1e-3));
  // --exact meets it.
  const RunResult e = run_manimo("solve " + demo("spaces/grab.space") +
                                 " --target wrist_end=-30,130,40 --exact -o '" + dir + "/b.bvh'");
  REQUIRE_MESSAGE(e.exit_code == 0, e.err);
  const json x = json::parse(e.out);
  CHECK(x["exact"]["error_after"].get<double>() < 0.5);
  CHECK(x["exact"]["error_before"].get<double>() == doctest::Approx(j["error"].get<double>()));
  CHECK(x["exact"]["max_joint_change_deg"].get<double>() > 0);
  CHECK(x["outside_reachable"] == false);
  // Out of reach: said, not pretended.
  const RunResult o = run_manimo("solve " + demo("spaces/grab.space") +
                                 " --target wrist_end=60,200,40 -o '" + dir + "/c.bvh'");
  REQUIRE(o.exit_code == 0);
  CHECK(json::parse(o.out)["outside_reachable"] == true);
  CHECK(o.err.find("outside what this space reaches") != std::string::npos);
}

TEST_CASE("solve and strip: bad input is one line and exit 1") {
  const std::string dir = temp_dir("cli-solve-errors");
  const RunResult a =
      run_manimo("solve " + demo("spaces/grab.space") + " --target elbow=1 -o '" + dir + "/x.bvh'");
  CHECK(a.exit_code == 1);
  CHECK(last_line(a.err).rfind("--target 'elbow=1': unknown quantity 'elbow'", 0) == 0);
  const RunResult b = run_manimo("solve " + demo("spaces/grab.space") +
                                 " --target root_speed=100 --exact -o '" + dir + "/x.bvh'");
  CHECK(b.exit_code == 1);
  CHECK(last_line(b.err) == "--exact corrects a wrist_peak or wrist_end target; none was given");
  const RunResult c = run_manimo("strip " + demo("spaces/grab.space") +
                                 " --from 0,0 --to 1 --count 3 -o '" + dir + "/s'");
  CHECK(c.exit_code == 1);
  CHECK(last_line(c.err) == "--from/--to: the space has 2 dimensions, got 1 coordinates");
  CHECK_FALSE(std::filesystem::exists(dir + "/x.bvh"));
}

TEST_CASE("strip writes N motions along the line, one JSON line each") {
  const std::string dir = temp_dir("cli-strip");
  const RunResult r = run_manimo("strip " + demo("spaces/step_over.space") +
                                 " --from -0.3,0 --to 0.3,0 --count 4 -o '" + dir + "/s'");
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const std::vector<json> l = lines_of(r.out);
  REQUIRE(l.size() == 4);
  CHECK(l[0]["point"] == json::array({-0.3, 0.0}));
  CHECK(l[3]["point"][0].get<double>() == doctest::Approx(0.3));
  for (int i = 0; i < 4; ++i)
    CHECK(std::filesystem::exists(dir + "/s/strip_0" + std::to_string(i) + ".bvh"));
}
