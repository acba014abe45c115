#!/usr/bin/env bash
# The CLI's bad-input behaviour: every case must exit non-zero with a one-line message naming the problem.
set -u
fovx="$1"
data="$2"
failures=0
cases=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

expect_failure() {  # expect_failure DESCRIPTION EXPECTED_TEXT STDIN ARGS...
  local description="$1" expected="$2" input="$3"
  cases=$((cases + 1))
  shift 3
  local stderr status
  stderr=$(printf '%s' "$input" | "$fovx" "$@" 2>&1 >/dev/null)
  status=$?
  if [ "$status" -eq 0 ]; then
    echo "FAIL: $description: exited 0"; failures=$((failures + 1)); return
  fi
  if [ "$(printf '%s\n' "$stderr" | wc -l)" -ne 1 ] || [[ "$stderr" != *"$expected"* ]]; then
    echo "FAIL: $description: expected one line containing '$expected', got: $stderr"; failures=$((failures + 1)); return
  fi
  echo "ok: $description: $stderr"
}

angles='{"phi_rad": 0, "theta_rad": 0, "psi_rad": 0}'
expect_failure "a mistyped command" "unknown command 'mapp' (the commands: demo, eval" "" mapp x
expect_failure "unknown ID" "unknown spec ID 'EQ-9.99'" "$angles" eval EQ-9.99
expect_failure "unknown ID, with nothing on stdin" "fovx eval NOPE: unknown spec ID 'NOPE'" "" eval NOPE
expect_failure "missing input" "missing input 'psi_rad'" '{"phi_rad": 0, "theta_rad": 0}' eval EQ-2.4
expect_failure "extra input" "unexpected input 'chi_rad'" '{"phi_rad": 0, "theta_rad": 0, "psi_rad": 0, "chi_rad": 0}' eval EQ-2.4
expect_failure "malformed JSON" "not one valid JSON object" '{"phi_rad": 0,' eval EQ-2.4
expect_failure "NaN angle" "argument 'theta_rad'" '{"phi_rad": 0, "theta_rad": "NaN", "psi_rad": 0}' eval EQ-2.4
expect_failure "latitude beyond 90" "argument 'lat_deg'" '{"lat0_deg": 0, "lon0_deg": 0, "h0_m": 0, "lat_deg": 91, "lon_deg": 0, "h_m": 0}' eval ALG-ned-from-geodetic
expect_failure "matrix of wrong shape" "must be a 3x3 array" '{"R_b_from_s": [[1, 0], [0, 1]]}' eval ALG-euler-from-rotation

cases=$((cases + 1))
output=$("$fovx" eval EQ-2.4 <<<"$angles")
if [ "$output" != '{"R_b_from_s":[[1.0,0.0,0.0],[0.0,1.0,0.0],[0.0,0.0,1.0]],"R_printed":[[1.0,0.0,0.0],[0.0,1.0,0.0],[0.0,0.0,1.0]]}' ]; then
  echo "FAIL: eval EQ-2.4 at zero angles printed: $output"; failures=$((failures + 1))
fi

expect_failure "batch line out of domain" "stdin line 2: rejected: argument 'beam_diameter_m'" \
  $'{"beam_diameter_m": 1}\n{"beam_diameter_m": -2}\n' eval --jsonl EQ-2.21
cases=$((cases + 1))
batch=$(printf '{"beam_diameter_m": 2}\n\n{"beam_diameter_m": 0}\n' | "$fovx" eval --jsonl EQ-2.21)
if [ "$batch" != $'{"spot_area_m2":3.141592653589793}\n{"spot_area_m2":0.0}' ]; then
  echo "FAIL: eval --jsonl printed: $batch"; failures=$((failures + 1))
fi

cases=$((cases + 1))
batch=$(printf '{"beam_diameter_m": -1}\n{"beam_diameter_m": 2}\n{"beam_width_m": 2}\n\n{"beam_diameter_m": 0}\n' |
        "$fovx" eval --jsonl --keep-going EQ-2.21 2>"$tmp/keep_going.err")
status=$?
reports=$(cat "$tmp/keep_going.err")
if [ $status -ne 2 ] || [ "$batch" != $'{"spot_area_m2":3.141592653589793}\n{"spot_area_m2":0.0}' ] ||
   [[ "$reports" != *"stdin line 1: rejected: argument 'beam_diameter_m'"*"stdin line 3: missing input 'beam_diameter_m'"* ]]; then
  echo "FAIL: eval --jsonl --keep-going (status $status) printed: $batch / $reports"; failures=$((failures + 1))
