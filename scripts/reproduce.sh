#!/usr/bin/env bash
# The main job: build the FMUs, then reproduce the paper's experiment into results/.
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
cargo run --release -p fmu-build -- --out "$ROOT/fmus"
