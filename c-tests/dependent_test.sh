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

# The core alone: a crate that depends on jm-core builds nothing of the C
# ABI, the command line, HIRDLS or the simulator (its only dependency is
# thiserror and that crate's own).
core="$(mktemp -d)/core-dependent"
trap 'rm -rf "$(dirname "$dep")" "$(dirname "$core")"' EXIT
mkdir -p "$core/src"
cat > "$core/Cargo.toml" <<TOML
[package]
name = "core-dependent"
version = "0.0.0"
edition = "2021"

[dependencies]
jm-core = { path = "$root/crates/jm-core" }
TOML
echo 'fn main() { assert_eq!(jm_core::Generator::new(jm_core::Profile::TylerB, 0.1).axis(jm_core::Move::new(0.0, 1.0, 0.67, 0.2)).fastest_time(), Ok(6.4)); }' > "$core/src/main.rs"
cd "$core"
deps="$(cargo tree -e normal --prefix none | sed 's/ (.*//; s/ v[0-9].*//' | sort -u | tr '\n' ' ')"
for bad in libc cbindgen clap jm-hirdls jm-sim serde serde_json png fontdue toml; do
  if grep -qw -- "$bad" <<<"$deps"; then echo "jm-core pulls in $bad: $deps"; exit 1; fi
done
grep -qw thiserror <<<"$deps" || { echo "unexpected jm-core dependencies: $deps"; exit 1; }
cargo run -q
echo "core dependent: jm-core alone ($deps)"
