// Test helper: running scripts/isomap_reference.py (scikit-learn) from a test.
#pragma once
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace manimo::test {

// Runs a shell command, returning its exit code and stdout.
inline int run_command(const std::string& cmd, std::string& out) {
  out.clear();
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return -1;
  char buf[4096];
  size_t got;
  while ((got = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, got);
  const int status = pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A Python that has scikit-learn and numpy (Debian's python3-sklearn lives under
// /usr/bin/python3, which may not be the python3 first on PATH), or "".
inline std::string python_with_sklearn() {
  std::string out;
  for (const char* py : {"/usr/bin/python3", "python3"})
    if (run_command(std::string(py) + " -c 'import sklearn, numpy' 2>/dev/null", out) == 0)
      return py;
  return "";
}

// Full-precision CSV number.
inline std::string csv_number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace manimo::test

// `py_var` = a Python with scikit-learn; when there is none, the rest of the test case is
// skipped with a message, or fails under .ci/run (MANIMO_REQUIRE_REFERENCES=1), where
// scripts/install-deps.sh has installed python3-sklearn and a skip would hide a broken check.
#define MANIMO_REQUIRE_SKLEARN(py_var, what)                                                       \
  const std::string py_var = manimo::test::python_with_sklearn();                                  \
  if (py_var.empty()) {                                                                            \
    CHECK_MESSAGE(std::getenv("MANIMO_REQUIRE_REFERENCES") == nullptr,                             \
                  "no python3 with scikit-learn and numpy, but MANIMO_REQUIRE_REFERENCES is "      \
                  "set");                                                                          \
    MESSAGE("SKIPPED " what ": no python3 with scikit-learn and numpy (Debian: python3-sklearn)"); \
    return;                                                                                        \
  }
