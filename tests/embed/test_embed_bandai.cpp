// The "done when" lines for `manimo embed` on the 35 shared Bandai walks:
//  (a) the coordinates match scikit-learn's Isomap(metric='precomputed') run on the exported
//      distance matrix with the same k and d (relative Procrustes error < 1e-3), via
//      scripts/isomap_reference.py;
//  (b) in the 2-D space the nearest neighbour of at least 34 of 35 clips has the clip's own
//      style, and the residual variance at d = 2 is at most 0.05.
#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "python_reference.h"
#include "test_support.h"

namespace fs = std::filesystem;

namespace {
struct Coords {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
};

Coords read_coords(const std::string& path) {
  Coords c;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::getline(ss, cell, ',');
    c.names.push_back(cell);
    std::vector<double> row;
    while (std::getline(ss, cell, ',')) row.push_back(std::stod(cell));
    c.rows.push_back(row);
  }
  return c;
}

std::string style_of(const std::string& name) {
  const std::string rest = name.substr(name.find("walk_") + 5);
  return rest.substr(0, rest.find('_'));
}

std::string walks_args() {
  std::string args;
  for (const auto& f : manimo::test::bandai_files("_walk_")) args += "'" + f + "' ";
  return args;
}

}  // namespace

TEST_CASE(
    "(b) 2-D embed of the 35 walks: nearest neighbours share the style; residual variance <= "
    "0.05") {
  if (manimo::test::bandai_files("_walk_").size() != 35) {
    MESSAGE("SKIPPED: ../shared/data/bandai is absent; this test needs the 35 real walks");
    return;
  }
  const std::string dir = manimo::test::temp_dir("embed-walks");
  const auto r = manimo::test::run_manimo("embed " + walks_args() + "--coords '" + dir + "/Y.csv'");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const Coords c = read_coords(dir + "/Y.csv");
  REQUIRE(c.names.size() == 35);
  int same = 0;
  for (size_t i = 0; i < 35; ++i) {
    size_t best = i;
    double best_d = 1e300;
    for (size_t j = 0; j < 35; ++j) {
      if (j == i) continue;
      const double dx = c.rows[i][0] - c.rows[j][0], dy = c.rows[i][1] - c.rows[j][1];
      if (dx * dx + dy * dy < best_d) {
        best_d = dx * dx + dy * dy;
        best = j;
      }
    }
    const bool ok = style_of(c.names[i]) == style_of(c.names[best]);
    same += ok;
    if (!ok) MESSAGE(c.names[i], " -> nearest ", c.names[best]);
  }
  // "residual variance by dimension {1: ..., 2: 0.0173..., ...}" on stderr.
  std::smatch m;
  REQUIRE(std::regex_search(
      r.err, m, std::regex("residual variance by dimension \\{1: ([0-9.e-]+), 2: ([0-9.e-]+)")));
  const double rv2 = std::stod(m[2].str());
  MESSAGE("nearest neighbour has the clip's style: ", same,
          " / 35; residual variance at d = 2: ", rv2);
  CHECK(same >= 34);
  CHECK(rv2 <= 0.05);
  fs::remove_all(dir);
}

TEST_CASE(
    "(a) embed matches scikit-learn's Isomap(metric='precomputed') on the exported distances") {
  if (manimo::test::bandai_files("_walk_").size() != 35) {
    MESSAGE("SKIPPED: ../shared/data/bandai is absent; this test needs the 35 real walks");
    return;
  }
  MANIMO_REQUIRE_SKLEARN(py, "the scikit-learn comparison");
  const std::string dir = manimo::test::temp_dir("embed-sklearn");
  const std::string script = manimo::test::source_dir() + "/scripts/isomap_reference.py";
  for (const int k : {6, 10}) {
    for (const int d : {2, 3}) {
      const std::string opts = "--neighbors " + std::to_string(k) + " --dims " + std::to_string(d);
      const auto r = manimo::test::run_manimo("embed " + walks_args() + opts + " --coords '" + dir +
                                              "/Y.csv' --distances '" + dir + "/D.csv'");
      INFO(r.err);
      REQUIRE(r.exit_code == 0);
      std::string out;
      const int rc = manimo::test::run_command(
          py + " '" + script + "' '" + dir + "/D.csv' '" + dir + "/Y.csv' " + opts, out);
      MESSAGE("k = ", k, ", d = ", d, ": ", out);
      if (rc == 77) {
        MESSAGE("SKIPPED: ", out);
        return;
      }
      std::smatch m;
      REQUIRE(std::regex_search(out, m, std::regex("\"procrustes_error\": ([0-9.e+-]+)")));
      CHECK(std::stod(m[1].str()) < 1e-3);
      CHECK(rc == 0);
    }
  }
  fs::remove_all(dir);
}
