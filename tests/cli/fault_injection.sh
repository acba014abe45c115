#!/usr/bin/env bash
# The output contract (docs/outputs.md) under faults: a run killed at any point leaves the old result or
# the new one, never a mixture, and the next run recovers without losing a file of the user's; two runs
# into one output at once never share it; outputs that are links, FIFOs or devices are refused.
# Usage: fault_injection.sh FOVX
set -u
fovx="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
cases=0
fail() { echo "FAIL: $1"; failures=$((failures + 1)); }

# Two references: the old dataset (2 scans) and the new one (all of meadow-short), and the user's note.
"$fovx" simulate meadow-short -o "$tmp/old" --scans 2 -q > /dev/null || { echo "simulate failed"; exit 1; }
"$fovx" simulate meadow-short -o "$tmp/new" -q > /dev/null || { echo "simulate failed"; exit 1; }
same() { diff -r -q "$1" "$2" > /dev/null 2>&1; }
# Whether the note of the user's is in the directory or in the old directory a killed swap left aside.
note_kept() { [ "$(cat "$tmp/d/notes.txt" 2>/dev/null || cat "$tmp/.d.fovx-replaced/notes.txt" 2>/dev/null)" = "mine" ]; }

# Kills at points spread over the run (the points differ from machine to machine; what must hold does not).
for delay in 0.02 0.05 0.1 0.2 0.3 0.4 0.5 0.6 0.8 1.0 1.2 1.5; do
  cases=$((cases + 1))
  rm -rf "$tmp/d" "$tmp"/.d.*
  cp -r "$tmp/old" "$tmp/d"
  echo "mine" > "$tmp/d/notes.txt"
  "$fovx" simulate meadow-short -o "$tmp/d" -q > /dev/null 2>&1 &
  pid=$!
  sleep "$delay"
  kill -KILL "$pid" 2> /dev/null
  wait "$pid" 2> /dev/null
  note_kept || { fail "killed after ${delay} s: the user's note is gone"; continue; }
  if [ -d "$tmp/d" ]; then
    mv "$tmp/d/notes.txt" "$tmp/notes.txt.aside" 2> /dev/null
    same "$tmp/d" "$tmp/old" || same "$tmp/d" "$tmp/new" || { fail "killed after ${delay} s: neither the old dataset nor the new"; continue; }
    mv "$tmp/notes.txt.aside" "$tmp/d/notes.txt" 2> /dev/null
  fi
  # The next run recovers: the new dataset, the note beside it, nothing of fovx's left around it.
  "$fovx" simulate meadow-short -o "$tmp/d" -q > /dev/null 2>&1 || { fail "after a kill at ${delay} s the next run failed"; continue; }
  [ "$(cat "$tmp/d/notes.txt" 2>/dev/null)" = "mine" ] || { fail "after a kill at ${delay} s the next run lost the note"; continue; }
  rm "$tmp/d/notes.txt"
  same "$tmp/d" "$tmp/new" || { fail "after a kill at ${delay} s the next run's dataset differs"; continue; }
  [ -z "$(ls -A "$tmp" | grep '^\.d\.')" ] || { fail "after a kill at ${delay} s: left $(ls -A "$tmp" | grep '^\.d\.')"; continue; }
  echo "ok: simulate killed after ${delay} s"
done

# A validation killed at any point: its directory is a complete result (every entry its marker lists
# exists) or the old one, and the next run recovers.
"$fovx" validate "$tmp/new" -o "$tmp/v" -q > /dev/null 2>&1
complete_result() {  # every entry .fovx-result.json lists exists
  /usr/bin/python3 - "$1" <<'PY'
import json, os, sys
d = sys.argv[1]
marker = json.load(open(os.path.join(d, ".fovx-result.json")))
sys.exit(0 if marker["complete"] and all(os.path.exists(os.path.join(d, e)) for e in marker["entries"]) else 1)
PY
}
for delay in 0.3 1 2 3; do
  cases=$((cases + 1))
  echo "mine" > "$tmp/v/notes.txt"
  "$fovx" validate "$tmp/new" -o "$tmp/v" -q > /dev/null 2>&1 &
  pid=$!
  sleep "$delay"
  kill -KILL "$pid" 2> /dev/null
  wait "$pid" 2> /dev/null
  if [ -d "$tmp/v" ] && ! complete_result "$tmp/v"; then fail "validate killed after ${delay} s: an incomplete result"; continue; fi
  "$fovx" validate "$tmp/new" -o "$tmp/v" -q > /dev/null 2>&1
  [ $? -le 1 ] || { fail "after a kill at ${delay} s the next validate failed"; continue; }
  [ "$(cat "$tmp/v/notes.txt" 2>/dev/null)" = "mine" ] && complete_result "$tmp/v" &&
    [ -z "$(ls -A "$tmp" | grep '^\.v\.')" ] || { fail "after a kill at ${delay} s the next validate lost the note or left files"; continue; }
  echo "ok: validate killed after ${delay} s"
done

