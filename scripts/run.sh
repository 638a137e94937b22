#!/usr/bin/env bash
# Set-up, a release build, and the app opened on lesson L01. With no display, the screenshots
# of L01 in both languages are written instead, and the script says where.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
cmake --preset default
cmake --build --preset app

if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ] && [ -z "${QT_QPA_PLATFORM:-}" ]; then
  echo "run: no display found (DISPLAY is not set), so no window can open."
  for lang in en th; do
    ./build/app/cgstep export L01 --lang "$lang" --out "build/screenshots/$lang"
  done
  echo "run: the screenshots of L01 are in build/screenshots/en and build/screenshots/th"
  exit 0
fi
exec ./build/app/cgstep --lesson L01 --step 1 "$@"
