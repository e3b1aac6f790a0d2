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
ctest --output-on-failure -j"$(nproc)" "$@"
