// Usage errors from the command-line parser are one line with exit code 2, like every
// other error; --help and --version still print and succeed.
#include <doctest/doctest.h>

#include <algorithm>

#include "test_support.h"

using manimo::test::run_manimo;

static int line_count(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

TEST_CASE("a missing required argument is one line naming it, exit code 2") {
  const auto r = run_manimo("synth some.space");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "manimo: --at is required (see 'manimo synth --help')\n");
  CHECK(r.out.empty());
}

TEST_CASE("an unknown option is one line, exit code 2") {
  const auto r = run_manimo("info --bogus x.bvh");
  CHECK(r.exit_code == 2);
  CHECK(line_count(r.err) == 1);
  CHECK(r.err.find("--bogus") != std::string::npos);
}

TEST_CASE("--help and --version succeed") {
  const auto help = run_manimo("build --help");
  CHECK(help.exit_code == 0);
  CHECK(help.out.find("--samples") != std::string::npos);
  const auto version = run_manimo("--version");
  CHECK(version.exit_code == 0);
  CHECK(version.out.find("manimo") != std::string::npos);
}
