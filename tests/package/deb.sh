#!/usr/bin/env bash
# CTest "package.deb": the Debian package of this build tree, made by `cpack -G DEB` (nothing is
# compiled: cpack installs the built tree into its staging folder), checked for its contents and
# control members, and left in <out dir> for "package.dpkg" (tests/package/dpkg.sh), which
# installs it with the real dpkg into a scratch root and runs it there with the trees hidden.
#
# Neither test installs into the machine's /usr: ctest runs as any user, runs tests in parallel (a
# package installed in /usr would be visible to every other test and to other build trees'
# binaries meanwhile: their rule-5 fallback is the install prefix), and a test that fails half-way
# must not leave the machine changed. `apt-get --simulate install ./<deb>` checks that apt would
# accept the package and its dependencies here. The real installation into /usr, with the source
# and build trees hidden, is CI's own stage after ctest: scripts/install-check.sh (as root, on a
# throw-away machine). The scratch folder is a fresh one outside the source and build trees
# (removed after a pass, kept and named after a failure).
#   deb.sh <build dir> <source dir> <out dir>
set -euo pipefail
build="$1" src="$2" out="$3"
skip() { echo "skipped: $*"; exit 77; }
command -v dpkg-deb >/dev/null || skip "dpkg-deb is missing (not a Debian system)"
command -v cpack >/dev/null || skip "cpack is missing"
tmp="$(mktemp -d "${TMPDIR:-/tmp}/runsafe-deb.XXXXXX")"
trap 'rc=$?; if [ $rc -eq 0 ]; then rm -rf "$tmp"; else echo "scratch kept: $tmp"; fi' EXIT
# No package of an earlier run is left for package.dpkg: only one made and checked now.
mkdir -p "$out"
rm -f "$out"/runsafe_*.deb
# cpack's own packaging folder (it writes _CPack_Packages under -B), not the build tree's.
(cd "$build" && cpack -G DEB -B "$tmp/cpack" >"$tmp/cpack.log" 2>&1) || { cat "$tmp/cpack.log"; exit 1; }
debs=("$tmp"/cpack/runsafe_*.deb)
deb="${debs[0]}"
[ -f "$deb" ] || { cat "$tmp/cpack.log"; echo "cpack made no runsafe_*.deb"; exit 1; }
echo "package: $(basename "$deb") ($(du -k "$deb" | cut -f1) KiB)"
dpkg-deb --field "$deb" Package Version Architecture Depends
dpkg-deb --contents "$deb" | awk '{print $6}' | sed 's#^\./#/#' > "$tmp/contents.txt"
# What the package must hold: the CLI, every shipped plugin, the data with the records' licences,
# the C and C++ libraries with their headers and CMake package, the man pages.
need=(/usr/bin/runsafe /usr/lib/librunsafe_c.so /usr/include/runsafe.h /usr/include/runsafe/engine.hpp
      /usr/lib/cmake/runsafe/runsafeConfig.cmake /usr/share/man/man1/runsafe.1.gz
      /usr/share/man/man1/runsafe-check.1.gz /usr/share/man/man1/runsafe-verify.1.gz
      /usr/share/runsafe/provisions/defaults.yaml /usr/share/runsafe/ground_classes/G3.yaml
      /usr/share/runsafe/motion_sets/paper11.yaml /usr/share/runsafe/data/records/LICENSES/
      /usr/share/runsafe/LICENSE /usr/share/runsafe/NOTICE)
for p in "$build"/lib/runsafe/plugins/*.so; do need+=("/usr/lib/runsafe/plugins/$(basename "$p")"); done
for v in "$src"/vehicles/*.yaml; do need+=("/usr/share/runsafe/vehicles/$(basename "$v")"); done
for f in "${need[@]}"; do
  grep -qxF "$f" "$tmp/contents.txt" || { echo "missing from the package: $f"; exit 1; }
done
# Nothing of the tests (broken test plugins) and no Python package (pip installs it: pyproject.toml).
if grep -E 'test-plugins|runsafe_test_|dist-packages' "$tmp/contents.txt"; then
  echo "the package holds test or Python files (above)"; exit 1
fi
if command -v apt-get >/dev/null; then
  apt-get --simulate install "$deb" >"$tmp/apt.log" 2>&1 || { cat "$tmp/apt.log"; echo "apt-get would not install the package"; exit 1; }
fi
# The control members: no maintainer script, the linker cache left to dpkg's ldconfig trigger
# (Debian policy 8.1.1; cmake/deb-ldconfig-trigger.cmake).
dpkg-deb --ctrl-tarfile "$deb" | tar -t | sed 's#^\./##' | grep . | sort > "$tmp/control-members.txt"
printf '%s\n' control md5sums triggers > "$tmp/control-expected.txt"
if ! cmp -s "$tmp/control-members.txt" "$tmp/control-expected.txt"; then
  diff "$tmp/control-expected.txt" "$tmp/control-members.txt" || true
  echo "control members are not control, md5sums and triggers alone (above: expected, found)"; exit 1
fi
dpkg-deb --info "$deb" triggers | grep -v '^ *#' | grep -x 'activate-noawait ldconfig' >/dev/null \
  || { dpkg-deb --info "$deb" triggers; echo "triggers: no 'activate-noawait ldconfig'"; exit 1; }
echo "control: control, md5sums, triggers (activate-noawait ldconfig); no maintainer script"
cp "$deb" "$out/"
