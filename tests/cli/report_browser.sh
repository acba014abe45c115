#!/usr/bin/env bash
# The demo's HTML report in a real headless browser (Debian's chromium): every image decodes and the
# tables are there. Usage: report_browser.sh DEMO_DIR OUT_DIR, DEMO_DIR written by the ctest demo_runs
# (fovx demo --out DEMO_DIR, its output in DEMO_DIR.log).
set -euo pipefail
demo=$1
out=$2
command -v chromium > /dev/null || { echo "chromium is not installed (tools/setup-deps installs it)"; exit 1; }
rm -rf "$out"
mkdir -p "$out"
report="$demo/report.html"
grep -q "The report: $report" "$demo.log" || { echo "the demo does not print where the report is ($demo.log)"; exit 1; }
# A copy of the page with a probe that, once everything has loaded, writes what the browser made of it.
probe="$out/probe.html"
sed 's#</body>#<script>window.addEventListener("load", () => { const images = [...document.images]; const ok = images.filter(i => i.complete \&\& i.naturalWidth > 0).length; const p = document.createElement("p"); p.id = "probe"; p.textContent = "probe images " + ok + " of " + images.length + " tables " + document.querySelectorAll("table").length; document.body.appendChild(p); });</script></body>#' \
  "$report" > "$probe"
chromium --headless --no-sandbox --disable-gpu --virtual-time-budget=20000 --dump-dom "file://$(realpath "$probe")" \
  > "$out/dom.html" 2> "$out/chromium.log" || { tail -5 "$out/chromium.log"; exit 1; }
line=$(grep -o 'probe images [0-9]* of [0-9]* tables [0-9]*' "$out/dom.html") || { echo "the probe did not run"; exit 1; }
echo "$line"
read -r _ _ ok _ total _ tables <<< "$line"
[ "$total" -ge 15 ] || { echo "expected at least 15 images, the page has $total"; exit 1; }
[ "$ok" -eq "$total" ] || { echo "$((total - ok)) of $total images did not load"; exit 1; }
[ "$tables" -ge 4 ] || { echo "expected at least 4 tables, the page has $tables"; exit 1; }
echo "report ok"
