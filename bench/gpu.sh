#!/usr/bin/env bash
# For a machine with a GPU: the kernel benchmark (1e5, 1e6 and, where memory allows, 1e7
# particles) and one full seed scene, each result kept under bench/gpu/. Run from anywhere:
#   bench/gpu.sh            # adapter chosen by wgpu (the discrete GPU first)
#   EBWELD_ADAPTER=NVIDIA bench/gpu.sh
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh
cargo build --release --quiet
out=bench/gpu
mkdir -p "$out"
./target/release/ebweld info | tee "$out/info.txt"
./target/release/ebweld bench --json "$out/bench.json" --out "$out" | tee "$out/bench.txt"
# The seed's first scene at its own resolution: 10 mm plates without a gap, conduction.
start=$(date +%s)
./target/release/ebweld run cases/iron_nogap.toml --out "$out/iron_nogap" --quiet | tee "$out/iron_nogap.txt"
echo "iron_nogap: $(( $(date +%s) - start )) s wall" | tee -a "$out/iron_nogap.txt"
