#!/usr/bin/env bash
# Latency of the plant FMU's 1 ms fmi2DoStep through the C API, both integrator modes:
# a C host (benches/latency/host.c) dlopens the packaged StewartPlatform FMU, times every
# call and prints per scenario and mode median, mean, p99, p99.9, p99.99 and max (µs),
# over all calls and over each step's minimum across repeats (machine noise filtered).
# Not part of the test command; wall clock: run it on a quiet machine (uptime is printed).
# Usage: bash scripts/bench_latency.sh [--seconds S] [--repeats R] [scenario ...]
#   scenarios: k100 k100slam k400 k400slam drift forces sines slam force (default: all)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
seconds=20 repeats=3 scenarios=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds=$2; shift 2 ;;
    --repeats) repeats=$2; shift 2 ;;
    *) scenarios+=("$1"); shift ;;
  esac
done
[ ${#scenarios[@]} -gt 0 ] || scenarios=(k100 k100slam k400 k400slam drift forces sines slam force)
work=target/latency
mkdir -p "$work"
cargo build --release --quiet --workspace
cargo run --release --quiet --bin fmu-package >/dev/null
rm -rf "$work/StewartPlatform" && mkdir -p "$work/StewartPlatform"
python3 -m zipfile -e target/fmu/StewartPlatform.fmu "$work/StewartPlatform"
cc -std=c99 -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -Wall -Werror -O2 -o "$work/latency_host" benches/latency/host.c -ldl -lm
echo "StewartPlatform fmi2DoStep, 1 ms steps, ${seconds} s per run, ${repeats} runs; $(uptime)"
echo "| scenario | mode | median µs | mean | p99 | p99.9 | p99.99 | max | per-step min over runs: median | mean | p99 | p99.9 | p99.99 | max |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
for s in "${scenarios[@]}"; do
  for mode in 0 1; do
    "$work/latency_host" "$work/StewartPlatform" "$s" "$mode" 5e-4 "$seconds" "$repeats"
  done
done
