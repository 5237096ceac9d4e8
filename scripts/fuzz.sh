#!/usr/bin/env bash
# Fuzzes the FMI C boundary (fuzz/fuzz_targets/fmi_calls.rs) with libFuzzer and
# AddressSanitizer for SECONDS seconds (default 60), starting from the checked-in corpus.
#   ./scripts/fuzz.sh [SECONDS] [extra libFuzzer flags, e.g. -runs=10000000]
# New corpus entries go to target/fuzz-corpus, not into the repository. cargo-fuzz is
# installed from crates.io if missing; a nightly toolchain is used if there is one, else
# the stable one with RUSTC_BOOTSTRAP=1 (the sanitizer flags are nightly-only options).
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
SECONDS_TO_RUN="${1:-60}"
shift || true
if ! cargo fuzz --version >/dev/null 2>&1; then
  cargo install --quiet --locked cargo-fuzz
fi
if rustup toolchain list 2>/dev/null | grep -q '^nightly'; then
  TOOLCHAIN=(+nightly)
else
  TOOLCHAIN=()
  export RUSTC_BOOTSTRAP=1
fi
mkdir -p target/fuzz-corpus
cd fuzz
cargo "${TOOLCHAIN[@]}" fuzz run fmi_calls ../target/fuzz-corpus corpus/fmi_calls -- \
  -max_total_time="$SECONDS_TO_RUN" -print_final_stats=1 "$@"
