#!/usr/bin/env bash
# CTest "package.dpkg": the Debian package that "package.deb" made (its fixture), installed with
# the real dpkg into a scratch root with a dpkg database of its own, used from there with the
# source and build trees out of reach, then removed with dpkg, leaving nothing behind.
#
# dpkg runs with --root=<scratch>/root --admindir=<scratch>/root/var/lib/dpkg and --log in the
# scratch folder: dpkg never reads or writes the machine's dpkg database, log or /usr (the script
# reads that database only through dpkg-query, for the seed below). This works as
# any user (--force-not-root) because the package has no maintainer scripts: the linker cache is
# left to dpkg's ldconfig trigger (cmake/deb-ldconfig-trigger.cmake), for which the scratch
# database has no interested package (libc-bin is not in it), so nothing runs. The database is
# seeded with this machine's own records of the packages the .deb depends on (read with
# dpkg-query, an empty file list each): dpkg then checks the package's Depends, versions included,
# against what is really installed here — the libraries the installed binary loads.
#
# The trees are hidden in a private mount namespace (as root: unshare --mount; otherwise a user
# namespace: unshare --user --map-root-user --mount) by an empty tmpfs over each; no mount
# namespace possible: a real skip. The data are found relative to the installed binary
# (runsafe/paths.hpp, rule 4: <root>/usr/bin/../share/runsafe), not through a compiled-in /usr.
# The scratch folder is removed after a pass, kept and named after a failure.
#   dpkg.sh <build dir> <source dir> <folder holding package.deb's runsafe_*.deb>
set -euo pipefail
skip() { echo "skipped: $*"; exit 77; }
fail() { echo "package.dpkg: FAILED: $*"; exit 1; }

