#!/usr/bin/env bash
# Builds gaitopt's Debian packages from a build folder and checks each with lintian:
#   gaitopt, libgaitopt-dev, python3-gaitopt and gaitopt-doc (cmake/packaging.cmake splits them).
# The HTML site is built first when BUILD/docs/html is missing (scripts/docs.sh), so gaitopt-doc
# is never empty. lintian must report no error and no warning (what remains is fixed or
# overridden with its reason); its informational tags are printed, not fatal. Checks too that no
# shipped file names the build machine's source or build folder.
#
#   scripts/package.sh [BUILD_DIR [OUT_DIR]]     (defaults: build, BUILD_DIR/packages)
#
# Needs cpack (cmake), dpkg-dev (dpkg-shlibdeps) and lintian: scripts/setup.sh --tests installs them.
set -euo pipefail
cd "$(dirname "$0")/.."
source_dir="$PWD"
build="$(realpath "${1:-build}")"
out="${2:-$build/packages}"
case "$out" in /*) ;; *) out="$PWD/$out" ;; esac
fail() { echo "package: FAIL: $*" >&2; exit 1; }
command -v lintian >/dev/null || fail "lintian not found (apt-get install lintian, or scripts/setup.sh --tests)"
[ -f "$build/CPackConfig.cmake" ] || fail "$build holds no CPackConfig.cmake: configure and build first"
[ -d "$build/docs/html" ] || scripts/docs.sh "$build/docs" >/dev/null
version="$(sed -n 's/^project(gaitopt VERSION \([0-9.]*\).*/\1/p' CMakeLists.txt)"

rm -rf "$out"
mkdir -p "$out"
(cd "$out" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$out" >/dev/null)
rm -rf "$out/_CPack_Packages"
packages=(gaitopt libgaitopt-dev python3-gaitopt gaitopt-doc)
debs=()
for p in "${packages[@]}"; do
  deb="$(ls "$out/${p}_${version}_"*.deb 2>/dev/null | head -1)"
  [ -f "$deb" ] || fail "cpack wrote no ${p}_${version}_*.deb"
  [ "$(dpkg-deb -c "$deb" | grep -vc '/$')" -gt 3 ] || fail "$p holds no files beyond its doc folder"
  debs+=("$deb")
done

# No file of a package names the folders it was built from.
root="$(mktemp -d)"
trap 'rm -rf "$root"' EXIT
for deb in "${debs[@]}"; do dpkg-deb -x "$deb" "$root"; done
found="$( (grep -rlF -e "$source_dir" -e "$build" "$root" || true) | sed "s|^$root||")"
[ -z "$found" ] || fail "shipped files name the build machine's folders ($source_dir, $build): $found"

# Every tag above the informational level is a failure.
report="$out/lintian.txt"
lintian --display-info --tag-display-limit 0 "${debs[@]}" >"$report" 2>&1 || true
errors=$(grep -c '^E: ' "$report" || true)
warnings=$(grep -c '^W: ' "$report" || true)
infos=$(grep -c '^I: ' "$report" || true)
for deb in "${debs[@]}"; do
  printf 'package: %-44s %6d kB, %4d files\n' "$(basename "$deb")" "$(( $(stat -c %s "$deb") / 1024 ))" \
    "$(dpkg-deb -c "$deb" | grep -vc '/$')"
done
echo "package: lintian: $errors errors, $warnings warnings, $infos informational tags ($report)"
if ((errors + warnings)); then
  grep -E '^(E|W): ' "$report" >&2
  fail "lintian reports errors or warnings"
fi
