#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz, clang, ASan + UBSan) in their own folder, runs each
# for a bounded time from the seed corpora, then replays every input kept under
# tests/fuzz/regressions. Fails when a target finds a crash, leak, timeout or out-of-memory, or a
# kept input fails again.
#   tools/fuzz.sh [seconds-per-target] [targets...]     (default: 60 s; all six targets)
#   CURTAIN_FUZZ_JOBS=2 runs two fuzzer processes per target (libFuzzer -fork).
# Seeds: ../shared/scenes (CURTAIN_SCENES_DIR) and scenes/ by path, files up to 64 KiB, copied
# into <build>/seeds; the corpus the fuzzer grows stays in <build>/corpus between runs, and
# findings go to <build>/findings/<target>/ (keep one under tests/fuzz/regressions/<target>/
# once it is fixed).
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_PER_TARGET=${1:-60}
shift || true
TARGETS=("$@")
if ((${#TARGETS[@]} == 0)); then TARGETS=(gltf json nff obj heightfield image); fi
BUILD_DIR=${CURTAIN_FUZZ_BUILD_DIR:-build-fuzz}
SCENES=${CURTAIN_SCENES_DIR:-$(cd .. && pwd)/shared/scenes}
LOCK=${CURTAIN_BUILD_LOCK:-/tmp/curtain-build.lock}
MAX_LEN=65536

start=$(date +%s)
flock "$LOCK" bash -c "
  cmake -S tests/fuzz -B '$BUILD_DIR' -G Ninja -DCURTAIN_FUZZ=ON -DCMAKE_BUILD_TYPE=Fuzz \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ >/dev/null &&
  cmake --build '$BUILD_DIR' -j${CURTAIN_BUILD_JOBS:-2}"
built=$(date +%s)

# The file name patterns that seed each target.
patterns() {
  case $1 in
    gltf) echo "*.gltf *.glb" ;;
    json) echo "*.json" ;;
    nff) echo "*.nff" ;;
    obj) echo "*.obj *.mtl" ;;
    heightfield) echo "*.pgm *.png" ;;
    image) echo "*.hdr *.exr *.png *.jpg *.jpeg" ;;
  esac
}

seed() {
  local t=$1 dir="$BUILD_DIR/seeds/$1"
  rm -rf "$dir" && mkdir -p "$dir"
  local args=()
  for p in $(patterns "$t"); do args+=(-o -iname "$p"); done
  for root in "$SCENES" scenes "tests/fuzz/seeds/$t" "tests/fuzz/regressions/$t"; do
    [ -d "$root" ] || continue
    find "$root" -type f -size -$((MAX_LEN / 1024 + 1))k \( -false "${args[@]}" \) -print0 |
      while IFS= read -r -d '' f; do cp "$f" "$dir/$(echo "$f" | md5sum | cut -c1-12)-$(basename "$f")"; done
  done
  echo "$(find "$dir" -type f | wc -l)"
}

status=0
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:allocator_may_return_null=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
for t in "${TARGETS[@]}"; do
  bin="$BUILD_DIR/fuzz_$t"
  corpus="$BUILD_DIR/corpus/$t"
  findings="$BUILD_DIR/findings/$t"
  mkdir -p "$corpus" "$findings"
  seeds=$(seed "$t")
  log="$BUILD_DIR/fuzz-$t.log"
  fork=()
  if [ "${CURTAIN_FUZZ_JOBS:-1}" -gt 1 ]; then fork=(-fork="$CURTAIN_FUZZ_JOBS" -ignore_crashes=0); fi
  # -timeout 10: an input taking longer is a hang; -rss_limit_mb 2048: more is a finding.
  set +e
  "$bin" "${fork[@]}" -max_total_time="$SECONDS_PER_TARGET" -max_len=$MAX_LEN -timeout=10 \
    -rss_limit_mb=2048 -dict="tests/fuzz/dict/$t.dict" -artifact_prefix="$findings/" \
    -print_final_stats=1 "$corpus" "$BUILD_DIR/seeds/$t" >"$log" 2>&1
  rc=$?
  set -e
  execs=$(grep -E "stat::number_of_executed_units" "$log" | tail -1 | awk '{print $2}' || true)
  cov=$(grep -oE "cov: [0-9]+ ft: [0-9]+ corp: [0-9]+/[0-9a-zA-Z]+" "$log" | tail -1 || true)
  found=$(find "$findings" -type f | wc -l)
  echo "fuzz: $t: rc $rc, ${execs:-?} executions in ${SECONDS_PER_TARGET} s, $cov, $seeds seeds, $found findings in $findings ($log)"
  if [ "$rc" != 0 ] || [ "$found" != 0 ]; then
    status=1
    grep -m3 -E "ERROR: |runtime error:|==[0-9]+== ?ERROR|Test unit written" "$log" || true
  fi
done

# Every kept input replayed by its target (libFuzzer runs the files it is given, once each).
for t in "${TARGETS[@]}"; do
  dir="tests/fuzz/regressions/$t"
  n=$(find "$dir" -type f 2>/dev/null | wc -l)
  [ "$n" = 0 ] && continue
  if "$BUILD_DIR/fuzz_$t" -rss_limit_mb=2048 -timeout=10 $(find "$dir" -type f | sort) \
      >"$BUILD_DIR/replay-$t.log" 2>&1; then
    echo "fuzz: $t: $n kept inputs replayed, none fails"
  else
    echo "fuzz: $t: a kept input fails again ($BUILD_DIR/replay-$t.log)"
    status=1
  fi
done
echo "fuzz: build $((built - start)) s, total $(($(date +%s) - start)) s"
exit $status
