#!/usr/bin/env bash
# compare_with.sh REV [BENCH...] — the benchmarks of revision REV and of the current
# tree, run alternately in the same session, side by side with their ratio.
#
#   bench/compare_with.sh b26140c                        # bench_model and bench_contact
#   bench/compare_with.sh -n 5 -m main bench_contact
#   bench/compare_with.sh HEAD~3 bench_model bench_evolution
#
# REV is checked out as a detached `git worktree` in the cache folder
# ($POLYWEAR_COMPARE_CACHE, default ~/.cache/polywear-compare/<commit>) and built there
# in Release with only the named benchmarks and the plug-ins they load; a second call
# with the same REV reuses that build. The current tree is built in ./build when that
# is a Release build (it is configured when missing), else in ./build-release.
#
# Each round runs REV's program, then the current one, so that whatever else the machine
# is doing hits both alike; a figure is the best (lowest) over the rounds (-n, default
# 3), or their median with -m. On a shared machine the lowest is the steadier of the two:
# other work only ever adds time (every figure printed so far is a time or a count).
# Programs built on Google Benchmark (bench_contact, ...) report the CPU time of each
# case; the plain programs (bench_model, bench_evolution, ...) report every output line
# of the form "text: NUMBER unit ...", named by its text (numbers in the text shown as #,
# but for the value of --jobs). The figure is the number after the last ": " that one
# follows, so a remark such as "(target: >= 20)" may come after it. A figure that only
# one build prints shows "-" for the other; a build that prints none is reported and the
# comparison goes on.
# Both builds get the same options: Google Benchmark flags only, and for a plain program
# the words in $COMPARE_ARGS_<bench> (e.g. COMPARE_ARGS_bench_model="--seconds 1"), so
# options that the older program does not know are not passed unless asked for.
# bench_evolution gets --skip-fra unless COMPARE_ARGS_bench_evolution says otherwise.
set -euo pipefail

usage() {
  awk 'NR > 1 && !/^#/ { exit } NR > 1 { sub(/^# ?/, ""); print }' "$0"
  exit 2
}

rounds=3
statistic=best
while [[ $# -gt 0 ]]; do
  case "$1" in
    -n) rounds="${2:?-n needs a number}"; shift 2 ;;
    -m) statistic=median; shift ;;
    -h|--help) usage ;;
    --) shift; break ;;
    -*) echo "compare_with.sh: unknown option $1" >&2; usage ;;
    *) break ;;
  esac
