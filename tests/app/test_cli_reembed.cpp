// `manimo reembed` (the editor's live sliders on the command line): a built space embedded
// again with another k or N; options left out keep the space's values; what cannot be done
// is one line on stderr, exit code 1, and no file.
#include <doctest/doctest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/space/space_file.h"
#include "test_support.h"

using namespace manimo;
using namespace manimo::test;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// The demo walks built once for the file, 200 samples.
const std::string& walk_space() {
  static const std::string path = [] {
    const std::string p = temp_dir("cli-reembed") + "/walks.space";
    const RunResult r = run_manimo("build '" + source_dir() + "/assets/demo/walk' -o '" + p +
                                   "' --samples 200 --time-limit 60");
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    return p;
  }();
  return path;
}

std::string last_line(std::string s) {
  while (!s.empty() && s.back() == '\n') s.pop_back();
  const size_t nl = s.rfind('\n');
  return s.substr(nl == std::string::npos ? 0 : nl + 1);
}

}  // namespace

TEST_CASE("reembed writes the space at another k and N, keeping what is not given") {
  const std::string out = temp_dir("cli-reembed-out") + "/k8.space";
  const RunResult r =
      run_manimo("reembed '" + walk_space() + "' -o '" + out + "' --neighbors 8 --samples 120");
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const json j = json::parse(r.out);
  CHECK(j["neighbors"] == 8);
  CHECK(j["clips"] == 12);
  CHECK(j["dense_kept"] == 108);
  CHECK(j["lambda"] == 1.0);
  CHECK(j["reembed_s"].get<double>() > 0);
  auto space = load_space(out);
  REQUIRE_MESSAGE(space.ok(), space.error());
  CHECK(space->neighbors_used == 8);
  CHECK(space->embedded_count() == 120);
  CHECK(space->parameters.samples == 120);
  CHECK(space->parameters.neighbors == 8);
  CHECK(space->notes.back().find("live re-embedding of the samples a build made") == 0);
}

TEST_CASE("reembed errors are one line, exit 1, and write nothing") {
  const std::string dir = temp_dir("cli-reembed-bad");
  const std::string out = dir + "/bad.space";
  SUBCASE("k too small") {
    const RunResult r = run_manimo("reembed '" + walk_space() + "' -o '" + out + "' --neighbors 2");
    CHECK(r.exit_code == 1);
    CHECK(r.out.empty());
    CHECK(last_line(r.err) == walk_space() +
                                  ": clips: ISOMAP: the 2-nearest-neighbour graph has 2 connected "
                                  "components; use a larger k");
  }
  SUBCASE("both k and epsilon") {
    const RunResult r =
        run_manimo("reembed '" + walk_space() + "' -o '" + out + "' --neighbors 5 --epsilon 0.5");
    CHECK(r.exit_code == 1);
    CHECK(last_line(r.err) == "give either --neighbors or --epsilon, not both");
  }
  SUBCASE("lambda out of range") {
    const RunResult r = run_manimo("reembed '" + walk_space() + "' -o '" + out + "' --lambda 9");
    CHECK(r.exit_code == 1);
    CHECK(last_line(r.err).find("lambda must be between 0.5 and 3") != std::string::npos);
  }
  SUBCASE("no such space") {
    const RunResult r = run_manimo("reembed '" + dir + "/none.space' -o '" + out + "'");
    CHECK(r.exit_code == 1);
    CHECK(last_line(r.err).find("none.space") != std::string::npos);
  }
  CHECK_FALSE(fs::exists(out));
}
