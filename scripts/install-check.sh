#!/usr/bin/env bash
# CI's package stage (.ci/run, after scripts/test.sh): the Debian package of the built tree,
# installed into the machine's /usr with apt-get and used from there as a user would, with the
# source and build trees out of reach; then removed, leaving the machine's package set as found.
#   scripts/install-check.sh [--ci]        BUILD_DIR: the built tree (default <repo>/build)
#
# Steps: `cpack -G DEB` packs the built tree (it compiles nothing: the tree is up to date);
# `apt-get install ./<deb>`; then, in a private mount namespace (`unshare --mount`) in which an
# empty tmpfs covers the source tree and the build tree, from a scratch folder, with no runsafe
# variable and a fresh HOME (the response cache starts empty): `runsafe paths`, the default check,
# `check --json`, `verify` of the trace, `bundle` and `verify` of the bundle, the man pages, and a C
# program (docs/examples/embed.c, copied beforehand) compiled against /usr/include/runsafe.h and
# linked with -lrunsafe_c. No output may name the source or build tree. Finally the package (and
# any dependency apt-get added for it) is purged and the package list compared with the one before.
# The package has no maintainer scripts: its `triggers` file activates libc-bin's ldconfig trigger
# (Debian policy 8.1.1), so the linker cache must list librunsafe_c.so.1 after the installation
# and no longer after the purge; both are checked.
#
# Installing into /usr needs root. Without root the stage says so and is skipped (exit 0) on a
# developer's machine; with --ci (what .ci/run passes: CI runs as root on a throw-away Debian 12
# machine) it is an error (exit 1). An already installed runsafe package is never replaced (exit 1).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
say() { echo "install-check: $*"; }
die() { echo "install-check: FAILED: $*" >&2; exit 1; }

