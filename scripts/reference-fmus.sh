#!/usr/bin/env bash
# The Rust reference models (examples/reference-fmus: BouncingBall, VanDerPol, Feedthrough)
# against the C Reference-FMUs of the Modelica Association, in fmpy, FMI 2.0 and 3.0,
# co-simulation and model exchange; then the per-call bench of both, side by side.
#
#     scripts/reference-fmus.sh DIR
#
# DIR holds the C FMUs as their release archive lays them out: DIR/2.0/*.fmu and
# DIR/3.0/*.fmu (BouncingBall, VanDerPol, Feedthrough at least). They are not part of this
# repository and CI has no copy: without them the comparison tests are skipped and the
# bench times ours alone.
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
DIR="${1:-${ROV_FMU_REFERENCE_FMUS:-}}"
if [ -z "$DIR" ] || [ ! -d "$DIR/2.0" ] || [ ! -d "$DIR/3.0" ]; then
  echo "usage: scripts/reference-fmus.sh DIR   (DIR/2.0/*.fmu and DIR/3.0/*.fmu: the C Reference-FMUs)" >&2
  exit 2
fi
export ROV_FMU_REFERENCE_FMUS="$(cd "$DIR" && pwd)"
for version in 2.0 3.0; do
  for model in BouncingBall VanDerPol Feedthrough; do
    if [ ! -f "$ROV_FMU_REFERENCE_FMUS/$version/$model.fmu" ]; then
      echo "reference-fmus: $ROV_FMU_REFERENCE_FMUS/$version/$model.fmu is missing" >&2
      exit 2
    fi
  done
done
python -m pytest -q -s tests/python/test_reference_models.py -k against_the_c_model -p no:cacheprovider
cargo bench --quiet -p reference-fmus --bench calls
