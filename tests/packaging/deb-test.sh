#!/usr/bin/env bash
# Builds the .deb packages and the .tar.gz, unpacks them into a throwaway root and runs the
# installed tools from there, with no build-tree paths in the environment.
#   deb-test.sh CPACK CPACK_CONFIG WORK VERSION PLUGIN_FILES(comma-separated) HAS_STUDIO BUILD_CLI [QM_FILES]
set -euo pipefail
cpack=$1 config=$2 work=$3 version=$4 plugins=$5 studio=$6 build_cli=$7 qm=${8:-}
fail() { echo "FAIL: $*" >&2; exit 1; }
step() { echo "--- $*"; }
contains() { grep -qF -- "$2" <<<"$1" || fail "$3"; }
# Nothing from the build tree may leak into the installed tools' search paths.
unset BIMESH_PLUGIN_PATH LD_LIBRARY_PATH

rm -rf "$work"
mkdir -p "$work/pkg"
step "cpack -G DEB;TGZ"
start=$(date +%s)
"$cpack" --config "$config" -G "DEB;TGZ" -B "$work/pkg" >"$work/cpack.log" 2>&1 || { cat "$work/cpack.log"; fail "cpack failed"; }
echo "cpack took $(( $(date +%s) - start )) s"
deb=$(ls "$work"/pkg/bimesh_"$version"_*.deb 2>/dev/null) || fail "no bimesh_${version}_*.deb in $work/pkg"
dev=$(ls "$work"/pkg/bimesh-dev_"$version"_*.deb 2>/dev/null) || fail "no bimesh-dev_${version}_*.deb in $work/pkg"
tgz=$(ls "$work"/pkg/bimesh-"$version"-*.tar.gz 2>/dev/null) || fail "no bimesh-${version}-*.tar.gz in $work/pkg"
ls -l "$deb" "$dev" "$tgz"

step "package metadata"
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
# Found by dpkg-shlibdeps, and the Qt runtime plugins it cannot see.
for p in libqt6core6 libtbb12 libqt6gui6 libqt63drender6 libgl1-mesa-dri; do
  contains "$depends" "$p" "Depends lacks $p"
done
grep -q "libbimesh" <<<"$depends" && fail "Depends names the package's own library: $depends"
contains "$(dpkg-deb -f "$dev" Depends)" "bimesh (= $version)" "bimesh-dev does not depend on bimesh (= $version)"

files=$(dpkg-deb -c "$deb")
devfiles=$(dpkg-deb -c "$dev")
for f in ./usr/bin/bimesh ./usr/lib/bimesh/libbimesh.so.0 ./usr/share/man/man1/bimesh.1.gz \
         ./usr/share/bimesh/examples/single-TT.off; do
  contains "$files" "$f" "$deb lacks $f"
