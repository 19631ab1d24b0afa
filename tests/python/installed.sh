#!/usr/bin/env bash
# CTest "python: installed": the Python package installed the usual way, tested as installed.
# Builds the wheel from this build tree (setup.py with RUNSAFE_BUILD_DIR: the extension already
# built is taken as it is, nothing is compiled again), installs it into a fresh
#   python3 -m venv --system-site-packages
# (numpy, pytest, dask come from Debian's site-packages), and runs the whole Python suite from a
# scratch folder against the installed copy: `import runsafe` must resolve inside the venv, and the
# package finds its data inside itself (no build tree, no RUNSAFE_* variable, no PYTHONPATH).
#   installed.sh <source dir> <build dir> <python3> <runsafe CLI> <scratch dir>
set -euo pipefail
src="$1" build="$2" py="$3" cli="$4" tmp="$5"
skip() { echo "skipped: $*"; exit 77; }
"$py" -m pip --version >/dev/null 2>&1 || skip "pip is missing for $py (Debian python3-pip)"
"$py" -c "import ensurepip, venv" 2>/dev/null || skip "venv is missing for $py (Debian python3-venv)"
"$py" -c "import setuptools, wheel" 2>/dev/null || skip "setuptools/wheel missing (python3-setuptools, python3-wheel)"
rm -rf "$tmp"
mkdir -p "$tmp/dist" "$tmp/run"
export PIP_DISABLE_PIP_VERSION_CHECK=1 PYTHONDONTWRITEBYTECODE=1
unset PYTHONPATH RUNSAFE_PROVISIONS_DIR RUNSAFE_GROUND_DIR RUNSAFE_VEHICLES_DIR RUNSAFE_PLUGIN_PATH
RUNSAFE_BUILD_DIR="$build" "$py" -m pip wheel -q --no-build-isolation --no-deps --no-index \
  -w "$tmp/dist" "$src"
wheel=("$tmp"/dist/runsafe-*.whl)
[ -f "${wheel[0]}" ] || { echo "no wheel in $tmp/dist"; exit 1; }
echo "wheel: $(basename "${wheel[0]}") ($(du -k "${wheel[0]}" | cut -f1) KiB)"
"$py" -m venv --system-site-packages --without-pip "$tmp/venv"
vpy="$tmp/venv/bin/python"
"$vpy" -m pip install -q --no-deps --no-index "${wheel[0]}"
cd "$tmp/run"
# The installed copy, and nothing of the build tree: its package folder, its extension, its data.
"$vpy" - "$tmp/venv" "$build" "$src" <<'PY'
import os, sys
venv, build, src = (os.path.realpath(p) for p in sys.argv[1:])
import runsafe
for what, path in (("runsafe", runsafe.__file__), ("runsafe._runsafe", runsafe._runsafe.__file__)):
    path = os.path.realpath(path)
    assert path.startswith(venv + os.sep), f"{what} was imported from {path}, not from the venv {venv}"
root = os.path.realpath(runsafe.data_root())
assert root.startswith(venv + os.sep), f"the package's data root is {root}, not inside the venv"
r = runsafe.check(teq=0.8, ground="G3")
print("installed:", os.path.dirname(runsafe.__file__), "| data", root, "|", r)
PY
# The suite itself: the CLI is the reference it compares with, and it must read the very data the
# installed package reads, seen from the same data root (messages name folders relative to it:
# "<data>/ground_classes"). So the reference is a copy of the CLI in a prefix of its own whose
# share/ and lib/ are links to the installed package's: by runsafe/paths.hpp rule 4 it finds the
# package's editions, classes, vehicles and plugin modules, with no variable (the prefix is three
# levels below the scratch folder, so no build-tree marker is within the two levels rule 3 looks
# at). The test inputs come from the sources.
pkg="$("$vpy" -c 'import os, runsafe; print(os.path.dirname(runsafe.__file__))')"
ref="$tmp/reference/cli"
mkdir -p "$ref/bin"
cp "$cli" "$ref/bin/runsafe"
ln -s "$pkg/share" "$ref/share"
ln -s "$pkg/lib" "$ref/lib"
"$ref/bin/runsafe" paths | grep -F "$(realpath "$pkg/share/runsafe")/ground_classes" >/dev/null \
  || { "$ref/bin/runsafe" paths; echo "the reference CLI does not read the installed package's data"; exit 1; }
RUNSAFE_CLI="$ref/bin/runsafe" RUNSAFE_SOURCE_DIR="$src" RUNSAFE_TEST_TMP="$tmp/scratch" \
RUNSAFE_EXPECT_PACKAGE_DIR="$tmp/venv" \
  "$vpy" -m pytest -q -p no:cacheprovider -rs "$src/python/tests"
