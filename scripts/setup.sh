#!/usr/bin/env bash
# Installs the Debian 12 packages runsafe needs, only those that are missing (idempotent).
#   setup.sh [--cli] [extra packages...]
#   --cli: only what the command line needs (scripts/main.sh: the CLI, the kernel, the plugins,
#          the C API); without it, also what the tests, benchmarks, Python package, man pages and
#          the Debian package need.
set -euo pipefail
cli_only=0
if [ "${1:-}" = "--cli" ]; then cli_only=1; shift; fi
pkgs=(cmake g++ make libeigen3-dev libyaml-cpp-dev libyaml-dev libboost-dev
      libcli11-dev nlohmann-json3-dev libfmt-dev libssl-dev pkgconf)
if [ "$cli_only" -eq 0 ]; then
  pkgs+=(catch2 libbenchmark-dev
         zlib1g-dev libcpp-httplib-dev  # the tests only: gzip-compressed reference data, screenshots; the HTTP test client
         pybind11-dev python3-dev python3-numpy python3-pytest python3-distributed
         python3-setuptools python3-wheel python3-build python3-pip python3-venv  # pip install ., wheel
         help2man dpkg-dev                                                       # man pages, cpack -G DEB
         fonts-noto-cjk)  # Japanese text of `--lang ja` reports, figures and the web page (no tofu)
fi
pkgs+=("$@")  # callers add what only they need (the test suite: chromium, librsvg2-bin, poppler-utils)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "setup: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
  SUDO=sudo
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