# Two runs at once into one output: one is refused at once, the other's result is whole.
cases=$((cases + 1))
rm -rf "$tmp/d"
"$fovx" simulate meadow-short -o "$tmp/d" -q > "$tmp/first.log" 2>&1 &
first=$!
sleep 0.2
"$fovx" simulate meadow-short -o "$tmp/d" -q > "$tmp/second.log" 2>&1
second=$?
wait "$first"
first_status=$?
if [ "$first_status" -ne 0 ] || [ "$second" -ne 2 ] || ! grep -q "is being written by another fovx run" "$tmp/second.log" ||
   ! same "$tmp/d" "$tmp/new"; then
  fail "two runs at once: first exit $first_status, second exit $second: $(cat "$tmp/second.log")"
else
  echo "ok: two runs at once: the second is refused, the first's dataset is whole"
fi

# Outputs that are links, FIFOs or devices are refused, and stay what they were.
cases=$((cases + 1))
ln -s "$tmp/new" "$tmp/link_dir"
ln -s "$tmp/new/manifest.json" "$tmp/link.json"
mkfifo "$tmp/pipe.bt"
refused=0
"$fovx" simulate meadow-short -o "$tmp/link_dir" -q > /dev/null 2>&1; [ $? -eq 2 ] && refused=$((refused + 1))
"$fovx" validate "$tmp/new" -o "$tmp/link_dir" -q > /dev/null 2>&1; [ $? -eq 2 ] && refused=$((refused + 1))
"$fovx" map "$tmp/new" -o "$tmp/pipe.bt" -q > /dev/null 2>&1; [ $? -eq 2 ] && refused=$((refused + 1))
"$fovx" calibrate "$tmp/new" -o "$tmp/link.json" > /dev/null 2>&1; [ $? -eq 2 ] && refused=$((refused + 1))
"$fovx" export-bag "$tmp/new" -o /dev/null -q > /dev/null 2>&1; [ $? -eq 2 ] && refused=$((refused + 1))
if [ "$refused" -ne 5 ] || [ ! -L "$tmp/link_dir" ] || [ ! -L "$tmp/link.json" ] || [ ! -p "$tmp/pipe.bt" ] || [ ! -c /dev/null ] ||
   ! same "$tmp/new" "$tmp/d"; then
  fail "links, FIFOs and devices: $refused of 5 refused"
else
  echo "ok: links, FIFOs and devices: 5 of 5 refused, each left as it was"
fi

# A full file system, as a write sees it: a limit on the size of any file (ulimit -f, SIGXFSZ ignored)
# makes a write fail with EFBIG partway, as ENOSPC would (mounting a small file system needs privileges
# CI may not have). Each run fails naming a file, the old result stays as it was, and nothing of the
# failed run is left beside it.
full_disk() {  # full_disk KIB COMMAND...: the command with files limited to KIB KiB
  local kib=$1
  shift
  (trap '' XFSZ; ulimit -f "$kib"; "$fovx" "$@")
}
leftovers() { ls -A "$tmp" | grep -E '^\.(d|v)\.|\.partial' ; ls -A "$tmp/maps" 2> /dev/null | grep -E '\.partial'; }
rm -rf "$tmp/d" "$tmp/v" "$tmp"/.d.* "$tmp"/.v.*
cp -r "$tmp/old" "$tmp/d"
"$fovx" validate "$tmp/old" -o "$tmp/v" -q > /dev/null 2>&1
cp -r "$tmp/v" "$tmp/v_before"
mkdir -p "$tmp/maps"
"$fovx" map "$tmp/old" -o "$tmp/maps/m.bt" -q > /dev/null 2>&1
cp "$tmp/maps/m.bt" "$tmp/m_before.bt" && cp "$tmp/maps/m.json" "$tmp/m_before.json"
for run in simulate validate map; do
  cases=$((cases + 1))
  case $run in
    simulate) said=$(full_disk 64 simulate meadow-short -o "$tmp/d" -q 2>&1 > /dev/null) ;;
    validate) said=$(full_disk 4 validate "$tmp/new" -o "$tmp/v" -q 2>&1 > /dev/null) ;;
    map) said=$(full_disk 4 map "$tmp/new" -o "$tmp/maps/m.bt" -q 2>&1 > /dev/null) ;;
  esac
  status=$?
  kept=yes
  case $run in
    simulate) same "$tmp/d" "$tmp/old" || kept=no ;;
    validate) same "$tmp/v" "$tmp/v_before" || kept=no ;;
    map) cmp -s "$tmp/maps/m.bt" "$tmp/m_before.bt" && cmp -s "$tmp/maps/m.json" "$tmp/m_before.json" || kept=no ;;
  esac
  left=$(leftovers)
  # The file is named as it is in the result, not by the staging directory the user never sees.
  if [ "$status" -eq 0 ] || [[ "$said" != *"$tmp/"* ]] || [[ "$said" == *fovx-partial* ]] || [ "$kept" != yes ] || [ -n "$left" ]; then
    fail "$run on a full file system: exit $status, old result kept: $kept, left: ${left:-nothing}: $said"
  else
    echo "ok: $run on a full file system: exit $status, the old result kept, nothing left: $(printf '%s' "$said" | head -1)"
  fi
done

echo "$((cases - failures)) of $cases passed, $failures failed"
[ "$failures" -eq 0 ]
