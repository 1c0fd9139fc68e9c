#!/bin/sh
# Runs a GUI test under a virtual X server with Mesa's software OpenGL. Exits 77 (ctest's
# "skipped") when xvfb-run is not installed.
if ! command -v xvfb-run >/dev/null 2>&1; then
  echo "xvfb-run is not installed (apt install xvfb xauth): skipping $1"
  exit 77
fi
exec xvfb-run -a -s '-screen 0 1280x800x24' "$@"
