#!/usr/bin/env bash
# The site of `fovx trace --html` in a real headless browser (Debian's chromium): from index.html every
# page is reached and parsed, every link resolves to an existing page and anchor, and the search finds
# an equation by the number the dissertation prints. Usage: trace_site_browser.sh FOVX ROOT OUT_DIR
set -euo pipefail
fovx=$1
root=$2
out=$3
command -v chromium > /dev/null || { echo "chromium is not installed (tools/setup-deps installs it)"; exit 1; }
rm -rf "$out"
mkdir -p "$out"
site="$out/site"
"$fovx" trace --root "$root" --html "$site" > "$out/trace.log" 2>&1 || { cat "$out/trace.log"; exit 1; }
pages=$(find "$site" -name '*.html' | wc -l)
browse() {
  chromium --headless --no-sandbox --disable-gpu --allow-file-access-from-files --virtual-time-budget=30000 --dump-dom "$1" \
    2> "$out/chromium.log" || { tail -5 "$out/chromium.log"; exit 1; }
}
# The crawler: a page of the site's own directory that fetches index.html and every page linked from a
# page it has fetched, and checks each link's target page and anchor.
cat > "$site/probe.html" <<'HTML'
<!DOCTYPE html><html><body><script>
window.addEventListener("load", async () => {
  const base = new URL("index.html", location.href);
  const pages = new Map(), queue = [base.href], broken = [];
  let links = 0;
  const load = async (href) => {
    if (!pages.has(href)) {
      try {
        const text = await (await fetch(href)).text();
        pages.set(href, new DOMParser().parseFromString(text, "text/html"));
      } catch (e) { pages.set(href, null); }
    }
    return pages.get(href);
  };
  while (queue.length) {
    const href = queue.shift();
    const doc = await load(href);
    if (!doc) continue;
    for (const a of doc.querySelectorAll("a[href]")) {
      ++links;
      const target = new URL(a.getAttribute("href"), href);
      const page = target.href.split("#")[0];
      const known = pages.has(page);
      const t = await load(page);
      if (!t) { broken.push(href + " -> " + a.getAttribute("href")); continue; }
      if (target.hash && !t.getElementById(decodeURIComponent(target.hash.slice(1)))) broken.push(href + " -> " + a.getAttribute("href") + " (no anchor)");
      if (!known) queue.push(page);
    }
  }
  const loaded = [...pages.values()].filter(d => d).length;
  const p = document.createElement("p");
  p.id = "probe";
  p.textContent = "probe pages " + loaded + " links " + links + " broken " + broken.length + " first " + (broken[0] || "-");
  document.body.appendChild(p);
});
</script></body></html>
HTML
browse "file://$(realpath "$site/probe.html")" > "$out/probe_dom.html"
line=$(grep -o 'probe pages [0-9]* links [0-9]* broken [0-9]* first [^<]*' "$out/probe_dom.html") || { echo "the crawler did not run"; exit 1; }
echo "$line (the site has $pages pages)"
read -r _ _ loaded _ links _ broken _ <<< "$line"
[ "$broken" -eq 0 ] || { echo "broken links: $line"; exit 1; }
[ "$loaded" -eq "$pages" ] || { echo "$loaded of $pages pages are reachable from index.html"; exit 1; }
[ "$links" -gt "$pages" ] || { echo "too few links: $links"; exit 1; }
# The search, given in the address as a reader would type it: each form finds exactly its entry.
check_search() {
  local query=$1 id=$2
  browse "file://$(realpath "$site/index.html")?q=$query" > "$out/search.html"
  grep -q 'data-search-ready="yes"' "$out/search.html" || { echo "the search script did not run for $query"; exit 1; }
  local shown
  shown=$(grep -o '<tr data-id="[^"]*"[^>]*>' "$out/search.html" | grep -v 'hidden' | grep -o 'data-id="[^"]*"' || true)
  [ "$shown" = "data-id=\"$id\"" ] || { echo "search $query shows: ${shown:-nothing} (expected $id)"; exit 1; }
  echo "search $query: $id"
}
check_search '(2.20)' EQ-2.20
check_search '%5Ctag%7B4.13%7D' EQ-4.13
check_search 'eq.%203.6' EQ-3.6
check_search 'ALG-fused-integration' ALG-fused-integration
browse "file://$(realpath "$site/id/EQ-3.6.html")" > "$out/page.html"
grep -q '<h1 id="entry">EQ-3.6' "$out/page.html" || { echo "the page of EQ-3.6 did not render"; exit 1; }
echo "site ok"
