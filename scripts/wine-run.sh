#!/usr/bin/env bash
# Runs a Windows executable under Wine, quietly and in the project's own Wine prefix: the
# cargo runner of x86_64-pc-windows-gnu (scripts/platforms.sh).
#
#     scripts/wine-run.sh program.exe [ARGS...]
#
# Wine older than 8.13 lacks bcryptprimitives.dll, which Rust's std imports; a stand-in
# built from tests/wine/process_prng.c is put on the Windows PATH (a newer Wine's own DLL
# takes precedence over it).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SHIM="$ROOT/target/wine/shim"
if [ ! -f "$SHIM/bcryptprimitives.dll" ] || [ "$ROOT/tests/wine/process_prng.c" -nt "$SHIM/bcryptprimitives.dll" ]; then
  mkdir -p "$SHIM"
  x86_64-w64-mingw32-gcc -O2 -shared -s -o "$SHIM/bcryptprimitives.dll" "$ROOT/tests/wine/process_prng.c" -lbcrypt
fi
export WINEPREFIX="${WINEPREFIX:-$ROOT/target/wine/prefix}"
export WINEDEBUG="${WINEDEBUG:--all}"
# No Mono or Gecko installer dialogs: the programs are plain console executables.
export WINEDLLOVERRIDES="${WINEDLLOVERRIDES:-mscoree,mshtml=}"
export WINEPATH="$SHIM${WINEPATH:+;$WINEPATH}"
if [ ! -d "$WINEPREFIX" ]; then
  mkdir -p "$WINEPREFIX"
  wineboot --init >/dev/null 2>&1 || true
fi
WINE="$(command -v wine64 || command -v wine)"
exec "$WINE" "$@"
