#!/usr/bin/env bash
# The README's two commands:
#   tools/quickstart.sh render   set up, build, render the built-in scene to whitted.png
#   tools/quickstart.sh test     set up, build, run the whole test suite (what CI runs)
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-render}
# The test suite requires ../shared/scenes: a missing scene fails the run, never skips (design.md §2).
if [ "$mode" = test ]; then export CURTAIN_REQUIRE_SCENES=ON; fi
tools/setup.sh build
# Mesa's WSI warns without a runtime folder; give it one when the environment has none.
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
case "$mode" in
  render)
    build/curtain render -o whitted.png
    echo "wrote $(pwd)/whitted.png"
    ;;
  test)
    ctest --test-dir build --output-on-failure -j2 --timeout 900
    # Hostile input (issue 18): every fuzz target for a bounded time, the kept inputs replayed,
    # and the ASan + UBSan build of the CPU test groups (README, "Hostile input").
    tools/fuzz.sh "${CURTAIN_FUZZ_SECONDS:-20}"
    tools/sanitize.sh
    ;;
  *)
    echo "usage: tools/quickstart.sh render|test" >&2
    exit 2
    ;;
esac
