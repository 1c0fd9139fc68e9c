#!/usr/bin/env bash
# The plugin SDK from outside the tree: builds the documented example plugin against the SDK that
# packaging.deb unpacked into WORK/root, loads and runs it with the installed CLI, and checks
# that a plugin for another stage API is refused, both by the CMake helper and by the host.
#   sdk-test.sh CMAKE GENERATOR CXX LAUNCHER WORK EXAMPLE_SRC WRONGAPI_PLUGIN_DIR VERSION STAGE_API
set -euo pipefail
cmake=$1 generator=$2 cxx=$3 launcher=$4 work=$5 example=$6 wrongapi_dir=$7 version=$8 api=$9
fail() { echo "FAIL: $*" >&2; exit 1; }
step() { echo "--- $*"; }
unset BIMESH_PLUGIN_PATH LD_LIBRARY_PATH CMAKE_PREFIX_PATH
usr="$work/root/usr"
cli="$usr/bin/bimesh"
[ -x "$cli" ] || fail "no installed tree at $usr (packaging.deb makes it)"
input="$usr/share/bimesh/examples/single-TT.off"
rm -rf "$work/sdk"
mkdir -p "$work/sdk"
configure() {  # configure SRC BUILD: against the installed SDK only
  "$cmake" -S "$1" -B "$2" -G "$generator" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx" \
    ${launcher:+-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher"} -DCMAKE_PREFIX_PATH="$usr" \
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
}

step "configure and build the example plugin out of tree"
start=$(date +%s)
configure "$example" "$work/sdk/build" >"$work/sdk/configure.log" 2>&1 || { cat "$work/sdk/configure.log"; fail "configure failed"; }
found=$(grep '^bimesh_DIR:' "$work/sdk/build/CMakeCache.txt" | cut -d= -f2)
[ "$(realpath "$found")" = "$(realpath "$usr/lib/cmake/bimesh")" ] || fail "find_package(bimesh) used '$found', not the installed SDK"
"$cmake" --build "$work/sdk/build" >"$work/sdk/build.log" 2>&1 || { cat "$work/sdk/build.log"; fail "build failed"; }
echo "configure and build took $(( $(date +%s) - start )) s"
plugin="$work/sdk/build/libbimesh_example_scale.so"
[ -f "$plugin" ] || fail "no $plugin"

step "the installed CLI loads it through BIMESH_PLUGIN_PATH"
out=$(BIMESH_PLUGIN_PATH="$work/sdk/build" "$cli" plugins 2>&1)
echo "$out"
grep -qE "^loaded +example\.scale .*$plugin\$" <<<"$out" || fail "example.scale was not loaded"

step "bimesh run surface.scale (factor 2: eight times the volume)"
BIMESH_PLUGIN_PATH="$work/sdk/build" "$cli" run surface.scale -i "$input" -o "$work/sdk/scaled.off" -p factor=2 -q \
  || fail "bimesh run surface.scale failed"
volume() { "$cli" quality "$1" --json | sed -n 's/.*"volume": *\([0-9.eE+-]*\).*/\1/p' | head -1; }
v0=$(volume "$input") v1=$(volume "$work/sdk/scaled.off")
echo "volume $v0 -> $v1"
awk -v a="$v0" -v b="$v1" 'BEGIN { r = b / a; exit !(r > 7.99 && r < 8.01) }' || fail "volume ratio is not 8: $v0 -> $v1"

step "a plugin for another API is refused by the installed host with a clear message"
out=$(BIMESH_PLUGIN_PATH="$wrongapi_dir" "$cli" plugins 2>&1 || true)
line=$(grep -A1 "test.wrongapi" <<<"$out") || fail "the wrong-API test plugin is not listed: $out"
echo "$line"
grep -q "^FAILED" <<<"$line" || fail "the wrong-API plugin was not refused"
grep -qF "built for stage API 99, but this bimesh provides API $api; rebuild the plugin" <<<"$line" \
  || fail "unclear message for the wrong-API plugin"

step "bimesh_add_stage_plugin refuses metadata for another API at configure time"
cp -r "$example" "$work/sdk/wrong-src"
sed -i "s/\"api\": *$api/\"api\": $((api + 1))/" "$work/sdk/wrong-src/scale.json"
grep -q "\"api\": $((api + 1))" "$work/sdk/wrong-src/scale.json" || fail "could not edit the copied scale.json"
if configure "$work/sdk/wrong-src" "$work/sdk/wrong-build" >"$work/sdk/wrong.log" 2>&1; then
  fail "configuring a plugin for API $((api + 1)) succeeded"
fi
# CMake wraps long messages: compare with the whitespace folded.
tr -s ' \n' '  ' <"$work/sdk/wrong.log" | grep -qF "declares stage API $((api + 1)), but this bimesh SDK ($version) provides stage API $api" \
  || { cat "$work/sdk/wrong.log"; fail "no clear message for metadata of another API"; }
echo "ok"
