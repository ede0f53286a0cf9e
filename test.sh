#!/usr/bin/env bash
# The tests: builds ebweld and runs every test, GPU tests on whatever adapter is found (lavapipe
# where there is no GPU; it is installed if missing). A test that finds no adapter fails. The
# tools that check the outputs independently (a headless browser, Python's meshio) are
# installed too.
set -euo pipefail
cd "$(dirname "$0")"
source scripts/setup.sh
source scripts/test_tools.sh
# One test at a time: each GPU test keeps both cores busy on lavapipe (two at a time took the
# whole suite 1507 s against 1523 s one at a time, every test twice as long).
cargo test --release -- --test-threads 1 "$@"
