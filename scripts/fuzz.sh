#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan+UBSan) in build-asan/, the tree
# scripts/sanitize.sh builds (scripts/configure-sanitized.sh), replays the
# regression inputs, then fuzzes each target for a bounded time. Fails on any
# crash, leak, timeout or out-of-memory; prints the executions per target.
#   PV_FUZZ_SECONDS   seconds per target (default: PV_FUZZ_TOTAL_SECONDS shared out)
#   PV_FUZZ_TOTAL_SECONDS  the whole campaign's fuzzing time (default 70: 10 s a
#                     target, so the whole test run stays under 20 minutes)
#   PV_FUZZ_TARGETS   space-separated subset (default: all seven)
#   PV_FUZZ_JOBS      build parallelism (default 2)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build="$root/build-asan"
jobs=${PV_FUZZ_JOBS:-2}
read -r -a targets <<< "${PV_FUZZ_TARGETS:-scene_json mesh_obj mesh_ply mesh_stl mesh_off cli_args pipeline}"
secs=${PV_FUZZ_SECONDS:-$(( ${PV_FUZZ_TOTAL_SECONDS:-70} / ${#targets[@]} ))}

"$root/scripts/configure-sanitized.sh" "$build"
cmake --build "$build" -j"$jobs" --target "${targets[@]/#/fuzz_}"

export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
summary=""
for t in "${targets[@]}"; do
  bin="$build/tests/fuzz/fuzz_$t"
  seeds="$root/tests/fuzz/corpus/$t"
  regress="$root/tests/fuzz/regressions/$t"
  work="$build/corpus/$t"
  art="$build/artifacts/$t"
  mkdir -p "$work" "$art"
  dict=()
  [ -f "$root/tests/fuzz/$t.dict" ] && dict=(-dict="$root/tests/fuzz/$t.dict")
  # Every past finding must stay fixed.
  mapfile -t old < <(find "$regress" -type f ! -name '.*' 2>/dev/null | sort)
  if [ "${#old[@]}" -gt 0 ] && ! "$bin" -timeout=10 -rss_limit_mb=2048 "${old[@]}" > "$build/$t.replay.log" 2>&1; then
    echo "FAIL $t: a regression input fails again:"; tail -30 "$build/$t.replay.log"; status=1; continue
  fi
  log="$build/$t.log"
  if "$bin" "${dict[@]}" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
       -print_final_stats=1 -artifact_prefix="$art/" "$work" "$seeds" > "$log" 2>&1; then
    execs=$(grep -m1 'stat::number_of_executed_units' "$log" | awk '{print $2}')
    summary+=$(printf '%-12s %10s executions in %ss, %d regression inputs replayed\n' "$t" "${execs:-?}" "$secs" "${#old[@]}")$'\n'
  else
    echo "FAIL $t (artifacts in $art; copy them to tests/fuzz/regressions/$t/ once fixed):"
    grep -E 'ERROR|SUMMARY|runtime error|Test unit written' "$log" | head -20 || tail -30 "$log"
    status=1
  fi
done
printf '%s' "$summary"
exit $status
