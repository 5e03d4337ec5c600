#!/usr/bin/env bash
# A scratch crate that depends on this one builds the library as an rlib
# only: no cdylib, no staticlib, no cbindgen (the C ABI is feature "capi",
# and `make` builds the C library). Run by .ci/run.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
dep="$(mktemp -d)/dependent"
trap 'rm -rf "$(dirname "$dep")"' EXIT
mkdir -p "$dep/src"
cat > "$dep/Cargo.toml" <<TOML
[package]
name = "dependent"
version = "0.0.0"
edition = "2021"

[dependencies]
jm = { package = "jm-trajectories", path = "$root" }
TOML
echo 'fn main() { assert_eq!(jm::Generator::new(jm::Profile::TylerA, 0.1).axis(jm::Move::new(0.0, 1.0, 0.67, 0.2)).fastest_time(), Ok(4.5)); }' > "$dep/src/main.rs"
cd "$dep"
log="$(cargo build -v 2>&1)"
jm_line="$(grep -E -- "--crate-name jm " <<<"$log")"
grep -q -- "--crate-type rlib" <<<"$jm_line" || { echo "jm not built as an rlib"; exit 1; }
if grep -q -E -- "--crate-type (cdylib|staticlib)" <<<"$jm_line"; then echo "a dependent builds the C library"; exit 1; fi
if cargo tree | grep -q cbindgen; then echo "a dependent builds cbindgen"; exit 1; fi
cargo run -q
echo "dependent: jm as an rlib only, no cbindgen, no libjm.so/libjm.a"
