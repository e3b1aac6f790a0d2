#!/usr/bin/env bash
# Fails when a C++ source differs from the committed .clang-format (clang-format 14).
# scripts/check_format.sh --fix rewrites them instead.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
command -v clang-format >/dev/null || { echo "check_format: clang-format not installed"; exit 1; }
mapfile -t files < <(git ls-files '*.cpp' '*.h' 2>/dev/null || find core render ui app tests bench -name '*.cpp' -o -name '*.h')
if [ "${1:-}" = "--fix" ]; then clang-format -i "${files[@]}"; exit 0; fi
bad=$(clang-format --dry-run "${files[@]}" 2>&1 | grep -oE '^[^:]+\.(cpp|h)' | sort -u || true)
if [ -n "$bad" ]; then
  echo "check_format: these files differ from .clang-format (fix: bash scripts/check_format.sh --fix):"
  echo "$bad"
  exit 1
fi
echo "format ok: ${#files[@]} files"
