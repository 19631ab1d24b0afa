#!/usr/bin/env bash
# Measures the README's main job as a new user meets it: a fresh clone, no compiler cache, then
# `./scripts/main.sh` (the packages it needs, configure, build of the tools, the default check).
# Prints the machine, its load before and after, each progress line of the job with the seconds
# since the clone started, the time of each phase, the CPU time, and the wall time clone → verdict
# (docs/packaging.md, "Measuring clone → verdict").
#   scripts/time-main.sh [SOURCE]                  on this machine, as it is (its packages included)
#   scripts/time-main.sh --fresh-root DIR [SOURCE] on a fresh Debian 12 system: see below
# SOURCE: the git repository to clone (default: this repository's folder; its committed HEAD).
# The clone goes to a fresh temporary folder, which is removed afterwards (kept after a failure).
#
# --fresh-root DIR (as root): DIR is a minimal Debian 12 root, the "fresh machine"; it is made
# with `debootstrap --variant=minbase bookworm DIR <this machine's Debian mirror>` when it does not
# exist yet (that is not part of the figure). It is never changed: each run works on a throw-away
# overlay of it (overlayfs, in a private mount and PID namespace), in which a new user's first
# step, `apt-get update && apt-get install -y git`, is timed apart (it comes before the clone),
# and then this script runs chrooted there on a git bundle of SOURCE's HEAD: the figure then
# includes main.sh's `apt-get update` and installation of every package the job needs.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
load() { cut -d' ' -f1-3 /proc/loadavg; }
machine() { echo "machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores, $(uname -r)"; }

