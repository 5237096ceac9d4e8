#!/usr/bin/env bash
# Every test: Rust unit and integration tests (physics, C boundary, `fmi` crate import),
# then the fmpy suite against the packaged FMUs.
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
cargo test --release --workspace
python -m pytest -q tests/python
