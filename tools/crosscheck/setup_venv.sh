#!/usr/bin/env bash
# The cross-check's Python environment: a venv with Mitsuba 3, NumPy and (for `curtain converge`'s
# FLIP column) flip-evaluator, plus Debian's LLVM 19, which Dr.Jit's LLVM backend loads at run
# time (Mesa's LLVM 15 makes the llvm_* variants abort). Safe to run again: it installs only what
# is missing, and it prints the DRJIT_LIBLLVM_PATH line that tools/crosscheck/crosscheck.py also
# works out by itself.
#   tools/crosscheck/setup_venv.sh [venv-dir]     (default: build/crosscheck-venv)
# Needs PyPI and, the first time, apt-get (root or sudo). Exits non-zero on any failure: the
# `crosscheck` CTest label runs this first and must fail, not skip, when it cannot set up.
set -euo pipefail
VENV=${1:-build/crosscheck-venv}
PYTHON=${PYTHON:-python3}
# Versions pinned so that a CI run today and one next year compare the same renderer.
MITSUBA_VERSION=${MITSUBA_VERSION:-3.9.1}

llvm_path() {
  for p in /usr/lib/x86_64-linux-gnu/libLLVM-19.so.1 /usr/lib/x86_64-linux-gnu/libLLVM.so.19.1 \
           /usr/lib/llvm-19/lib/libLLVM-19.so.1 /usr/lib/llvm-19/lib/libLLVM.so.1; do
    if [ -e "$p" ]; then echo "$p"; return 0; fi
  done
  return 1
}

if ! llvm_path >/dev/null; then
  echo "setup_venv: installing libllvm19 (Dr.Jit's LLVM backend)"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends libllvm19
fi
LLVM=$(llvm_path) || { echo "setup_venv: libLLVM 19 not found after installing libllvm19" >&2; exit 1; }

if [ ! -x "$VENV/bin/python" ]; then
  echo "setup_venv: creating $VENV"
  "$PYTHON" -m venv "$VENV"
fi
# A stamp records what was installed, so a cached venv costs one import check and no network.
STAMP="$VENV/.curtain-crosscheck-$MITSUBA_VERSION"
if [ ! -e "$STAMP" ]; then
  "$VENV/bin/python" -m pip install --quiet --disable-pip-version-check \
    "mitsuba==$MITSUBA_VERSION" numpy flip-evaluator
  touch "$STAMP"
fi
DRJIT_LIBLLVM_PATH="$LLVM" "$VENV/bin/python" -c \
  "import mitsuba as mi; mi.set_variant('llvm_ad_rgb'); import numpy, flip_evaluator" \
  || { echo "setup_venv: mitsuba's llvm_ad_rgb variant does not load" >&2; exit 1; }
echo "setup_venv: ready: $VENV (mitsuba $MITSUBA_VERSION, llvm_ad_rgb)"
echo "export DRJIT_LIBLLVM_PATH=$LLVM"
