#!/usr/bin/env bash
# ASan + UBSan build of the CPU test groups (issue 18), in its own folder, and their run: any
# sanitizer report fails the run (halt_on_error, UBSan without recovery).
#   tools/sanitize.sh [build-dir]     (default: build-asan)
# The groups: core, import, sampling, oracle (no Vulkan). CURTAIN_SANITIZE_GROUPS="core import"
# picks fewer. The build goes through the shared build lock with -j2 (notes/common.md).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${1:-build-asan}
GROUPS_TO_RUN=${CURTAIN_SANITIZE_GROUPS:-core import sampling oracle}
LOCK=${CURTAIN_BUILD_LOCK:-/tmp/curtain-build.lock}
JOBS=${CURTAIN_BUILD_JOBS:-2}
# -O1 and line tables only: the build is most of this script's time, and stacks still name lines.
FLAGS="-O1 -gline-tables-only -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"

start=$(date +%s)
targets=()
for g in $GROUPS_TO_RUN; do targets+=("test_$g"); done
REQUIRE_SCENES=${CURTAIN_REQUIRE_SCENES:-OFF}
if [ "${CI:-}" = "true" ]; then REQUIRE_SCENES=ON; fi
flock "$LOCK" bash -c "
  cmake -S . -B '$BUILD_DIR' -G Ninja -DCMAKE_BUILD_TYPE=Sanitize \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_CXX_FLAGS='$FLAGS' -DCMAKE_C_FLAGS='$FLAGS' \
    -DCMAKE_EXE_LINKER_FLAGS='-fsanitize=address,undefined' \
    -DCURTAIN_REQUIRE_SCENES=$REQUIRE_SCENES >/dev/null &&
  cmake --build '$BUILD_DIR' -j$JOBS --target ${targets[*]}"
built=$(date +%s)

# detect_leaks: a leak is a report too; tools/lsan.supp would name library leaks let through.
export ASAN_OPTIONS=halt_on_error=1:abort_on_error=0:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1
export LSAN_OPTIONS=suppressions=$(pwd)/tools/lsan.supp:print_suppressions=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
status=0
for g in $GROUPS_TO_RUN; do
  log="$BUILD_DIR/sanitize-$g.log"
  t0=$(date +%s)
  # The group's own executable, every test in it (ctest would start one process per test), but
  # one: HostileInput.InstancesThatWouldFlattenPastHostMemory now loads its 10,000-instance file
  # (instancing, docs/instancing.md) and frames the scene over 8e8 instanced vertices, 3 s plain
  # and 396 s under ASan; the plain suite runs it, and the other HostileInput tests cover the
  # loader's allocation paths here.
  filter="--gtest_filter=-HostileInput.InstancesThatWouldFlattenPastHostMemory"
  if (cd "$BUILD_DIR" && CURTAIN_VALIDATION=1 "tests/test_$g" "$filter" >"sanitize-$g.log" 2>&1); then
    result=passed
  else
    result=FAILED
    status=1
  fi
  reports=$(grep -c -E "ERROR: (Address|Leak)Sanitizer|runtime error:" "$log" || true)
  echo "sanitize: test_$g $result, $reports sanitizer reports, $(($(date +%s) - t0)) s ($log)"
  if [ "$reports" != 0 ]; then
    status=1
    grep -m5 -E "ERROR: (Address|Leak)Sanitizer|runtime error:" "$log" || true
  fi
  if [ "$result" = FAILED ]; then grep -E "^\[  FAILED  \]" "$log" | head -20 || true; fi
done
echo "sanitize: build $((built - start)) s, total $(($(date +%s) - start)) s"
exit $status
