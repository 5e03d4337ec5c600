#!/usr/bin/env bash
# Runs each fuzz target for SECONDS (default 60) on the stable toolchain
# (RUSTC_BOOTSTRAP lets cargo-fuzz pass its -Z flags), with the address
# sanitizer. Corpora live in fuzz/corpus/<target> (not committed; seeds:
# examples/ and fuzz/seeds/). Usage: fuzz/run.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")"
secs=${1:-60}
command -v cargo-fuzz >/dev/null || cargo install cargo-fuzz --locked
export RUSTC_BOOTSTRAP=1
mkdir -p corpus/csv corpus/config corpus/generate
cp ../examples/*.csv corpus/csv/ 2>/dev/null || true
cp ../examples/*.toml corpus/config/ 2>/dev/null || true
cp seeds/generate/* corpus/generate/
for t in csv config generate; do
  echo "== fuzz $t for ${secs}s"
  cargo fuzz run "$t" --release -- -max_total_time="$secs" -rss_limit_mb=2048 -timeout=10 corpus/"$t"
done
