#!/usr/bin/env bash
# The hostile-input audit (docs/RELIABILITY.md): builds the release binary, collects the
# malformed BVH files of the test suite, and gives every input of scripts/audit_inputs.py to
# `manimo`: each must end without a signal, under 1 GB peak RSS and 2 s.
# Usage: bash scripts/audit_inputs.sh [EXTRA_DIR...]   (e.g. build-fuzz/fuzz/corpus/bvh)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MANIMO_BUILD_DIR:-$root/build}"
bash "$root/scripts/build.sh" --target manimo test_bvh_errors > /dev/null
work="$build/audit"
rm -rf "$work"
mkdir -p "$work/bad_bvh"
MANIMO_BAD_BVH_DIR="$work/bad_bvh" "$build/tests/test_bvh_errors" > /dev/null
python3 "$root/scripts/audit_inputs.py" "$build/manimo" "$work/bad_bvh" "$work/run" "$@"
