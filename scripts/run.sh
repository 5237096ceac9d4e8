#!/usr/bin/env bash
# Runs one command in the project's environment, from the repository's root: the `.venv`
# with the pinned packages of requirements.txt first on PATH (created if missing), and
# LIBCLANG_PATH set for the fmi-sys bindings that cargo builds (scripts/env.sh). Every
# command in README.md and docs/ that needs either goes through it, so it runs as written
# in a new shell:
#   ./scripts/run.sh python python/first_simulation.py
#   ./scripts/run.sh cargo bench --bench plant
if [ "$#" -eq 0 ]; then
  echo "usage: ./scripts/run.sh COMMAND [ARGUMENTS...]   (runs from the repository's root)" >&2
  exit 2
fi
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
exec "$@"
