#!/usr/bin/env bash
# CTest's entry to the cross-check (label `crosscheck`, tests/CMakeLists.txt):
#   ctest_crosscheck.sh setup VENV                         make or reuse the venv (setup_venv.sh)
#   ctest_crosscheck.sh scene VENV CURTAIN OUT-DIR SCENE   one scene of scenes.py
# design.md's rule for what a test needs from outside: in CI (CI=true) a set-up that cannot be
# made is a failure; elsewhere (no network, no root) the test reports itself as skipped (77).
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
mode=$1
venv=$2
skip_or_fail() {
  echo "crosscheck: $1" >&2
  if [ "${CI:-}" = "true" ]; then exit 1; fi
  exit 77
}
case "$mode" in
  setup)
    "$here/setup_venv.sh" "$venv" || skip_or_fail "venv set-up failed (PyPI or apt-get unreachable?)"
    ;;
  scene)
    [ -x "$venv/bin/python" ] || skip_or_fail "no venv at $venv (crosscheck_setup failed or did not run)"
    "$venv/bin/python" -c "import mitsuba" 2>/dev/null || skip_or_fail "the venv at $venv has no mitsuba"
    exec "$venv/bin/python" "$here/crosscheck.py" --curtain "$3" --out "$4" --scene "$5"
    ;;
  *)
    echo "usage: $0 setup VENV | scene VENV CURTAIN OUT-DIR SCENE" >&2
    exit 2
    ;;
esac
