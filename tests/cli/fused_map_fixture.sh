#!/usr/bin/env bash
# Z_max,F = 30 m, the laser's reach that fovx took before ERR-4.22, and the meadow's camera before its
# optics (a noise texture point-sampled, no vignetting, no blur) stay options that give the former fused
# maps byte for byte: the first 100 scans of meadow with that camera, fused with --z-max-f 30, must be
# fixtures/maps/meadow100_fused_z30.bt, written by the default of commit 29a50fe (the release build, as
# the map fixtures). The default, Table 4.2's ∞, must then differ and have no point beyond reach.
# Usage: fused_map_fixture.sh FOVX PROJECT_ROOT WORK_DIR
set -u
fovx="$1" root="$2" work="$3"
rm -rf "$work" && mkdir -p "$work" || exit 1
/usr/bin/python3 - "$root/fixtures/scenarios/meadow.json" "$work/meadow-camera-before.json" <<'PY' || { echo "FAIL: the scenario"; exit 1; }
import json, sys
scenario = json.load(open(sys.argv[1]))
camera = scenario["camera"]
for key in ("integrate_pixel_footprint", "blur_sigma_px", "natural_vignetting"):
    del camera[key]
scenario["scene"]["materials"]["grass"]["texture"] = {"pattern": "noise", "period_m": 0.05, "contrast": 0.2}
json.dump(scenario, open(sys.argv[2], "w"), indent=2)
PY
"$fovx" simulate "$work/meadow-camera-before.json" --scans 100 -o "$work/sim" -q > /dev/null || { echo "FAIL: simulate"; exit 1; }
"$fovx" map "$work/sim" --fusion --z-max-f 30 -o "$work/z30.bt" -q > /dev/null || { echo "FAIL: map --fusion --z-max-f 30"; exit 1; }
"$fovx" map "$work/sim" --fusion -o "$work/inf.bt" -q > /dev/null || { echo "FAIL: map --fusion"; exit 1; }
failures=0
if ! cmp -s "$work/z30.bt" "$root/fixtures/maps/meadow100_fused_z30.bt"; then
  echo "FAIL: --z-max-f 30 is not the former fused map (fixtures/maps/meadow100_fused_z30.bt)"; failures=$((failures + 1))
fi
if cmp -s "$work/inf.bt" "$work/z30.bt"; then
  echo "FAIL: Z_max,F = ∞ gives the 30 m map: the flight's first 100 scans have points beyond 30 m"; failures=$((failures + 1))
fi
if ! grep -q '"far": 0' "$work/inf.json" || grep -q '"far": 0' "$work/z30.json"; then
  echo "FAIL: the sampling's far count: none expected with ∞, some with 30 m"; failures=$((failures + 1))
fi
[ "$failures" -eq 0 ] && echo "ok: --z-max-f 30 gives the former fused map; ∞ reaches beyond it"
exit $((failures > 0))
