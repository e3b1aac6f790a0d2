#!/usr/bin/env bash
# Configures DIR (default build-asan) as the clang ASan + UBSan build: the whole suite plus
# the libFuzzer targets (tests/fuzz/). Used by scripts/fuzz.sh, scripts/test_sanitized.sh
# and CI; a directory configured before is left as it is.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build-asan}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DMANIMO_SANITIZE=ON -DMANIMO_FUZZ=ON > /dev/null
fi
