#!/usr/bin/env bash
# The whole test suite built with clang's AddressSanitizer + UndefinedBehaviorSanitizer in
# build-asan/ (leak checks on; any report fails its test). The only suppression is for the
# GL driver's own allocations kept until exit (scripts/lsan_gl_driver.supp).
# Usage: bash scripts/test_sanitized.sh [CTEST ARGS...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MANIMO_ASAN_BUILD_DIR:-$root/build-asan}"
bash "$root/scripts/install-deps.sh"
bash "$root/scripts/sanitize_configure.sh" suite "$build"
cmake --build "$build" -j"$(nproc)"
# abort_on_error: a report ends the process with SIGABRT, which no test mistakes for an
# ordinary failure exit code it expects.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:check_initialization_order=1:strict_init_order=1"
export LSAN_OPTIONS="suppressions=$root/scripts/lsan_gl_driver.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:abort_on_error=1:print_stacktrace=1"
cd "$build"
# Not run here: tests whose assertions are about speed, which a build 3-10 times slower
# cannot meet (they run in the release suite, scripts/test.sh):
#   test_demo_library      generate-demo refuses a demo space whose 1 s resampling limit was hit
#   test_grab_midpoint     expects 1000 samples from a resampling with a time limit
#   test_preprocess_bandai asserts that preprocessing the Bandai walks takes under 1 s
# and test_solve, whose random grab targets are met within 0.5 cm by the gcc release build
# but not by this clang -O1 build (worst 1.27 cm; no sanitizer report): the local search is
# that sensitive to rounding (docs/RELIABILITY.md).
# MANIMO_SANITIZE_ALL=1 runs them too.
skip='^(test_demo_library|test_grab_midpoint|test_preprocess_bandai|test_solve)$'
[ "${MANIMO_SANITIZE_ALL:-}" = 1 ] && skip='^$'
ctest --output-on-failure -j"$(nproc)" -E "$skip|^gui_" "$@"
# The real-window tests (Xvfb, Mesa llvmpipe) run with leak checks off: Mesa unloads its
# driver before exit, so its leaked allocations have no module or function name left that a
# suppression could match ("<unknown module>"). ASan and UBSan stay on; the editor's own
# code is leak-checked by the headless ImGui tests above.
ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0" ctest --output-on-failure -j"$(nproc)" -R '^gui_' "$@"