fi
cases=$((cases + 1))
reports=$(echo '{"beam_diameter_m": 1}' | "$fovx" eval --keep-going EQ-2.21 2>&1 >/dev/null)
status=$?
if [ $status -ne 2 ] || [[ "$reports" != *"--keep-going requires --jsonl"* ]]; then
  echo "FAIL: eval --keep-going without --jsonl (status $status): $reports"; failures=$((failures + 1))
fi

# A result on standard output that could not be written is a failed run: /dev/full refuses
# every write with ENOSPC.
root="$data/../.."
full_disk() {  # full_disk DESCRIPTION STDIN ARGS...
  local description="$1" input="$2"
  shift 2
  cases=$((cases + 1))
  local report status
  report=$(printf '%s' "$input" | "$fovx" "$@" 2>&1 >/dev/full)
  status=$?
  if [ "$status" -eq 0 ] || [[ "$report" != *"writing to standard output failed"* ]]; then
    echo "FAIL: $description to a full disk: exit $status, $report"; failures=$((failures + 1))
  fi
}
full_disk "eval --list" "" eval --list
full_disk "eval" '{"beam_diameter_m": 1}' eval EQ-2.21
full_disk "conform" "" conform "$root/fixtures/vectors/2.3-sensors.jsonl"
full_disk "trace" "" trace --root "$root"
full_disk "--version" "" --version

expect_failure "edges: unreadable image" "cannot read an image from" "" edges "$data/no_such_image.png" -o "$tmp/x.png"
expect_failure "edges: half a manual threshold pair" "give both --low and --high" "" edges "$data/step_and_disc_64x48.png" -o "$tmp/x.png" --low 5
cases=$((cases + 1))
summary=$("$fovx" edges "$data/step_and_disc_64x48.png" -o "$tmp/edges.png" --stages "$tmp/stages")
if [ $? -ne 0 ] || [[ "$summary" != "T_l = "*"wrote $tmp/edges.png"* ]] || [ ! -s "$tmp/edges.png" ] || [ ! -s "$tmp/stages/7_threshold_histogram.png" ]; then
  echo "FAIL: fovx edges on a small image: $summary"; failures=$((failures + 1))
fi

cases=$((cases + 1))
report=$("$fovx" conform "$data/vectors-bad/mixed.jsonl")
status=$?
if [ "$status" -eq 0 ] || [[ "$report" != *"mixed.jsonl:4: malformed vector"* ]] || [[ "$(tail -n 1 <<<"$report")" != "1 passed, 8 failed" ]]; then
  echo "FAIL: conform on a bad file: status $status, report: $report"; failures=$((failures + 1))
fi

expect_failure "simulate: unknown scenario" "nosuch.json: cannot be read" "" simulate nosuch -o "$tmp/sim"
printf '{\n  "scenario": "x",\n  "description": "y",\n  "variant_of": "meadow",\n  "scans": 0\n}\n' > "$tmp/zero.json"
expect_failure "simulate: a variant of no scans" "zero.json:5: field 'scans': must lie in [1, 1000000]" "" simulate "$tmp/zero.json" -o "$tmp/sim"
expect_failure "simulate: a picture frame beyond the last" "argument 'picture_frame': must lie in [0, 9)" "" simulate meadow-short -o "$tmp/sim" --picture-frame 9
expect_failure "dataset check: no such directory" "is not a directory" "" dataset check "$tmp/none"
cases=$((cases + 1))
summary=$("$fovx" simulate meadow-short -o "$tmp/meadow" --seed 3 2>&1)
if [ $? -ne 0 ] || [[ "$summary" != *"simulated meadow-short (seed 3)"*"12 scans"*"$tmp/meadow: ok"* ]]; then
  echo "FAIL: fovx simulate meadow-short: $summary"; failures=$((failures + 1))
