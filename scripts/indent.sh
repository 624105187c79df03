#!/usr/bin/env bash
# Formats every *.h and *.cc under include/, source/, examples/ and tests/
# in place with clang-format 14 and the repository's .clang-format (the
# ctest unit.format checks the same files).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
exec "$top/tests/harness/check_format.sh" --fix "$top"
