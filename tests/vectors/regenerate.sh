#!/usr/bin/env bash
# Every committed vector file is what its generator (named in its header) prints today, byte for byte or,
# where numpy's CPU-dependent SIMD kernels change the last bits, number for number within 32 ulps
# (same_vectors.py): a vector edited by hand, or a generator changed without regenerating its file, fails here. Skipped
# (exit 77, counted by ctest) when the generators' Python packages are not installed.
# Debian's /usr/bin/python3 runs them: its python3-* packages are the oracles.
# Usage: regenerate.sh PROJECT_ROOT
set -uo pipefail
root="$1"
cd "$root" || exit 1
if ! /usr/bin/python3 -c "import numpy, scipy, cv2, shapely" 2>/dev/null; then
  echo "SKIP: the vector generators need python3-numpy, -scipy, -opencv and -shapely (tools/setup-deps --python-tools)"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0 files=0
for file in fixtures/vectors/*.jsonl; do
  files=$((files + 1))
  generator=$(head -n 1 "$file" | /usr/bin/python3 -c "import json, sys; print(json.load(sys.stdin)['header']['generator'])")
  if [ ! -f "$generator" ]; then
    echo "FAIL: $file names the generator '$generator', which does not exist"; failures=$((failures + 1)); continue
  fi
  if ! /usr/bin/python3 "$generator" > "$work/out.jsonl" 2> "$work/err"; then
    echo "FAIL: $generator failed:"; cat "$work/err"; failures=$((failures + 1)); continue
  fi
  if cmp -s "$work/out.jsonl" "$file"; then
    echo "ok: $file = python3 $generator"
  elif /usr/bin/python3 tests/vectors/same_vectors.py "$file" "$work/out.jsonl" > "$work/difference"; then
    echo "ok: $file = python3 $generator, within 32 ulps (this CPU's numpy kernels)"
  else
    echo "FAIL: $file differs from what $generator prints: $(cat "$work/difference"); regenerate it with"
    echo "      python3 $generator > $file"
    failures=$((failures + 1))
  fi
done
echo "$((files - failures)) of $files vector files regenerate"
[ "$failures" -eq 0 ]