fi
sed -i '3s/^0,0,/0,zero,/' "$tmp/meadow/laser/scans.csv"
expect_failure "dataset check: a damaged scan" "scans.csv:3: field 't_start_s': 'zero' is not a number" "" dataset check "$tmp/meadow"
# A consuming command refuses a dataset whose check fails (map used to map it and exit 0), naming every
# problem; --skip-bad-rows goes on with the rest and counts what it skipped.
for command in "map $tmp/meadow -o $tmp/damaged.bt" "fuse $tmp/meadow -o $tmp/damaged_fuse --all" \
               "validate $tmp/meadow -o $tmp/damaged_validation" "calibrate $tmp/meadow -o $tmp/damaged.json"; do
  cases=$((cases + 1))
  # shellcheck disable=SC2086
  refusal=$("$fovx" $command 2>&1 >/dev/null)
  status=$?
  if [ "$status" -eq 0 ] || [[ "$refusal" != *"scans.csv:3: field 't_start_s'"*"the dataset check found 1 problem (above)"*"--skip-bad-rows"* ]] ||
     [ -e "$tmp/damaged.bt" ] || [ -e "$tmp/damaged.json" ]; then
    echo "FAIL: ${command%% *} on a damaged dataset: exit $status: $refusal"; failures=$((failures + 1))
  else
    echo "ok: ${command%% *} refuses a damaged dataset"
  fi
done
cases=$((cases + 1))
skipped=$("$fovx" map "$tmp/meadow" -o "$tmp/damaged.bt" --skip-bad-rows 2>&1 >/dev/null)
if [ $? -ne 0 ] || [[ "$skipped" != *"1 problem; skipped 1 row, using the rest (--skip-bad-rows)"* ]] || [ ! -s "$tmp/damaged.bt" ]; then
  echo "FAIL: map --skip-bad-rows: $skipped"; failures=$((failures + 1))
fi

# A frame image the dataset check would refuse (16 bits) is refused by every command that reads it, named,
# instead of being converted (they exited 0 with "0 snapshots").
"$fovx" simulate meadow-short -o "$tmp/grey16" -q > /dev/null 2>&1
image=$(ls "$tmp/grey16/camera/"*.png | head -1)
/usr/bin/python3 -c "import cv2, sys; cv2.imwrite(sys.argv[1], cv2.imread(sys.argv[1], cv2.IMREAD_UNCHANGED).astype('uint16') * 257)" "$image"
for command in "map $tmp/grey16 -o $tmp/grey16.bt --fusion" "fuse $tmp/grey16 -o $tmp/grey16_fuse --all" \
               "validate $tmp/grey16 -o $tmp/grey16_validation" "calibrate $tmp/grey16 -o $tmp/grey16.json"; do
  cases=$((cases + 1))
  # shellcheck disable=SC2086
  refusal=$("$fovx" $command 2>&1 >/dev/null)
  status=$?
  if [ "$status" -eq 0 ] || [[ "$refusal" != *"$image: is not 8-bit grey"* ]] || [ -e "$tmp/grey16.bt" ] || [ -e "$tmp/grey16.json" ]; then
    echo "FAIL: ${command%% *} on a 16-bit frame: exit $status: $refusal"; failures=$((failures + 1))
  fi
done

# --enu writes the same tree turned to z up (every node moved, none added): as many bytes, other bytes.
cases=$((cases + 1))
"$fovx" map "$tmp/meadow" -o "$tmp/enu.bt" --skip-bad-rows --enu > /dev/null 2>&1
if ! grep -q '"map_frame": "ENU: x east, y north, z up' "$tmp/enu.json" || ! grep -q '"map_frame": "o (NED)' "$tmp/damaged.json" ||
   [ "$(stat -c %s "$tmp/enu.bt")" != "$(stat -c %s "$tmp/damaged.bt")" ] || cmp -s "$tmp/enu.bt" "$tmp/damaged.bt"; then
  echo "FAIL: map --enu"; failures=$((failures + 1))
else
  echo "ok: map --enu writes the map turned to ENU and says so"
fi

