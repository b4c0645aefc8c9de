#!/usr/bin/env bash
# Sets up (apt-get), builds and runs every test: library, tools and workflow smoke test.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
"$top/scripts/setup.sh"
"$top/scripts/build.sh"
ctest --test-dir "$top/build" --output-on-failure -j "$(nproc)" "$@"
