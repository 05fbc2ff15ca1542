#!/usr/bin/env bash
# Fails when a C++ source of the project differs from .clang-format (Google base, 100 columns).
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format >/dev/null || { echo "check-format: clang-format is not installed (apt-get install clang-format)" >&2; exit 1; }
git ls-files '*.cpp' '*.hpp' | xargs clang-format --dry-run -Werror