# A map's summary, written last, records the map file it describes (size and zlib's CRC-32, recomputed here
# by Python's zlib); a map file of another run beside it (a run stopped between the two) is named by --view.
cases=$((cases + 1))
recorded=$(/usr/bin/python3 -c '
import json, os, sys, zlib
record = json.load(open(sys.argv[1]))["map_file"]
data = open(sys.argv[2], "rb").read()
print(record["name"] == os.path.basename(sys.argv[2]) and record["bytes"] == len(data) and record["crc32"] == "%08x" % zlib.crc32(data))
' "$tmp/enu.json" "$tmp/enu.bt")
clean_view=$("$fovx" map --view "$tmp/enu.bt" -o "$tmp/enu_view.png" 2>&1 >/dev/null)
cp "$tmp/damaged.bt" "$tmp/enu.bt"
mixed_view=$("$fovx" map --view "$tmp/enu.bt" -o "$tmp/enu_view.png" 2>&1 >/dev/null)
if [ "$recorded" != True ] || [ -n "$clean_view" ] || [[ "$mixed_view" != *"enu.json describes another enu.bt (its size or CRC-32 differ)"* ]]; then
  echo "FAIL: a map's summary and its file: recorded $recorded, view of the pair '$clean_view', of a mixed pair '$mixed_view'"
  failures=$((failures + 1))
else
  echo "ok: a map's summary records its file, and --view names a summary of another run"
fi

expect_failure "map: an unknown preset" "argument 'preset': 'D7' is none of plain" "" map "$tmp/sim" -o "$tmp/m.bt" --preset D7
expect_failure "map: a negative tolerance" "argument 'th_free': must be ≥ 0" "" map "$tmp/sim" -o "$tmp/m.bt" --integration C --th-free -1
expect_failure "map: no dataset" "give a dataset directory" "" map -o "$tmp/m.bt"
expect_failure "map --view: not a map" "is not an OctoMap map file" "" map --view "$tmp/zero.json" -o "$tmp/v.png"
"$fovx" simulate meadow-short -o "$tmp/sim" > /dev/null 2>&1
expect_failure "map: an output that its summary would overwrite" "argument 'output': must end in .bt or .ot" "" map "$tmp/sim" -o "$tmp/m.json"
mkdir -p "$tmp/occupied/m.png" "$tmp/occupied/f_laser.bt"
expect_failure "map: a directory in the place of its view" "m.png: cannot be written: it is a directory" "" map "$tmp/sim" -o "$tmp/occupied/m.bt"
expect_failure "map --fusion: a directory in the place of the laser-only map" "f_laser.bt: cannot be written: it is a directory" "" \
  map "$tmp/sim" -o "$tmp/occupied/f.bt" --fusion
cases=$((cases + 1))
if [ -e "$tmp/occupied/m.bt" ] || [ -e "$tmp/occupied/f.bt" ]; then
  echo "FAIL: a refused map left outputs behind"; failures=$((failures + 1))
fi
cp -r "$tmp/sim" "$tmp/no_navigation"
sed -i '3,$d' "$tmp/no_navigation/navigation.csv"
# -q: the scans are read and mapped, with progress, before it is known that none of them made a ray.
expect_failure "map: a dataset whose navigation holds no solution" "no reading makes a ray" "" map "$tmp/no_navigation" -q -o "$tmp/m.bt"
expect_failure "edges: an output that is a directory" "cannot be written: it is a directory" "" edges "$data/step_and_disc_64x48.png" -o "$tmp/occupied"
cases=$((cases + 1))
summary=$("$fovx" map "$tmp/sim" -o "$tmp/maps/short.bt" --preset C4 2>/dev/null)
if [ $? -ne 0 ] || [[ "$summary" != "mapped 12 scans"*"with C4 at 0.5 m"*"holes of"*"wrote $tmp/maps/short.bt"* ]] || [ ! -s "$tmp/maps/short.json" ] || [ ! -s "$tmp/maps/short.png" ]; then
  echo "FAIL: fovx map on meadow-short: $summary"; failures=$((failures + 1))
fi

"$fovx" simulate calib-target-short -o "$tmp/calib" > /dev/null 2>&1
expect_failure "calibrate: too few views" "only 4 views with the target in both sensors; 6 are needed" "" calibrate "$tmp/calib"
expect_failure "calibrate: not a dataset" "none: is not a directory" "" calibrate "$tmp/none"

expect_failure "fuse: no frame chosen" "give --frame N, --time T or --all" "" fuse "$tmp/sim" -o "$tmp/fused"
expect_failure "fuse: a frame beyond the last" "argument 'frame': must lie in [0, 9)" "" fuse "$tmp/sim" -o "$tmp/fused" --frame 9
expect_failure "fuse: not a dataset" "none: is not a directory" "" fuse "$tmp/none" -o "$tmp/fused" --all
expect_failure "trace: an unknown ID" "spec defines no entry 'EQ-9.99'" "" trace EQ-9.99
{ printf '# Octomap OcTree binary file\nid OcTree\nsize 100001\nres 0.5\ndata\n'; printf '\x03\x00%.0s' $(seq 100000); } > "$tmp/deep.bt"
expect_failure "map --view: a .bt deeper than a tree" "an inner node at depth 16" "" map --view "$tmp/deep.bt" -o "$tmp/deep.png"
for res in 1e50 1e-300 nan; do
  printf '# Octomap OcTree binary file\nid OcTree\nsize 1\nres %s\ndata\n\x00\x00' "$res" > "$tmp/res.bt"
  expect_failure "map --view: a .bt of resolution $res" "field 'res'" "" map --view "$tmp/res.bt" -o "$tmp/res.png"
done
expect_failure "trace: an equation without an entry" "eq. 4.15 has no entry of its own; see ERR-4.1" "" trace '(4.15)'
expect_failure "trace: a missing seed" "--seed $tmp/none.txt is not a readable file" "" trace EQ-2.20 --seed "$tmp/none.txt"
expect_failure "validate: not a dataset" "none: is not a directory" "" validate "$tmp/none" -o "$tmp/validation"
expect_failure "validate: a camera step of 0" "argument 'camera_step': must be at least 1" "" validate "$tmp/sim" -o "$tmp/validation" --camera-step 0
expect_failure "validate: a tree of height 17" "argument 'tree_height': must lie in [1, 16]" "" validate "$tmp/sim" -o "$tmp/validation" --tree-height 17
cp -r "$tmp/sim" "$tmp/no_range"
rm -r "$tmp/no_range/truth/range"
expect_failure "fuse: no true range image" "truth/range/000003.png: is missing" "" fuse "$tmp/no_range" -o "$tmp/fused" --frame 3
cp -r "$tmp/sim" "$tmp/no_frames"
sed -i '3,$d' "$tmp/no_frames/camera/frames.csv" "$tmp/no_frames/truth/exposure_poses.csv"
expect_failure "fuse: a dataset without camera frames" "has no camera frame" "" fuse "$tmp/no_frames" -o "$tmp/fused" --all
cases=$((cases + 1))
summary=$("$fovx" fuse "$tmp/sim" -o "$tmp/fused" --all --time 0.2 2>/dev/null)
if [ $? -ne 0 ] || [[ "$summary" != "frame 6 (t_c = 0.213 s): made"*"frames: 9, made 8, no_scan 1"*"over all frames: coverage"* ]] ||
   [ "$(wc -l < "$tmp/fused/frames.jsonl")" -ne 9 ] || awk -F, 'NF != 10 { bad = 1 } END { exit !bad }' "$tmp/fused/truth_comparison.csv" || grep -q -w -i "nan\|inf\|infinity" "$tmp/fused/frames.jsonl" "$tmp/fused/frame_000006.json" ||
   [ ! -s "$tmp/fused/frame_000006_range.png" ] || [ ! -s "$tmp/fused/frame_000006_range_error.png" ]; then
  echo "FAIL: fovx fuse on meadow-short: $summary"; failures=$((failures + 1))
fi

expect_failure "map --fusion: a negative step" "argument 'fusion_step'" "" map "$tmp/sim" -o "$tmp/f.bt" --fusion --fusion-step -0.1
expect_failure "map --fusion: Z_min of 0" "argument 'z_min'" "" map "$tmp/sim" -o "$tmp/f.bt" --fusion --z-min 0
expect_failure "map --fusion: an unknown combination" "argument 'combination': must be product or minimum" "" map "$tmp/sim" -o "$tmp/f.bt" --fusion --combination sum
expect_failure "map --fusion: an unknown point rule" "argument 'point_rule': must be plain, C or keep" "" map "$tmp/sim" -o "$tmp/f.bt" --fusion --point-rule A
expect_failure "map --fusion: an unknown snapshot weight" "argument 'snapshot_weight': must be point or cell" "" map "$tmp/sim" -o "$tmp/f.bt" --fusion --snapshot-weight mean
# The variant names itself in the summary; the printed weight's summary is as it always was.
cases=$((cases + 1))
if ! "$fovx" map "$tmp/sim" -o "$tmp/weight_cell.bt" --fusion --snapshot-weight cell -q > /dev/null ||
   ! "$fovx" map "$tmp/sim" -o "$tmp/weight_point.bt" --fusion -q > /dev/null ||
   ! grep -q '"snapshot_weight": *"cell"' "$tmp/weight_cell.json" || grep -q snapshot_weight "$tmp/weight_point.json"; then
  echo "FAIL: map --fusion --snapshot-weight: the summaries do not name the weight as docs/fusion.md says"; failures=$((failures + 1))
fi
expect_failure "map --fusion: rule C on a plain map" "C needs the map's approach C" "" map "$tmp/sim" -o "$tmp/f.bt" --fusion --preset plain
expect_failure "map --fusion: not a dataset" "none: is not a directory" "" map "$tmp/none" -o "$tmp/f.bt" --fusion
# A scan whose time lies far from the navigation's: extrapolated, its rays leave the OcTree. The row is
# named (before: "argument 'origin' lies 2e9 cells ... from the origin", no file, no line).
cp -r "$tmp/sim" "$tmp/far_time"
sed -i '$s/^\([0-9]*\),[^,]*,/\1,1000000,/' "$tmp/far_time/laser/scans.csv"
far_row="far_time/laser/scans.csv:$(wc -l < "$tmp/far_time/laser/scans.csv"): scan 11 (t_start_s 1000000) has rays"
expect_failure "map: a scan time far from the navigation" "$far_row" "" map "$tmp/far_time" -o "$tmp/far.bt" -q
expect_failure "map --fusion: a scan time far from the navigation" "$far_row" "" map "$tmp/far_time" -o "$tmp/far.bt" --fusion -q
expect_failure "validate: a scan time far from the navigation" "$far_row" "" validate "$tmp/far_time" -o "$tmp/far_v" -q
expect_failure "map --fusion: Z_max,F NaN" "argument 'z_max_f': must be finite" "" map "$tmp/sim" -o "$tmp/f.bt" --fusion --z-max-f nan
expect_failure "map --fusion: Z_max,F 0" "argument 'z_max_f': must be > 0" "" map "$tmp/sim" -o "$tmp/f.bt" --fusion --z-max-f 0
expect_failure "fuse: Z_max,F negative" "argument 'z_max_f': must be > 0" "" fuse "$tmp/sim" -o "$tmp/fz" --all --z-max-f -1
cases=$((cases + 1))
summary=$("$fovx" map "$tmp/sim" -o "$tmp/fused_map/f.bt" --fusion 2>/dev/null)
# The one infinity the record may hold is Z_max,F of Table 4.2, spelt as the conformance protocol spells it.
if [ $? -ne 0 ] || [[ "$summary" != "fused "*" scans and 9 frames (8 snapshots): "*"approximated points"* ]] ||
   ! grep -q '"z_max_f_m": "Infinity"' "$tmp/fused_map/f.json" ||
   grep -v '"z_max_f_m": "Infinity"' "$tmp/fused_map/f.json" | grep -q -w -i "nan\|inf\|infinity" ||
   [ ! -s "$tmp/fused_map/f_laser.bt" ] || [ ! -s "$tmp/fused_map/f_added.png" ]; then
  echo "FAIL: fovx map --fusion on meadow-short: $summary"; failures=$((failures + 1))
fi
# The bypass end to end: without camera frames the fused map is the laser-only map, byte for byte.
cases=$((cases + 1))
if ! "$fovx" map "$tmp/no_frames" -o "$tmp/fused_map/none.bt" --fusion > /dev/null 2>&1 ||
   ! cmp -s "$tmp/fused_map/none.bt" "$tmp/fused_map/none_laser.bt"; then
  echo "FAIL: fovx map --fusion without camera frames differs from the laser-only map"; failures=$((failures + 1))
fi
# fovx validate fuses with the defaults of fovx map --fusion, scan by scan: the same trees, byte for byte.
"$fovx" map "$tmp/sim" -o "$tmp/fused_map/sim.bt" --fusion > /dev/null 2>&1
"$fovx" validate "$tmp/sim" -o "$tmp/validation" > /dev/null 2>&1
cases=$((cases + 1))
if [ ! -s "$tmp/validation/curves.csv" ] || ! cmp -s "$tmp/fused_map/sim.bt" "$tmp/validation/OT_F.bt" ||
   ! cmp -s "$tmp/fused_map/sim_laser.bt" "$tmp/validation/OT_T.bt"; then
  echo "FAIL: fovx validate's OT_F or OT_T differs from fovx map --fusion's maps"; failures=$((failures + 1))
fi

# An image too large for the memory a run may take is an error naming it, not OpenCV's allocation
# message, and a map too fine for it says so (not bad_alloc). The sanitizers' runtime cannot start under a limit on virtual memory: there the
# case is skipped, and says so.
# A larger image is refused by its size before any work (30000 x 30000 px would peak at 13.7 GB).
python3 "$(dirname "$0")/black_png.py" "$tmp/too_many_pixels.png" 16385
expect_failure "edges: more pixels than edges takes" "too_many_pixels.png: has 268468225 px (16385 x 16385); fovx edges takes at most 268435456 (16384 x 16384)" "" edges "$tmp/too_many_pixels.png" -o "$tmp/too_many_edges.png"
if (ulimit -v 1200000; "$fovx" --help > /dev/null 2>&1); then
  python3 "$(dirname "$0")/black_png.py" "$tmp/huge.png" 16384
  cases=$((cases + 1))
  said=$( (ulimit -v 1200000; "$fovx" edges "$tmp/huge.png" -o "$tmp/huge_edges.png") 2>&1 > /dev/null)
  status=$?
  if [ "$status" -ne 2 ] || [ "$(printf '%s\n' "$said" | wc -l)" -ne 1 ] ||
     [[ "$said" != *"huge.png: is too large to process with this machine's memory (16384 x 16384 px)"* ]]; then
    echo "FAIL: edges: an image too large for the memory: exit $status: $said"; failures=$((failures + 1))
  else
    echo "ok: edges: an image too large for the memory: $said"
  fi
  cases=$((cases + 1))
  said=$( (ulimit -v 1500000; "$fovx" map "$tmp/sim" -o "$tmp/fine.bt" --resolution 0.001 -q) 2>&1 > /dev/null)
  status=$?
  if [ "$status" -ne 2 ] || [[ "$said" != "fovx: not enough memory for this run: an input (or an option such as --resolution)"* ]] || [ -e "$tmp/fine.bt" ]; then
    echo "FAIL: map: a resolution of 1 mm under a memory limit: exit $status: $said"; failures=$((failures + 1))
  else
    echo "ok: map: a resolution of 1 mm under a memory limit: $said"
  fi
else
  echo "skipped: edges under a memory limit (this build's runtime cannot start under ulimit -v)"
fi

# The output contract (docs/outputs.md): a result directory replaces only an empty one or the same
# command's result, a file of the user's in it stays, and nothing of a refused output is touched.
mkdir -p "$tmp/mine"
echo "the user's" > "$tmp/mine/summary.json"
expect_failure "validate: into a directory of the user's" "mine: is neither empty nor the result of fovx validate" "" validate "$tmp/sim" -o "$tmp/mine" -q
expect_failure "fuse: into a validation" "validation: is neither empty nor the result of fovx fuse" "" fuse "$tmp/sim" -o "$tmp/validation" --all -q
expect_failure "calibrate: overlays into a directory of the user's" "mine: is neither empty nor the result of fovx calibrate --overlays" "" calibrate "$tmp/calib" -o "$tmp/overlaid.json" --overlays "$tmp/mine"
expect_failure "demo: into a directory of the user's" "mine: is neither empty nor the result of fovx demo" "" demo --out "$tmp/mine" --scans 2 -q
echo "the user's bag" > "$tmp/mine.bag"
expect_failure "export-bag: over a file of the user's" "mine.bag: exists and is not a bag fovx export-bag wrote" "" export-bag "$tmp/sim" -o "$tmp/mine.bag" -q
cases=$((cases + 1))
echo "notes" > "$tmp/validation/notes.txt"
if [ "$(cat "$tmp/mine/summary.json")" != "the user's" ] || [ "$(ls -A "$tmp/mine")" != "summary.json" ] ||
   [ "$(cat "$tmp/mine.bag")" != "the user's bag" ] || ! "$fovx" validate "$tmp/sim" -o "$tmp/validation" -q > /dev/null 2>&1 ||
   [ "$(cat "$tmp/validation/notes.txt")" != "notes" ] || ! "$fovx" export-bag "$tmp/sim" -o "$tmp/sim.bag" -q > /dev/null ||
   ! "$fovx" export-bag "$tmp/sim" -o "$tmp/sim.bag" -q > /dev/null || ls -A "$tmp" | grep -q "fovx-\|partial" ||
   grep -rq "fovx-partial" "$tmp/validation"; then
  echo "FAIL: the output contract: a refused output changed, a rerun lost the user's notes, left a temporary file or names one"
  failures=$((failures + 1))
else
  echo "ok: the output contract: refused outputs unchanged, reruns replace fovx's own results and keep the user's files"
fi

# Exit status: 0 success (help included), 1 a check failed, 2 a usage or input error — CLI11's own
# usage errors too (they used to exit 105 and 106).
expect_status() {  # expect_status DESCRIPTION STATUS ARGS...
  local description="$1" expected="$2"
  cases=$((cases + 1))
  shift 2
  "$fovx" "$@" > /dev/null 2>&1 < /dev/null
  local status=$?
  if [ "$status" -ne "$expected" ]; then
    echo "FAIL: $description: exited $status, not $expected"; failures=$((failures + 1)); return
  fi
  echo "ok: $description: exit $status"
}
# OctoMap's own progress lines (" done.", "Reading binary octree type OcTree") stay off stderr, and so
# does our progress with --quiet.
cases=$((cases + 1))
noise=$("$fovx" map "$tmp/sim" -o "$tmp/quiet.bt" --quiet 2>&1 >/dev/null; "$fovx" map --view "$tmp/quiet.bt" -o "$tmp/quiet_view.png" 2>&1 >/dev/null)
if [ -n "$noise" ] || [ ! -s "$tmp/quiet_view.png" ]; then
  echo "FAIL: fovx map --quiet and map --view printed on stderr: $noise"; failures=$((failures + 1))
fi
# --view colours by p only where the file holds it (.ot), says which it did, and reads an --enu file
# back into the same picture as the file in o.
cases=$((cases + 1))
"$fovx" map "$tmp/sim" -o "$tmp/full.ot" --quiet > /dev/null
"$fovx" map "$tmp/sim" -o "$tmp/enu.bt" --enu --quiet > /dev/null
said_ot=$("$fovx" map --view "$tmp/full.ot" -o "$tmp/full_view.png")
said_bt=$("$fovx" map --view "$tmp/quiet.bt" -o "$tmp/bt_view.png")
"$fovx" map --view "$tmp/enu.bt" --enu -o "$tmp/enu_view.png" > /dev/null
if [[ "$said_ot" != *"coloured by p"* ]] || [[ "$said_bt" != *"a .bt holds no probabilities"* ]] ||
   cmp -s "$tmp/full_view.png" "$tmp/bt_view.png" || ! cmp -s "$tmp/bt_view.png" "$tmp/enu_view.png"; then
  echo "FAIL: fovx map --view of .ot, .bt and ENU: '$said_ot' / '$said_bt'"; failures=$((failures + 1))
fi
python3 - "$tmp/full.ot" "$tmp/nan.ot" <<'PY'
import struct, sys
data = open(sys.argv[1], "rb").read()
start = data.index(b"data\n") + 5
open(sys.argv[2], "wb").write(data[:start] + struct.pack("<f", float("nan")) + data[start + 4:])
PY
expect_failure "map --view: a .ot with a NaN log-odds" "byte 0: a node's log-odds is nan" "" map --view "$tmp/nan.ot" -o "$tmp/nan.png"
expect_failure "map --view: neither .bt nor .ot" "is not an OctoMap map file" "" map --view "$tmp/full_view.png" -o "$tmp/x.png"
# Without --quiet, and stderr not a terminal, progress comes as plain lines, at most one per tenth.
cases=$((cases + 1))
progress=$("$fovx" map "$tmp/sim" -o "$tmp/progress.bt" 2>&1 >/dev/null)
if [[ "$(printf '%s\n' "$progress" | tail -n 1)" != "fovx map: scans mapped "*" / "* ]] || [[ "$progress" == *$'\r'* ]] ||
   [ "$(printf '%s\n' "$progress" | wc -l)" -gt 10 ]; then
  echo "FAIL: fovx map's progress in a log: $progress"; failures=$((failures + 1))
else
  echo "ok: fovx map's progress in a log: $(printf '%s\n' "$progress" | wc -l) plain lines"
fi
expect_status "help" 0 --help
expect_status "a command's help" 0 map --help
expect_status "no command" 2
expect_status "a required option missing" 2 map "$tmp/sim"
expect_status "an unknown option" 2 map "$tmp/sim" -o "$tmp/x.bt" --no-such-option
expect_status "a value out of its range" 2 demo --scans 0
expect_status "a number that is not one" 2 map "$tmp/sim" -o "$tmp/x.bt" --resolution half
expect_status "a damaged dataset's check" 1 dataset check "$tmp/meadow"
expect_status "a clean dataset's check" 0 dataset check "$tmp/sim"

echo "$((cases - failures)) of $cases passed, $failures failed"
[ "$failures" -eq 0 ]