done
[[ $# -ge 1 ]] || usage
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || { echo "compare_with.sh: -n needs a positive integer, got '$rounds'" >&2; exit 2; }
rev="$1"; shift
benches=("$@")
[[ ${#benches[@]} -gt 0 ]] || benches=(bench_model bench_contact)

root="$(git -C "$(dirname "$0")" rev-parse --show-toplevel)"
commit="$(git -C "$root" rev-parse --verify "$rev^{commit}")" || {
  echo "compare_with.sh: '$rev' is not a revision of $root" >&2; exit 2; }
short="$(git -C "$root" rev-parse --short "$commit")"
cache="${POLYWEAR_COMPARE_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/polywear-compare}/$commit"
src_old="$cache/src"
# <tree>/build in both trees: with CCACHE_BASEDIR at each tree, ccache sees the same
# relative paths and reuses the objects of the files the two revisions share.
build_old="$src_old/build"

# Both builds must load their own plug-ins and models.
unset POLYWEAR_PLUGIN_PATH POLYWEAR_MODELS_DIR

generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
jobs="${COMPARE_BUILD_JOBS:-2}"

log() { echo "compare_with.sh: $*" >&2; }

configure() {  # configure SRC BUILD
  if [[ ! -f "$2/CMakeCache.txt" ]]; then
    log "configuring $1 in $2 (Release)"
    mkdir -p "$2"
    cmake -S "$1" -B "$2" "${generator[@]}" "${launcher[@]}" -DCMAKE_BUILD_TYPE=Release \
      -DPOLYWEAR_BUILD_TESTS=OFF >"$2/compare_configure.log" 2>&1 || {
      cat "$2/compare_configure.log" >&2; exit 1; }
  fi
}

# The plug-in targets of a configured build: the benchmarks load them from bin/plugins.
plugin_targets() {
  cmake --build "$1" --target help 2>/dev/null |
    grep -o 'polywear_plugin_[A-Za-z0-9_]*' | sort -u || true
}

build() {  # build BUILD SRC
  local targets
  mapfile -t targets < <(plugin_targets "$1")
  log "building ${benches[*]} and ${#targets[@]} plug-ins in $1"
  CCACHE_BASEDIR="$2" cmake --build "$1" --parallel "$jobs" --target "${benches[@]}" "${targets[@]}" \
    >"$1/compare_build.log" 2>&1 || { tail -40 "$1/compare_build.log" >&2; exit 1; }
}

# REV: a detached worktree in the cache, reused when it is already there.
mkdir -p "$cache"
if [[ ! -e "$src_old/.git" ]]; then
  git -C "$root" worktree prune
  log "checking out $short in $src_old"
  git -C "$root" worktree add --detach "$src_old" "$commit" >/dev/null 2>&1
fi
configure "$src_old" "$build_old"
build "$build_old" "$src_old"

# The current tree.
build_new="$root/build"
if [[ -f "$build_new/CMakeCache.txt" ]] &&
   ! grep -qx 'CMAKE_BUILD_TYPE:STRING=Release' "$build_new/CMakeCache.txt"; then
  build_new="$root/build-release"
fi
if [[ ! -f "$build_new/CMakeCache.txt" ]]; then
  log "configuring the current tree in $build_new (Release)"
  mkdir -p "$build_new"
  cmake -S "$root" -B "$build_new" "${generator[@]}" "${launcher[@]}" \
    -DCMAKE_BUILD_TYPE=Release >"$build_new/compare_configure.log" 2>&1 || {
    cat "$build_new/compare_configure.log" >&2; exit 1; }
fi
build "$build_new" "$root"

label_new="$(git -C "$root" rev-parse --abbrev-ref HEAD)"
[[ "$label_new" == HEAD ]] && label_new="$(git -C "$root" rev-parse --short HEAD)"
git -C "$root" diff --quiet HEAD -- 2>/dev/null || label_new="$label_new+"

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

is_gbench() { "$1" --help 2>&1 | grep -q -- '--benchmark_filter'; }

# run_once BIN OUT: one run, its figures as "name<TAB>value<TAB>unit" lines in OUT.
run_once() {
  local bin="$1" out="$2" name; name="$(basename "$bin")"
  if is_gbench "$bin"; then
    "$bin" --benchmark_format=csv --benchmark_min_time="${COMPARE_MIN_TIME:-0.3}" \
      ${COMPARE_FILTER:+--benchmark_filter="$COMPARE_FILTER"} 2>/dev/null |
      awk -F, 'f && $1 != "" { gsub(/"/, "", $1); printf "%s\t%s\t%s\n", $1, $4, $5 }
               /^name,/ { f = 1 }' >"$out"
  else
    local var="COMPARE_ARGS_$name" args
    if [[ -n "${!var+set}" ]]; then
      read -r -a args <<<"${!var}"
    elif [[ "$name" == bench_evolution ]]; then
      args=(--skip-fra)
    else
      args=()
    fi
    "$bin" "${args[@]}" 2>/dev/null | awk '
      function hashed(text) { gsub(/-?[0-9]+(\.[0-9]+)?([eE][-+]?[0-9]+)?/, "#", text); return text }
      {
        # The last ": " that a number follows (a remark such as "(target: >= 20)" may come
        # after the figure).
        i = 0
        for (k = length($0); k > 0; --k)
          if (substr($0, k, 2) == ": " && match(substr($0, k + 2), /^-?[0-9.]+([eE][-+]?[0-9]+)?/)) {
            i = k; break
          }
        if (!i) next
        head = substr($0, 1, i - 1); tail = substr($0, i + 2)
        if (!match(tail, /^-?[0-9.]+([eE][-+]?[0-9]+)?/)) next
        value = substr(tail, 1, RLENGTH); rest = substr(tail, RLENGTH + 1)
        sub(/^ +/, "", rest); sub(/[;,(].*$/, "", rest); sub(/ +$/, "", rest); unit = rest
        # Numbers in the text become #, but for the value of --jobs: it names the figure.
        named = ""
        while (match(head, /--jobs [0-9]+/)) {
          named = named hashed(substr(head, 1, RSTART - 1)) substr(head, RSTART, RLENGTH)
          head = substr(head, RSTART + RLENGTH)
        }
        head = named hashed(head)
        if (length(head) > 70) head = "…" substr(head, length(head) - 68)
        printf "%s\t%s\t%s\n", head, value, unit
      }' >"$out"
  fi
  [[ -s "$out" ]] || log "$bin printed no figure that this script reads"
}

for bench in "${benches[@]}"; do
  old_bin="$build_old/bin/$bench" new_bin="$build_new/bin/$bench"
  for b in "$old_bin" "$new_bin"; do
    [[ -x "$b" ]] || { log "no $b (is $bench a benchmark target of both revisions?)"; exit 1; }
  done
  : >"$tmp/$bench.all"
  for ((r = 1; r <= rounds; ++r)); do
    log "$bench round $r/$rounds: $short"
    run_once "$old_bin" "$tmp/o"
    log "$bench round $r/$rounds: $label_new"
    run_once "$new_bin" "$tmp/n"
    awk -F'\t' -v s=old '{ printf "%s\t%d\t%s\t%s\t%s\n", s, NR, $1, $2, $3 }' "$tmp/o" >>"$tmp/$bench.all"
    awk -F'\t' -v s=new '{ printf "%s\t%d\t%s\t%s\t%s\n", s, NR, $1, $2, $3 }' "$tmp/n" >>"$tmp/$bench.all"
  done
  [[ -s "$tmp/$bench.all" ]] || { log "neither build of $bench printed a figure"; exit 1; }
  echo
  echo "$bench: $short against $label_new, $rounds alternating rounds, $statistic of each figure"
  awk -F'\t' -v old="$short" -v new="$label_new" -v statistic="$statistic" '
    function median(list,   n, a, i, j, t) {
      n = split(list, a, " ")
      for (i = 2; i <= n; ++i) { t = a[i] + 0; for (j = i - 1; j >= 1 && a[j] + 0 > t; --j) a[j + 1] = a[j]; a[j + 1] = t }
      if (statistic == "best") return a[1]
      return n % 2 ? a[(n + 1) / 2] : 0.5 * (a[n / 2] + a[n / 2 + 1])
    }
    {
      key = $3
      if (!(key in order)) { order[key] = ++count; names[count] = key }
      vals[$1, key] = vals[$1, key] " " $4; unit[key] = $5
    }
    END {
      printf "  %-78s %14s %14s %9s\n", "figure (unit)", old, new, old "/" new
      for (c = 1; c <= count; ++c) {
        k = names[c]
        o = (("old", k) in vals) ? median(vals["old", k]) : ""
        n = (("new", k) in vals) ? median(vals["new", k]) : ""
        ratio = (o != "" && n != "" && n + 0 != 0) ? sprintf("%8.2fx", o / n) : "        -"
        printf "  %-78s %14s %14s %9s\n", unit[k] == "" ? k : k " (" unit[k] ")", o == "" ? "-" : sprintf("%.4g", o),
               n == "" ? "-" : sprintf("%.4g", n), ratio
      }
    }' "$tmp/$bench.all"
done
