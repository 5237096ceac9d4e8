# Sourced by the other scripts: a project-local Python venv with the pinned packages,
# and LIBCLANG_PATH pointing at the libclang that the `libclang` wheel ships, which the
# fmi-sys build (bindgen) needs.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VENV="$ROOT/.venv"
if [ ! -x "$VENV/bin/python" ]; then
  python3 -m venv "$VENV"
fi
if ! cmp -s "$ROOT/requirements.txt" "$VENV/.requirements.installed" 2>/dev/null; then
  "$VENV/bin/python" -m pip install --quiet --disable-pip-version-check -r "$ROOT/requirements.txt"
  cp "$ROOT/requirements.txt" "$VENV/.requirements.installed"
fi
export PATH="$VENV/bin:$PATH"
if [ -z "${LIBCLANG_PATH:-}" ]; then
  LIBCLANG_PATH="$("$VENV/bin/python" -c 'import clang, os; print(os.path.join(os.path.dirname(clang.__file__), "native"))')"
  export LIBCLANG_PATH
  # The wheel ships libclang without clang's own headers (stddef.h); the C compiler's
  # are equivalent for the FMI headers.
  if [ -z "${BINDGEN_EXTRA_CLANG_ARGS:-}" ] && command -v cc >/dev/null 2>&1; then
    export BINDGEN_EXTRA_CLANG_ARGS="-isystem $(cc -print-file-name=include)"
  fi
fi
cd "$ROOT"