done
IFS=, read -ra plugin_files <<<"$plugins"
[ ${#plugin_files[@]} -gt 0 ] || fail "no plugins given"
for p in "${plugin_files[@]}"; do contains "$files" "./usr/lib/bimesh/plugins/$p" "$deb lacks plugin $p"; done
if [ "$studio" = 1 ]; then
  for f in ./usr/bin/bimesh-studio ./usr/share/applications/bimesh-studio.desktop \
           ./usr/share/icons/hicolor/scalable/apps/bimesh-studio.svg ./usr/share/mime/packages/bimesh.xml; do
    contains "$files" "$f" "$deb lacks $f"
  done
fi
for q in $qm; do contains "$files" "./usr/share/bimesh/translations/$q" "$deb lacks the translation $q"; done
for f in ./usr/include/bimesh/plugin/StagePlugin.h ./usr/include/bimesh/stage/Stage.h \
         ./usr/lib/bimesh/libbimesh.so ./usr/lib/cmake/bimesh/bimeshConfig.cmake \
         ./usr/lib/cmake/bimesh/bimeshTargets.cmake ./usr/lib/cmake/bimesh/bimeshStagePlugin.cmake; do
  contains "$devfiles" "$f" "$dev lacks $f"
done
grep -q "include/" <<<"$files" && fail "$deb holds SDK headers (they belong in bimesh-dev)"

step "dpkg -x into $work/root"
dpkg -x "$deb" "$work/root"
dpkg -x "$dev" "$work/root"
usr="$work/root/usr"
cli="$usr/bin/bimesh"

# The core library must come from the installed tree (RUNPATH $ORIGIN/../lib/bimesh).
lib=$(ldd "$cli" | awk '/libbimesh\.so/ {print $3}')
[ -n "$lib" ] && [ "$(realpath "$lib")" = "$(realpath "$usr/lib/bimesh/libbimesh.so.0")" ] \
  || fail "installed bimesh loads libbimesh from '$lib', not from the installed tree"

step "bimesh --version"
out=$("$cli" --version) || fail "bimesh --version failed"
echo "$out"
contains "$out" "bimesh $version" "bimesh --version printed '$out'"

step "bimesh plugins"
out=$("$cli" plugins 2>&1) || fail "bimesh plugins failed: $out"
echo "$out"
grep -q "^FAILED" <<<"$out" && fail "an installed plugin failed to load"
for p in "${plugin_files[@]}"; do
  grep -qE "^loaded .* $usr/lib/bimesh/plugins/$p\$" <<<"$out" || fail "plugin $p was not loaded from $usr/lib/bimesh/plugins"
done

step "bimesh stages (the same stages as the build tree)"
installed=$("$cli" stages | grep -E '^[a-z]') || fail "bimesh stages failed"
built=$("$build_cli" stages | grep -E '^[a-z]')
[ -n "$installed" ] || fail "bimesh stages lists no stage"
diff <(echo "$built") <(echo "$installed") || fail "the installed tool lists other stages than the build tree"
echo "$(wc -l <<<"$installed") stages"

step "bimesh quality on the installed example"
"$cli" quality "$usr/share/bimesh/examples/single-TT.off" >/dev/null || fail "bimesh quality on the installed example failed"

if [ "$studio" = 1 ]; then
  step "bimesh-studio --version"
  out=$(QT_QPA_PLATFORM=offscreen "$usr/bin/bimesh-studio" --version) || fail "bimesh-studio --version failed"
  echo "$out"
  contains "$out" "bimesh-studio $version" "bimesh-studio --version printed '$out'"
  lib=$(ldd "$usr/bin/bimesh-studio" | awk '/libbimesh\.so/ {print $3}')
  [ -n "$lib" ] && [ "$(realpath "$lib")" = "$(realpath "$usr/lib/bimesh/libbimesh.so.0")" ] || fail "bimesh-studio loads libbimesh from '$lib'"
  if command -v desktop-file-validate >/dev/null; then
    desktop-file-validate "$usr/share/applications/bimesh-studio.desktop" || fail "invalid .desktop file"
  fi
  if command -v xmllint >/dev/null; then
    xmllint --noout "$usr/share/mime/packages/bimesh.xml" || fail "invalid MIME XML"
  fi
fi

step "the .tar.gz holds a tree that runs too"
mkdir -p "$work/tgz"
tar -xzf "$tgz" -C "$work/tgz"
top=$(ls -d "$work"/tgz/bimesh-"$version"-*)
"$top/bin/bimesh" --version >/dev/null || fail "bin/bimesh from the .tar.gz does not run"
out=$("$top/bin/bimesh" plugins 2>&1)
for p in "${plugin_files[@]}"; do
  grep -qE "^loaded .* $top/lib/bimesh/plugins/$p\$" <<<"$out" || fail "the .tar.gz tree does not load $p: $out"
done
[ -f "$top/lib/cmake/bimesh/bimeshConfig.cmake" ] || fail "the .tar.gz lacks the SDK"
echo "ok"