# --- inside the private mount namespace (a copy of this script in the scratch folder) ---
if [ "${1:-}" = --inside ]; then
  src="$2" build="$3" tmp="$4" outer_ns="$5"
  [ "$(readlink /proc/self/ns/mnt)" != "$outer_ns" ] || fail "--inside runs only in a mount namespace of its own"
  mount -t tmpfs -o size=1m,mode=0755 runsafe-hidden "$src"
  case "$build/" in "$src"/*) ;; *) mount -t tmpfs -o size=1m,mode=0755 runsafe-hidden "$build" ;; esac
  if [ -n "$(ls -A "$src")" ]; then fail "the source tree $src is still visible"; fi
  if [ -d "$build" ] && [ -n "$(ls -A "$build")" ]; then fail "the build tree $build is still visible"; fi
  echo "source tree and build tree hidden"
  root="$tmp/root" admin="$tmp/root/var/lib/dpkg"
  dpkg_() { dpkg --root="$root" --admindir="$admin" --log="$tmp/dpkg.log" --force-not-root "$@"; }
  state() { dpkg-query --admindir="$admin" -W -f '${db:Status-Status}' runsafe 2>/dev/null || true; }
  dpkg_ --install "$tmp"/runsafe_*.deb > "$tmp/install.log" 2>&1 || { cat "$tmp/install.log"; fail "dpkg --install"; }
  [ "$(state)" = installed ] || { cat "$tmp/install.log"; fail "dpkg does not list runsafe as installed ($(state))"; }
  echo "installed: $(dpkg-query --admindir="$admin" -W -f '${Package} ${Version} (${Installed-Size} KiB)' runsafe)"
  # Every path dpkg recorded is there.
  dpkg-query --admindir="$admin" -L runsafe > "$tmp/files.txt"
  while read -r f; do [ -e "$root$f" ] || fail "dpkg lists $f, not in the scratch root"; done < "$tmp/files.txt"

  # The installed CLI, from a folder of its own, no runsafe variable, a fresh HOME (empty cache).
  mkdir -p "$tmp/run/home"
  (
    cd "$tmp/run"
    unset RUNSAFE_PROVISIONS_DIR RUNSAFE_GROUND_DIR RUNSAFE_VEHICLES_DIR RUNSAFE_PLUGIN_PATH \
          RUNSAFE_CACHE_DIR RUNSAFE_NO_CACHE XDG_CACHE_HOME LD_LIBRARY_PATH
    export HOME="$tmp/run/home"
    exe="$root/usr/bin/runsafe"
    "$exe" paths > paths.txt
    grep -F "$root/usr/share/runsafe" paths.txt >/dev/null || { cat paths.txt; fail "paths: the data is not under $root/usr/share/runsafe"; }
    # 1 (fail) and 2 (not applicable) are verdicts too.
    rc=0; "$exe" check --ground G3 --level L1 --teq 0.8 --json trace.json > check.txt || rc=$?
    [ "$rc" -le 2 ] || { cat check.txt; fail "runsafe check: exit $rc"; }
    grep '^verdict' check.txt | cut -c1-100 || { cat check.txt; fail "runsafe check: no verdict line"; }
    "$exe" verify trace.json > verify.txt || { cat verify.txt; fail "runsafe verify did not reproduce the trace"; }
    grep -q '^reproduced' verify.txt || { cat verify.txt; fail "verify: no 'reproduced' line"; }
    head -1 verify.txt
    "$exe" bundle trace.json --out check.rsb > bundle.txt || { cat bundle.txt; fail "runsafe bundle"; }
    "$exe" verify check.rsb > verify-bundle.txt || { cat verify-bundle.txt; fail "runsafe verify check.rsb"; }
    grep -q '^verified' verify-bundle.txt || { cat verify-bundle.txt; fail "verify check.rsb: no 'verified' line"; }
    tail -1 verify-bundle.txt
    "$exe" plugins > plugins.txt
    grep -F "$root/usr/lib/runsafe/plugins" plugins.txt >/dev/null || { cat plugins.txt; fail "plugins: not from $root/usr/lib/runsafe/plugins"; }
    for f in *.txt trace.json; do
      if grep -F -e "$src" -e "$build" "$f"; then fail "$f names the source or build tree (above)"; fi
    done
  ) || exit 1

  dpkg_ --remove runsafe > "$tmp/remove.log" 2>&1 || { cat "$tmp/remove.log"; fail "dpkg --remove"; }
  case "$(state)" in ""|not-installed) ;; *) fail "after dpkg --remove runsafe is $(state)" ;; esac
  # Nothing is left: no file outside the database's own folder, no runsafe entry in it.
  left="$(find "$root" -mindepth 1 -not -path "$root/var" -not -path "$root/var/lib" -not -path "$admin" -not -path "$admin/*")"
  [ -z "$left" ] || { echo "$left"; fail "left in the scratch root after dpkg --remove (above)"; }
  kept="$(find "$admin/info" -name 'runsafe[.:]*')"
  [ -z "$kept" ] || { echo "$kept"; fail "dpkg's scratch database keeps runsafe's files (above)"; }
  echo "removed with dpkg: nothing left in the scratch root"
  exit 0
fi

# --- outside: the scratch folder, the seeded database, the namespace ---
build="$(cd "$1" && pwd)" src="$(cd "$2" && pwd)" debdir="$3"
command -v dpkg >/dev/null && command -v dpkg-query >/dev/null || skip "dpkg is missing (not a Debian system)"
debs=("$debdir"/runsafe_*.deb)
[ -f "${debs[0]}" ] || skip "no package in $debdir (package.deb made none: it was skipped or failed)"
if [ "$(id -u)" -eq 0 ]; then ns=(unshare --mount --propagation private); else ns=(unshare --user --map-root-user --mount --propagation private); fi
"${ns[@]}" true 2>/dev/null || skip "no private mount namespace here (${ns[*]}): the trees could not be hidden"

tmp="$(mktemp -d "${TMPDIR:-/tmp}/runsafe-dpkg.XXXXXX")"
tmp="$(cd "$tmp" && pwd -P)"
case "$tmp/" in "$src"/*|"$build"/*) fail "the scratch folder $tmp is inside the trees" ;; esac
trap 'rc=$?; if [ $rc -eq 0 ]; then rm -rf "$tmp"; else echo "scratch kept: $tmp"; fi' EXIT
cp "${debs[0]}" "$tmp/"
admin="$tmp/root/var/lib/dpkg"
mkdir -p "$admin/info" "$admin/updates" "$admin/triggers"
: > "$admin/status"
# The machine's records of the Depends (of each alternative, the first installed one).
IFS=',' read -r -a groups <<< "$(dpkg-deb --field "${debs[0]}" Depends)"
for group in "${groups[@]}"; do
  found=""
  IFS='|' read -r -a alts <<< "$group"
  for alt in "${alts[@]}"; do
    name="$(echo "$alt" | sed 's/([^)]*)//; s/[[:space:]]//g; s/:any$//')"
    if [ "$(dpkg-query -W -f '${db:Status-Status}' "$name" 2>/dev/null || true)" = installed ]; then
      dpkg-query --status "$name" >> "$admin/status"
      echo >> "$admin/status"
      : > "$admin/info/$(dpkg-query -W -f '${binary:Package}' "$name").list"
      found="$name"; break
    fi
  done
  [ -n "$found" ] || fail "dependency '$group' is not installed on this machine: the package could not run here"
done
echo "scratch database: $(grep -c '^Package:' "$admin/status") packages of this machine (the Depends)"
cp "${BASH_SOURCE[0]}" "$tmp/dpkg.sh"
"${ns[@]}" bash "$tmp/dpkg.sh" --inside "$src" "$build" "$tmp" "$(readlink /proc/self/ns/mnt)"
