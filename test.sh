#!/usr/bin/env bash
# The tests: builds ebweld and runs every test, GPU tests on whatever adapter is found (lavapipe
# where there is no GPU; it is installed if missing). A test that finds no adapter fails. The
# tools that check the outputs independently (a headless browser, Python's meshio) are
# installed too.
set -euo pipefail
cd "$(dirname "$0")"
source scripts/setup.sh
source scripts/test_tools.sh
# Two tests at a time: lavapipe leaves a core idle while one test compiles shaders, encodes
# commands or waits on a readback (four tests: 163 s one at a time, 89 s two at a time).
cargo test --release -- --test-threads 2 "$@"