if [ "${1:-}" = --fresh-root ]; then
  [ $# -ge 2 ] || { echo "usage: time-main.sh --fresh-root DIR [SOURCE]" >&2; exit 2; }
  root="$(realpath -m "$2")"
  source="$(realpath "${3:-$here}")"
  [ "$(id -u)" -eq 0 ] || { echo "time-main: --fresh-root needs root (debootstrap, mount, chroot)" >&2; exit 1; }
  case "$root/" in "$here"/*) echo "time-main: DIR must lie outside the repository" >&2; exit 2 ;; esac
  if [ ! -e "$root/etc/debian_version" ]; then
    command -v debootstrap >/dev/null || { echo "time-main: needs debootstrap (apt-get install debootstrap)" >&2; exit 1; }
    # This machine's Debian mirror (deb822 or one-line sources), else Debian's own.
    mirror="$(sed -n 's/^URIs: *\([^ ]*\/debian\)$/\1/p' /etc/apt/sources.list.d/*.sources 2>/dev/null | head -1)"
    [ -n "$mirror" ] || mirror="$(awk '$1 == "deb" && $2 ~ /\/debian\/?$/ { print $2; exit }' /etc/apt/sources.list 2>/dev/null)"
    mirror="${mirror:-http://deb.debian.org/debian}"
    echo "time-main: making the fresh Debian 12 root $root from $mirror (debootstrap minbase; not part of the figure)"
    t0=$SECONDS
    debootstrap --variant=minbase bookworm "$root" "$mirror" > "$root.debootstrap.log" 2>&1 \
      || { echo "time-main: debootstrap failed: $root.debootstrap.log" >&2; exit 1; }
    # A Debian 12 system's sources: the release, its updates and the security archive.
    rm -f "$root/etc/apt/sources.list"
    printf 'Types: deb\nURIs: %s\nSuites: bookworm bookworm-updates\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n\nTypes: deb\nURIs: %s-security\nSuites: bookworm-security\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' \
      "$mirror" "$mirror" > "$root/etc/apt/sources.list.d/debian.sources"
    rm -rf "$root"/var/cache/apt/archives/*.deb "$root"/var/lib/apt/lists/*_Packages*
    echo "time-main: fresh root made in $((SECONDS - t0)) s"
  fi
  # Fresh means: nothing of the build is installed there (the overlay below keeps it so).
  for p in git g++ cmake libboost-dev; do
    if chroot "$root" dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      echo "time-main: $root is not fresh: $p is installed there" >&2; exit 1
    fi
  done
  scratch="$(mktemp -d "${TMPDIR:-/var/tmp}/runsafe-fresh-run.XXXXXX")"
  trap 'rm -rf "$scratch"' EXIT
  mkdir -p "$scratch/upper/opt/runsafe-time" "$scratch/work" "$scratch/root"
  chmod 755 "$scratch/upper" "$scratch/upper/opt"
  # What is measured: SOURCE's committed HEAD (and its branch), as a git bundle to clone from.
  git -C "$source" bundle create -q "$scratch/upper/opt/runsafe-time/runsafe.bundle" HEAD \
      $(git -C "$source" symbolic-ref -q HEAD || true)
  cp "$here/scripts/time-main.sh" "$scratch/upper/opt/runsafe-time/"
  cp -L /etc/resolv.conf "$scratch/upper/opt/runsafe-time/resolv.conf"
  machine
  echo "fresh root: $root ($(cat "$root/etc/debian_version"), debootstrap minbase: $(chroot "$root" dpkg-query -W -f='.\n' | wc -l) packages), run on a throw-away overlay of it"
  echo "source: $source at $(git -C "$source" log -1 --format='%h %s' | cut -c1-72)"
  # Private mount and PID namespace: the mounts and every process of the run end with it.
  rc=0
  unshare --mount --pid --fork --propagation private bash -euo pipefail -c '
    root="$1" s="$2"
    mount -t overlay runsafe-fresh -o "lowerdir=$root,upperdir=$s/upper,workdir=$s/work" "$s/root"
    r="$s/root"
    mount -t proc proc "$r/proc"; mount -t sysfs -o ro sysfs "$r/sys"; mount --rbind /dev "$r/dev"
    rm -f "$r/etc/resolv.conf"; cp "$r/opt/runsafe-time/resolv.conf" "$r/etc/resolv.conf"
    exec chroot "$r" /usr/bin/env -i PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
      HOME=/root LANG=C.UTF-8 TERM=dumb bash -euo pipefail -c "
        echo \"before the clone (a new user'\''s first step, not in the figure): apt-get update && apt-get install -y git\"
        t0=\$SECONDS
        export DEBIAN_FRONTEND=noninteractive
        apt-get update -qq && apt-get install -y -qq git > /tmp/git-install.log 2>&1 \
          || { cat /tmp/git-install.log; exit 1; }
        echo \"  git installed in \$((SECONDS - t0)) s (\$(dpkg-query -W -f=. | wc -c) packages now)\"
        rm -f /var/cache/apt/archives/*.deb
        n0=\$(dpkg-query -W -f=. | wc -c)
        rc=0; /opt/runsafe-time/time-main.sh /opt/runsafe-time/runsafe.bundle || rc=\$?
        debs=(/var/cache/apt/archives/*.deb)
        [ -e \"\${debs[0]}\" ] || debs=()
        echo \"packages the job installed: \$((\$(dpkg-query -W -f=. | wc -c) - n0)) (\${#debs[@]} downloaded, \$(cat \${debs[@]+\"\${debs[@]}\"} /dev/null | wc -c | awk '\''{ printf \"%.0f\", \$1 / 1e6 }'\'') MB)\"
        exit \$rc"
  ' runsafe-fresh "$root" "$scratch" || rc=$?
  echo "(the fresh root $root is unchanged; debootstrap and the git installation are not in the figure)"
  exit "$rc"
fi

source="${1:-$here}"
tmp="$(mktemp -d "${TMPDIR:-/tmp}/runsafe-time-main.XXXXXX")"
trap 'rc=$?; if [ $rc -eq 0 ]; then rm -rf "$tmp"; else echo "time-main: kept $tmp" >&2; fi' EXIT
cores="$(nproc)"
machine
echo "load average before: $(load)"
if awk -v l="$(cut -d' ' -f1 /proc/loadavg)" -v c="$cores" 'BEGIN { exit !(l > 0.25 * c) }'; then
  echo "time-main: WARNING: the machine is not quiet (1-minute load above a quarter of the cores): the figure is not the quiet-machine one"
fi
# A new user's environment: no compiler cache, no build options of this shell.
unset CMAKE_ARGS BUILD_DIR BUILD_TYPE JOBS CCACHE_DIR
export CCACHE_DISABLE=1
start=$SECONDS
git clone -q "$source" "$tmp/runsafe"
echo "[$((SECONDS - start)) s] cloned $(git -C "$tmp/runsafe" log -1 --format='%h %s' | cut -c1-72)"
# Each progress line of the job with the seconds since the clone started; the start of each
# phase (packages, configure, build, check) is noted for the summary at the end.
stamp() {
  local t phase=clone marks="clone 0"
  while IFS= read -r line; do
    t=$((SECONDS - start))
    case "$line" in
      setup:*) [ "$phase" = packages ] || { phase=packages; marks+=" packages $t"; } ;;
      "main: configuring"*) phase=configure; marks+=" configure $t" ;;
      "main: building"*) phase=build; marks+=" build $t" ;;
      "main: default assessment"*) phase=check; marks+=" check $t" ;;
    esac
    case "$line" in main:*|setup:*|"["*"%]"*) echo "[$t s] $line" ;; *) echo "$line" ;; esac
  done
  echo "$marks end $((SECONDS - start))" > "$tmp/phases"
}
# main.sh's progress (stderr) through stamp; the verdict (stdout, on fd 3) as it is.
set +e
{ (cd "$tmp/runsafe" && ./scripts/main.sh 2>&1 1>&3 3>&-) | stamp >&2; rc=${PIPESTATUS[0]}; } 3>&1
set -e
wall=$((SECONDS - start))
echo "load average after: $(load)"
# phases: "name start name start ... end T" -> "name N s" each.
awk '{ s = ""; for (i = 1; i + 2 <= NF; i += 2) s = s sprintf("%s%s %d s", i > 1 ? ", " : "", $i, $(i + 3) - $(i + 1)); print "phases: " s }' "$tmp/phases"
# CPU time of every process of the job (bash's `times`: user and system time of the children;
# run by this shell itself, into a file: in a pipeline it would count a subshell's children).
times > "$tmp/times"
awk 'NR == 2 { split($1, u, /[ms]/); split($2, y, /[ms]/); printf "CPU time of the job: %.0f s (user + sys, both cores)\n", u[1] * 60 + u[2] + y[1] * 60 + y[2] }' "$tmp/times"
echo "clone -> verdict: $wall s wall (main.sh exit $rc)"
exit "$rc"
