#!/usr/bin/env bash
# cmake --install into a temporary prefix, then the installed clod: its version, its files, and
# a command that needs a helper script (clod report runs tools/plot_holeform.py), which it must
# find under PREFIX/share/clod/tools, not in the source tree it was built from.
#   tests/install/install_test.sh BUILD_DIR [CMAKE]
set -euo pipefail
build=$1
cmake=${2:-cmake}
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
fail() { echo "install test: $*" >&2; exit 1; }

"$cmake" --install "$build" --prefix "$prefix" > "$prefix/install.log" || fail "cmake --install failed"
clod="$prefix/bin/clod"
[ -x "$clod" ] || fail "no $clod"
version=$("$clod" --version)
[[ "$version" =~ ^clod\ [0-9]+\.[0-9]+\.[0-9]+\ \(.+\)$ ]] || fail "--version printed '$version'"
for f in share/clod/tools/plot_holeform.py share/clod/tools/plot_repose.py \
         share/clod/scenes/pile.yaml share/doc/clod/README.md share/doc/clod/scene.md; do
  [ -f "$prefix/$f" ] || fail "not installed: $f"
done
"$clod" validate "$prefix/share/clod/scenes/examples/head_on_glass.yaml" > /dev/null \
  || fail "the installed example scene does not validate"

# A stand-in interpreter records the script clod hands it (no matplotlib needed).
mkdir -p "$prefix/report"
echo '{}' > "$prefix/report/metrics.json"
printf '#!/bin/sh\necho "$1" > "%s/script_used"\n' "$prefix" > "$prefix/python"
chmod +x "$prefix/python"
env -u CLOD_TOOLS_DIR CLOD_PYTHON="$prefix/python" "$clod" report "$prefix/report" > /dev/null \
  || fail "clod report failed"
used=$(cat "$prefix/script_used")
[ "$used" = "$prefix/share/clod/tools/plot_holeform.py" ] || fail "clod report ran '$used'"
echo "install test: $prefix/bin/clod ($version) runs $used"
