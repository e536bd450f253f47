#!/usr/bin/env bash
# Fails when a tracked C++ file differs from .clang-format (clang-format 14,
# Debian 12). Fix with: git ls-files '*.cpp' '*.hpp' | xargs clang-format -i
set -euo pipefail
cd "$(dirname "$0")/.."
if ! git ls-files '*.cpp' '*.hpp' | xargs clang-format --dry-run --Werror; then
  echo "tbeam: formatting differs from .clang-format (see above); run:" >&2
  echo "  git ls-files '*.cpp' '*.hpp' | xargs clang-format -i" >&2
  exit 1
fi
echo "clang-format: $(git ls-files '*.cpp' '*.hpp' | wc -l) files formatted"
