#!/usr/bin/env bash
# Set-up, a build of everything, and every test (each GoogleTest case is its own CTest entry).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
cmake --workflow --preset test
