#!/usr/bin/env bash
# The fair tuning on the physical scenario (docs/studies.md §5), after ./scripts/reproduce.sh
# (it runs the FMUs in fmus/): the two tuning studies on Dask, the gains of least cost
# flown once more with the table and the claims (results/tuning.md), then the robustness
# study of the tuned controllers (results/studies/robustness-tuned/report.md).
#   ./scripts/tuning.sh [--scheduler tcp://host:8786]
# Interrupted, the same command resumes where it stopped. About two minutes on two cores.
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
python python/sweep.py studies/tuning.toml --quiet "$@"
python python/sweep.py studies/tuning-integral.toml --quiet "$@"
python python/tuning.py --fmus "$ROOT/fmus" --out "$ROOT/results" studies/tuning.toml studies/tuning-integral.toml
python python/sweep.py studies/robustness-tuned.toml --quiet "$@"
