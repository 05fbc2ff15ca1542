#!/usr/bin/env bash
# gaitopt works outside its clone: installs the build into a prefix (cmake --install) and builds
# the Debian package (cpack -G DEB, extracted with dpkg-deb -x), then, for each of the two trees,
# hides the source and build folders (a private mount namespace with an empty tmpfs over each)
# and runs there, from the installed files alone: --version, a small compare, plot, replay
# --manual --html, report, view, a video, calibrate on the shipped paper targets and the Python
# module, and a shipped preset (--config robust-gait, gaitopt.presets()). Checks the package's
# packages (scripts/package.sh: the four of them, each checked by lintian), their metadata (name,
# version, a runtime that depends on no -dev package) and contents (man pages, the HTML site, a
# copyright file in each).
#
#   tests/package/installed_test.sh SOURCE_DIR BUILD_DIR [--no-video]
set -euo pipefail
source_dir="$(realpath "${1:?usage: installed_test.sh SOURCE_DIR BUILD_DIR}")"
build_dir="$(realpath "${2:?usage: installed_test.sh SOURCE_DIR BUILD_DIR}")"
video=1
[ "${3:-}" = "--no-video" ] && video=0
version="$(sed -n 's/^project(gaitopt VERSION \([0-9.]*\).*/\1/p' "$source_dir/CMakeLists.txt")"
work="$(mktemp -d /tmp/gaitopt-package.XXXXXX)"
trap 'rm -rf "$work"' EXIT
fail() { echo "installed_test: FAIL: $*" >&2; exit 1; }
unshare -m true 2>/dev/null || fail "unshare -m is not permitted here (needs root): cannot hide the source tree"

echo "installed_test: cmake --install into $work/prefix" >&2
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
echo "installed_test: scripts/package.sh (cpack, lintian)" >&2
"$source_dir/scripts/package.sh" "$build_dir" "$work/deb" >&2 || fail "scripts/package.sh failed"
deb="$(ls "$work"/deb/gaitopt_"$version"_*.deb 2>/dev/null | head -1)"
[ -f "$deb" ] || fail "no gaitopt_${version}_*.deb"
info="$(dpkg-deb -f "$deb" Package Version Depends Recommends)"
grep -q "^Package: gaitopt$" <<<"$info" || fail "package name: $info"
grep -q "^Version: $version$" <<<"$info" || fail "package version: $info"
for dep in libjs-three libjs-chart.js libode; do
  grep -q "^Depends:.*$dep" <<<"$info" || fail "Depends lacks $dep: $info"
done
# The light runtime: plotting and videos are recommended, no -dev package or compiler is needed.
grep -q "^Recommends:.*python3-matplotlib" <<<"$info" || fail "Recommends lacks python3-matplotlib: $info"
heavy="$(sed -n 's/^Depends: //p' <<<"$info" | tr ',|' '\n\n' | sed 's/^ *//; s/ .*//' |
         grep -E '^(python3-matplotlib|g\+\+(-[0-9]+)?|gcc(-[0-9]+)?|.*-dev)$' || true)"
[ -z "$heavy" ] || fail "the runtime depends on more than it runs: $heavy"
dev="$(dpkg-deb -f "$work"/deb/libgaitopt-dev_"$version"_*.deb Depends)"
for dep in "gaitopt (= $version)" pkg-config libode-dev libpagmo-dev libceres-dev; do
  grep -qF "$dep" <<<"$dev" || fail "libgaitopt-dev's Depends lacks $dep: $dev"
done
for d in "$work"/deb/*.deb; do dpkg-deb -x "$d" "$work/root"; done
for f in usr/bin/gaitopt usr/share/gaitopt/data/viewer/walk.html usr/share/gaitopt/data/report/report.js \
         usr/share/gaitopt/data/report/suite.js usr/share/gaitopt/scripts/plot.py \
         usr/share/gaitopt/data/paper_targets.json usr/share/doc/gaitopt/commands.txt \
         usr/share/man/man1/gaitopt.1.gz usr/share/man/man1/gaitopt-compare.1.gz \
         usr/share/doc/gaitopt/html/index.html usr/share/doc/gaitopt/copyright \
         usr/share/doc/libgaitopt-dev/copyright usr/share/doc/python3-gaitopt/changelog.gz \
         usr/lib/cmake/gaitopt/gaitoptConfig.cmake usr/include/gaitopt/experiments/campaign.hpp; do
  [ -e "$work/root/$f" ] || fail "the packages lack /$f"
done
ls "$work"/root/usr/lib/python3/dist-packages/gaitopt*.so >/dev/null 2>&1 ||
  fail "the packages lack the Python module in /usr/lib/python3/dist-packages"
MANPATH="$work/root/usr/share/man" man -P cat gaitopt-compare 2>/dev/null | grep -q "gaitopt compare" ||
  fail "man gaitopt-compare does not render from the package"

# One tree's checks, run with the source and build folders hidden.
cat > "$work/checks.sh" <<'CHECKS'
set -euo pipefail
root="$1"; video="$2"; version="$3"
g="$root/bin/gaitopt"
fast=(--set sim.step_time=0.1 --set sim.settle_time=0.1)
cd "$(mktemp -d "$TMPDIR/run.XXXXXX")"
"$g" --version | grep -q "^gaitopt $version " || { echo "version: $("$g" --version)"; exit 1; }
"$g" compare --quiet --optimizers cmaes,random --budget 12 --seeds 2 "${fast[@]}" --out c
test -f c/summary.csv
"$g" plot c >/dev/null
test -s c/convergence.png
"$g" replay --manual --every 10 "${fast[@]}" --out r --html r.html >/dev/null
grep -q "THREE" r.html
"$g" report c --out rep >/dev/null
grep -q "Chart.js v3" rep/index.html
grep -q "gaitopt-report-data" rep/index.html
"$g" view r --html v.html >/dev/null
test -s v.html
if [ "$video" = 1 ]; then
  "$g" view r --gif v.gif --fps 5 >/dev/null
  test -s v.gif
fi
"$g" calibrate --quiet --targets "$root/share/gaitopt/data/paper_targets.json" \
  --fit sim.friction:0.4:0.6 --budget 3 --out cal
test -s cal/fit.csv
"$g" evaluate --manual --json --config robust-gait | grep -q '"feasible_share"'
PYTHONPATH="$root/lib/python3/dist-packages" /usr/bin/python3 -c "
import gaitopt
assert gaitopt.__version__ == '$version', gaitopt.__version__
assert 'robust-gait' in gaitopt.presets(), gaitopt.presets()
p = gaitopt.GaitProblem()
print(round(p.evaluate(p.manual_genome)['fitness'], 6))" | grep -q '^0.2$'
echo "ok $root"
CHECKS
hide() {
  # A private mount namespace: the source and build folders read as empty there.
  unshare -m bash -c "mount -t tmpfs none '$source_dir' && { [ '$build_dir' = '$source_dir'/build ] || mount -t tmpfs none '$build_dir'; } && TMPDIR='$work' bash '$work/checks.sh' '$1' '$video' '$version'"
}
for tree in "$work/prefix" "$work/root/usr"; do
  echo "installed_test: running from $tree with $source_dir hidden" >&2
  hide "$tree" || fail "a command failed when run from $tree"
done
echo "installed_test: both trees work without the source tree (package $(basename "$deb"))" >&2
