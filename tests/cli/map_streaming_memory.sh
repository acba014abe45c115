#!/usr/bin/env bash
# `fovx map` streams: mapping twice the flight must not raise its peak resident memory by more
# than 20 %. meadow's first 160 and 320 scans (4 and 8 s); a map that held the dataset's readings, rays
# and truth grew by 28 % here (73 to 93 MiB), one that streams by 3 %. The peak is the one `fovx map`
# writes into its summary (peak_rss_mib, getrusage's ru_maxrss when the summary is written).
# Release build only: the sanitizers' quarantine keeps freed memory and grows with the work done.
# Usage: map_streaming_memory.sh FOVX WORK_DIR
set -euo pipefail
fovx=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
peak_of() {
  local scans=$1
  "$fovx" simulate meadow --scans "$scans" -q -o "$work/meadow$scans" > "$work/simulate$scans.log" 2>&1 ||
    { cat "$work/simulate$scans.log" >&2; exit 1; }
  "$fovx" map "$work/meadow$scans" -q -o "$work/map$scans.bt" > "$work/map$scans.log" 2>&1 ||
    { cat "$work/map$scans.log" >&2; exit 1; }
  grep -q "\"scans\": $scans," "$work/map$scans.json" || { echo "FAILED: map$scans.json does not map $scans scans" >&2; exit 1; }
  sed -n 's/.*"peak_rss_mib": \([0-9.]*\).*/\1/p' "$work/map$scans.json"
}
short=$(peak_of 160)
long=$(peak_of 320)
[[ -n $short && -n $long ]] || { echo "FAILED: no peak_rss_mib in the summaries"; exit 1; }
echo "peak RSS: 160 scans $short MiB, 320 scans $long MiB"
awk -v s="$short" -v l="$long" 'BEGIN { r = l / s; printf "ratio %.3f (at most 1.2)\n", r; exit !(r <= 1.2) }' ||
  { echo "FAILED: twice the flight raised the peak by more than 20 %"; exit 1; }
