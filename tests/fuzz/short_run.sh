#!/usr/bin/env bash
# One fuzz target's short run under ctest: first every committed input (the seeds and the regression
# inputs of fixtures/fuzz/TARGET/) once, then SECONDS of fuzzing from them into a scratch corpus, so
# that the committed corpus is never written. Fails on a crash, a leak, a timeout (10 s for one input)
# or an out-of-memory (2 GiB); the input that did it is kept in ARTIFACT_DIR and named.
# Usage: short_run.sh HARNESS CORPUS_DIR SECONDS ARTIFACT_DIR
set -uo pipefail
harness="$1" corpus="$2" seconds="$3" artifacts="$4"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$artifacts" "$work/corpus"
# A fixed seed: the same mutations in the same order every run (how many depends on the machine's speed).
limits=(-seed=1 -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$artifacts/")
for pass in committed fuzzing; do
  if [ "$pass" = committed ]; then
    # As files, not as a directory: libFuzzer writes reduced inputs into a corpus directory it is given first.
    "$harness" "${limits[@]}" "$corpus"/* > "$work/log" 2>&1
  else
    "$harness" "${limits[@]}" -max_total_time="$seconds" -print_final_stats=1 "$work/corpus" "$corpus" > "$work/log" 2>&1
  fi
  rc=$?
  [ "$pass" = committed ] && echo "committed: $(grep -c '^Executed' "$work/log") inputs replayed"
  grep -E "^stat::number_of_executed_units|ERROR|SUMMARY|Test unit written" "$work/log" | sed "s/^/$pass: /"
  if [ "$rc" -ne 0 ]; then
    tail -n 60 "$work/log"
    exit "$rc"
  fi
done
