#!/bin/sh
# `cmake --install` into a fresh prefix; the installed binary then runs from another folder,
# without the source tree, on the assets installed beside it; KITCHENSIM_ASSETS overrides them.
# Usage: install_test.sh BUILD_DIR
set -eu
build=$1
prefix=$(mktemp -d /tmp/kitchensim_install.XXXXXX)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" >/dev/null
test -x "$prefix/bin/kitchensim"
test -f "$prefix/share/kitchensim/assets/scenarios/default.yaml"
test -x "$prefix/share/kitchensim/scripts/plot-run"

cd "$prefix"
# a short episode of the default scenario: its task cannot finish (exit 3), its files are written
rc=0
env -u KITCHENSIM_ASSETS "$prefix/bin/kitchensim" run --duration 0.05 --out "$prefix/out" \
  >/dev/null || rc=$?
test "$rc" -eq 3
grep -q "\"scenario\": \"$prefix/share/kitchensim/assets/scenarios/default.yaml\"" \
  "$prefix/out/run.json"

# the README's commands as written, `assets/...` from a folder that has none: the installed ones
PATH="$prefix/bin:$PATH"
env -u KITCHENSIM_ASSETS kitchensim scene assets/scenes/kitchen.yaml | grep -q green_can
env -u KITCHENSIM_ASSETS kitchensim net assets/tasks/case_study.yaml --format dot | grep -q digraph

# the override: a folder without assets is an input error naming the file it looked for
rc=0
KITCHENSIM_ASSETS="$prefix/elsewhere" "$prefix/bin/kitchensim" run --duration 0.05 \
  --out "$prefix/out2" >/dev/null 2>"$prefix/err" || rc=$?
test "$rc" -eq 2
grep -q "$prefix/elsewhere/scenarios/default.yaml" "$prefix/err"
echo "install_test: installed binary and assets work from $prefix"
