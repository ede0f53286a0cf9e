#!/usr/bin/env bash
# The main job: builds ebweld and runs the built-in default weld. Outputs go to ./out/default
# (or pass ebweld's own arguments, e.g. ./run.sh run cases/iron_nogap.toml --out out/nogap).
set -euo pipefail
cd "$(dirname "$0")"
source scripts/setup.sh
cargo build --release --quiet
if [ $# -eq 0 ]; then
    set -- run --out out/default
fi
exec ./target/release/ebweld "$@"