# --- inside the private mount namespace: started by the outer part below, as a copy of this
# script in the scratch folder (the original is under the tmpfs from here on) ---
if [ "${1:-}" = --inside ]; then
  src="$2" build="$3" work="$4" outer_ns="$5" man_excluded="$6"
  # Only in a mount namespace of its own: the tmpfs must not cover the trees for anyone else.
  [ "$(readlink /proc/self/ns/mnt)" != "$outer_ns" ] || die "--inside runs only under unshare --mount"
  mount -t tmpfs -o size=1m,mode=0755 runsafe-hidden "$src"
  case "$build/" in "$src"/*) ;; *) mount -t tmpfs -o size=1m,mode=0755 runsafe-hidden "$build" ;; esac
  # The trees really are out of reach: the source folder is empty, the build folder empty or gone.
  if [ -n "$(ls -A "$src")" ]; then die "the source tree $src is still visible"; fi
  if [ -d "$build" ] && [ -n "$(ls -A "$build")" ]; then die "the build tree $build is still visible"; fi
  if [ -e "$src/CMakeLists.txt" ] || [ -e "$build/cli/runsafe" ]; then die "a file of the trees is still visible"; fi
  say "source tree $src and build tree $build hidden: nothing of them is visible here"
  cd "$work"
  unset RUNSAFE_PROVISIONS_DIR RUNSAFE_GROUND_DIR RUNSAFE_VEHICLES_DIR RUNSAFE_PLUGIN_PATH \
        RUNSAFE_CACHE_DIR RUNSAFE_NO_CACHE XDG_CACHE_HOME PYTHONPATH LD_LIBRARY_PATH
  export HOME="$work/home" PATH=/usr/sbin:/usr/bin:/sbin:/bin
  mkdir -p "$HOME"
  [ "$(command -v runsafe)" = /usr/bin/runsafe ] || die "runsafe on PATH is $(command -v runsafe), not /usr/bin/runsafe"
  runsafe --version
  runsafe paths > paths.txt
  grep -F /usr/share/runsafe paths.txt >/dev/null || { cat paths.txt; die "paths: the data is not under /usr/share/runsafe"; }
  # The default job (scripts/main.sh's check); 1 (fail) and 2 (not applicable) are verdicts.
  rc=0; runsafe check --ground G3 --level L1 --teq 0.8 > check.txt || rc=$?
  [ "$rc" -le 2 ] || { cat check.txt; die "runsafe check: exit $rc"; }
  grep -q '^verdict' check.txt || { cat check.txt; die "runsafe check: no verdict line"; }
  grep '^verdict' check.txt | cut -c1-100
  rc=0; runsafe check --ground G3 --level L1 --teq 0.8 --json trace.json -q || rc=$?
  if [ "$rc" -gt 2 ] || [ ! -s trace.json ]; then die "runsafe check --json trace.json: exit $rc"; fi
  runsafe verify trace.json > verify.txt || { cat verify.txt; die "runsafe verify trace.json did not reproduce"; }
  grep -q '^reproduced' verify.txt || { cat verify.txt; die "verify: no 'reproduced' line"; }
  head -1 verify.txt
  runsafe bundle trace.json --out check.rsb > bundle.txt || { cat bundle.txt; die "runsafe bundle"; }
  runsafe verify check.rsb > verify-bundle.txt || { cat verify-bundle.txt; die "runsafe verify check.rsb"; }
  grep -q '^verified' verify-bundle.txt || { cat verify-bundle.txt; die "verify check.rsb: no 'verified' line"; }
  tail -1 verify-bundle.txt
  runsafe plugins > plugins.txt
  grep -F /usr/lib/runsafe/plugins plugins.txt >/dev/null || { cat plugins.txt; die "plugins: not from /usr/lib/runsafe/plugins"; }
  # A man page for the program and for each of its subcommands (as listed by its own --help).
  # A machine whose dpkg leaves out /usr/share/man (path-exclude, as in Debian's slim images)
  # installs none: the pages are then looked for in the package itself (deb-contents.txt).
  pages=0
  for cmd in "" $(runsafe --help | sed -n '/^Subcommands:/,$p' | awk 'NR > 1 && NF { print $1 }'); do
    page="/usr/share/man/man1/runsafe${cmd:+-$cmd}.1.gz"
    if [ "$man_excluded" = 1 ]; then
      grep -qxF "$page" deb-contents.txt || die "man page missing from the package: $page"
    else
      gzip -t "$page" 2>/dev/null || die "man page missing or not gzip: $page"
    fi
    pages=$((pages + 1))
  done
  if [ "$man_excluded" = 1 ]; then
    say "$pages man pages in the package (this machine's dpkg does not install /usr/share/man)"
  else
    if command -v man >/dev/null; then
      man -P cat runsafe-check > man-check.out 2>/dev/null || die "man runsafe-check failed"
      grep -q -- '--teq' man-check.out || die "man runsafe-check does not show --teq"
    fi
    say "$pages man pages installed"
  fi
  # The C library and its header as installed: the documentation's example, compiled as C99.
  "${CC:-cc}" -std=c99 -Wall -Wextra -Werror -o embed embed.c -lrunsafe_c || die "embed.c does not build against /usr"
  # (/lib is /usr/lib on a merged-/usr system: the resolved paths are compared)
  lib="$(ldd ./embed | awk '$1 ~ /^librunsafe_c[.]so/ { print $3 }')"
  if [ -z "$lib" ] || [ "$(realpath "$lib")" != "$(realpath /usr/lib/librunsafe_c.so.1)" ]; then
    ldd ./embed; die "embed is not linked with the installed /usr/lib/librunsafe_c.so.1"
  fi
  rc=0; ./embed > embed.txt || rc=$?
  [ "$rc" -le 1 ] || { cat embed.txt; die "embed: exit $rc (0 pass or 1 fail expected)"; }
  grep '^verdict' embed.txt
  for f in *.txt trace.json; do
    if grep -F -e "$src" -e "$build" "$f"; then die "$f names the source or build tree (above)"; fi
  done
  exit 0
fi

# --- outside: pack, install, run the part above in its namespace, remove ---
ci=0
[ "${1:-}" = --ci ] && ci=1
build="$(cd "${BUILD_DIR:-$here/build}" && pwd)"
if [ "$(id -u)" -ne 0 ]; then
  if [ "$ci" = 1 ]; then die "needs root (apt-get installs the package into /usr); CI runs as root"; fi
  say "skipped: needs root (apt-get installs the package into /usr); run it as root on a throw-away machine"
  exit 0
fi
for tool in cpack dpkg-deb dpkg-query apt-get unshare mount ldconfig "${CC:-cc}"; do
  command -v "$tool" >/dev/null || die "$tool is missing"
done
[ -x "$build/cli/runsafe" ] || die "$build is not a built tree (run scripts/test.sh or scripts/build.sh first)"
# dpkg's state of the package runsafe: empty or not-installed when dpkg does not have it.
pkg_state() { dpkg-query -W -f '${db:Status-Status}' runsafe 2>/dev/null || true; }
case "$(pkg_state)" in ""|not-installed) ;; *) die "a runsafe package is known to dpkg ($(pkg_state)): not replacing it" ;; esac
[ ! -e /usr/bin/runsafe ] || die "/usr/bin/runsafe exists (not from a package): not overwriting it"

# The linker cache (what libc-bin's ldconfig trigger refreshes) lists librunsafe_c.so.1 or not.
in_ld_cache() { ldconfig -p | grep -F 'librunsafe_c.so.1 ' >/dev/null; }
! in_ld_cache || die "the linker cache lists a librunsafe_c.so.1 before the installation (ldconfig -p)"

tmp="$(mktemp -d /tmp/runsafe-install.XXXXXX)"
case "$tmp/" in "$here"/*|"$build"/*) die "the scratch folder $tmp is inside the trees" ;; esac
t0=$SECONDS
dpkg-query -W -f '${binary:Package}\n' | sort > "$tmp/packages-before.txt"
(cd "$build" && cpack -G DEB -B "$tmp/cpack" >"$tmp/cpack.log" 2>&1) || { cat "$tmp/cpack.log"; die "cpack -G DEB"; }
debs=("$tmp"/cpack/runsafe_*.deb)
deb="${debs[0]}"
[ -f "$deb" ] || { cat "$tmp/cpack.log"; die "cpack made no runsafe_*.deb"; }
say "packed $(basename "$deb") ($(du -k "$deb" | cut -f1) KiB) in $((SECONDS - t0)) s"

restore() {
  local rc=$? t3=$SECONDS
  set +e
  if [ -n "$(pkg_state)" ] && [ "$(pkg_state)" != not-installed ]; then
    DEBIAN_FRONTEND=noninteractive apt-get purge -y -qq runsafe >"$tmp/apt-remove.log" 2>&1 || dpkg --purge runsafe
  fi
  # Whatever apt-get added with the package goes too (none when the build's packages are present).
  dpkg-query -W -f '${binary:Package}\n' | sort > "$tmp/packages-after.txt"
  added=$(comm -13 "$tmp/packages-before.txt" "$tmp/packages-after.txt")
  if [ -n "$added" ]; then
    # shellcheck disable=SC2086
    DEBIAN_FRONTEND=noninteractive apt-get purge -y -qq $added >>"$tmp/apt-remove.log" 2>&1
    dpkg-query -W -f '${binary:Package}\n' | sort > "$tmp/packages-after.txt"
  fi
  if in_ld_cache; then
    echo "install-check: the linker cache still lists librunsafe_c.so.1 after the purge: the ldconfig trigger did not run" >&2
    rc=1
  fi
  if ! cmp -s "$tmp/packages-before.txt" "$tmp/packages-after.txt" || [ -e /usr/bin/runsafe ]; then
    echo "install-check: the machine's package set is not as found:" >&2
    diff "$tmp/packages-before.txt" "$tmp/packages-after.txt" >&2
    rc=1
  else
    say "removed in $((SECONDS - t3)) s: the package list is as before${added:+ (also removed what it pulled in: $added)}; total $((SECONDS - t0)) s"
  fi
  if [ $rc -eq 0 ]; then rm -rf "$tmp"; else echo "install-check: scratch kept: $tmp" >&2; fi
  exit $rc
}
trap restore EXIT
t1=$SECONDS
DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$deb" >"$tmp/apt-install.log" 2>&1 \
  || { cat "$tmp/apt-install.log"; die "apt-get install $deb"; }
[ "$(pkg_state)" = installed ] || die "dpkg does not list runsafe as installed ($(pkg_state))"
say "installed with apt-get in $((SECONDS - t1)) s: $(dpkg-query -W -f '${Package} ${Version} (${Installed-Size} KiB)' runsafe)"
in_ld_cache || die "the linker cache does not list librunsafe_c.so.1 after the installation: dpkg's ldconfig trigger did not run"
say "linker cache: $(ldconfig -p | grep -F 'librunsafe_c.so.1 ' | sed 's/^[[:space:]]*//') (dpkg's ldconfig trigger; the package has no maintainer scripts)"

mkdir -p "$tmp/work"
cp "$here/docs/examples/embed.c" "$tmp/work/"
dpkg-deb --contents "$deb" | awk '{ print $6 }' | sed 's#^\./#/#' > "$tmp/work/deb-contents.txt"
man_excluded=0
if grep -qs '^ *path-exclude.*/usr/share/man' /etc/dpkg/dpkg.cfg /etc/dpkg/dpkg.cfg.d/*; then man_excluded=1; fi
cp "${BASH_SOURCE[0]}" "$tmp/install-check.sh"
t2=$SECONDS
unshare --mount --propagation private bash "$tmp/install-check.sh" --inside "$here" "$build" "$tmp/work" \
  "$(readlink /proc/self/ns/mnt)" "$man_excluded" \
  || die "the installed package (above)"
say "ran from /usr with the trees hidden in $((SECONDS - t2)) s"
