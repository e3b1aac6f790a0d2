#!/usr/bin/env bash
# Configures a clang ASan + UBSan build (docs/RELIABILITY.md).
# Usage: bash scripts/sanitize_configure.sh suite|fuzz DIR
#   suite: the whole test suite under the sanitizers (scripts/test_sanitized.sh, build-asan/).
#   fuzz:  the same plus libFuzzer's coverage on every file and the fuzz targets of tests/fuzz
#          (scripts/fuzz.sh, build-fuzz/). A separate folder, so that the suite does not pay
#          for the coverage instrumentation.
# -O1 with line tables: about twice as fast to build as -O2 -g, and still full stack traces.
# NDEBUG as in the release build, so the suite tests the code that ships.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
kind="$1"
build="$2"
case "$kind" in
  suite) fuzz=OFF ;;
  fuzz) fuzz=ON ;;
  *) echo "sanitize_configure: the kind is 'suite' or 'fuzz' (got '$kind')" >&2; exit 2 ;;
esac
flags="-O1 -gline-tables-only -DNDEBUG"
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="$flags" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$flags" \
  -DMANIMO_SANITIZE=ON -DMANIMO_FUZZ="$fuzz" > /dev/null
