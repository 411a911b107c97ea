#!/usr/bin/env bash
# Sets up a Debian 12 machine for polywear, builds it, then runs or tests it.
#
#   ./setup.sh run [ARGS...]   install what is missing, build the program and its plug-ins
#                              (not the tests and benchmarks), `polywear run ARGS...`
#   ./setup.sh test            install what is missing, build, run the test suite, then
#                              the sanitizer stage below (POLYWEAR_SKIP_SANITIZE=1 skips it)
#   ./setup.sh sanitize        AddressSanitizer + UndefinedBehaviorSanitizer build (clang)
#                              in ./build-sanitize: the test suite under the sanitizers and
#                              a fuzz smoke run of every harness (60 s each)
#   ./setup.sh fuzz [SECONDS]  the long fuzz run: every harness for SECONDS (default 600),
#                              new inputs kept in build-sanitize/tests/fuzz/work/
#   ./setup.sh build           install what is missing, build
#
# Installing is idempotent: packages already present are not touched. The build goes to
# ./build (override with POLYWEAR_BUILD_DIR), the sanitizer build to ./build-sanitize
# (POLYWEAR_SANITIZE_BUILD_DIR).
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")"
BUILD_DIR=${POLYWEAR_BUILD_DIR:-build}
SAN_DIR=${POLYWEAR_SANITIZE_BUILD_DIR:-build-sanitize}
JOBS=${POLYWEAR_JOBS:-$(nproc)}

PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libsimbody-dev libboost-dev libeigen3-dev nlohmann-json3-dev libcli11-dev libtbb-dev
  googletest libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox
  chromium
  libopenmpi-dev openmpi-bin
  clang libclang-rt-dev llvm
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

build_release() {
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$BUILD_DIR" --parallel "$JOBS" "$@"
}

# The sanitizer build: clang, -O1 with line tables (readable reports), asserts on, no
# benchmarks, no MPI (its runtime's own allocations would drown the leak report). The
# fuzz harnesses come from the same build (POLYWEAR_FUZZ implies the sanitizers).
build_sanitize() {
  CC=clang CXX=clang++ cmake -S . -B "$SAN_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" -DPOLYWEAR_FUZZ=ON \
    -DPOLYWEAR_BUILD_BENCH=OFF -DPOLYWEAR_WITH_MPI=OFF >/dev/null
  cmake --build "$SAN_DIR" --parallel "$JOBS" "$@"
}

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

run_sanitize() {
  echo "setup: sanitizer build in $SAN_DIR (AddressSanitizer + UndefinedBehaviorSanitizer, clang)"
  build_sanitize || return $?
  echo "setup: the test suite under the sanitizers, and the fuzz smoke run"
  # The heavy physics runs (label heavy: seconds of simulation each in Release) are
  # left to the Release stage; every unit, ABI, reliability and fuzz test runs here.
  ctest --test-dir "$SAN_DIR" --label-exclude "long|heavy" --output-on-failure --parallel "$JOBS" || return $?
}

run_fuzz() {
  local seconds=${1:-600}
  build_sanitize --target fuzz_experiment fuzz_profile fuzz_oor_file fuzz_rail_file || return $?
  local fuzz_dir="$SAN_DIR/tests/fuzz" pids=() status=0
  for t in fuzz_experiment fuzz_profile fuzz_oor_file fuzz_rail_file; do
    mkdir -p "$fuzz_dir/work/$t/corpus" "$fuzz_dir/work/$t/artifacts"
    echo "setup: $t for $seconds s (log: $fuzz_dir/work/$t/fuzz.log)"
    "$SAN_DIR/bin/$t" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=3072 -print_final_stats=1 \
      -artifact_prefix="$fuzz_dir/work/$t/artifacts/" "$fuzz_dir/work/$t/corpus" "tests/fuzz/corpus/$t" \
      >"$fuzz_dir/work/$t/fuzz.log" 2>&1 &
    pids+=($!)
    # One fuzzer per core.
    if [ ${#pids[@]} -ge "$JOBS" ]; then
      wait "${pids[0]}" || status=1
      pids=("${pids[@]:1}")
    fi
  done
  for p in "${pids[@]}"; do wait "$p" || status=1; done
  for t in fuzz_experiment fuzz_profile fuzz_oor_file fuzz_rail_file; do
    echo "setup: $t: $(grep -E '^(Done|stat::number_of_executed_units)' "$fuzz_dir/work/$t/fuzz.log" | tr '\n' ' ')"
  done
  [ "$status" -eq 0 ] || echo "setup: a fuzzer found a problem; the input is in $fuzz_dir/work/*/artifacts/" >&2
  return "$status"
}

action=${1:-build}
[ $# -gt 0 ] && shift
case "$action" in
  build) build_release ;;
  run) build_release --target polywear_program; exec "$BUILD_DIR/bin/polywear" run "$@" ;;
  test)
    build_release
    status=0
    ctest --test-dir "$BUILD_DIR" --label-exclude long --output-on-failure --parallel "$JOBS" "$@" || status=$?
    if [ "${POLYWEAR_SKIP_SANITIZE:-0}" != 1 ]; then run_sanitize || status=$?; fi
    exit "$status"
    ;;
  sanitize) run_sanitize ;;
  fuzz) run_fuzz "$@" ;;
  *) echo "usage: $0 [build|run [ARGS...]|test|sanitize|fuzz [SECONDS]]" >&2; exit 2 ;;
esac
