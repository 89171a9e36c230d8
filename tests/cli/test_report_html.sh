#!/bin/sh
# test_report_html.sh: report.html beside every report.md (analyze,
# search, compare: compare.html), self-contained (nothing to fetch: no
# src= but data: URIs, no script, a Content-Security-Policy), the same
# bytes on a second run, the PNG as a data: URI under --formats png; then
# every page in headless Chromium (tests/report/page_check.py): no console
# error, every figure drawn at its aspect, as many figures and tables as
# the Markdown, no sideways scrolling on a phone.  Screenshots go to
# $REPORT_SHOTS (default: a scratch folder).
. "$(dirname "$0")/lib.sh"
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
cd "$root" || exit 1

mkdir -p "$TMP/s"
cat > "$TMP/s/small.json" << EOF
{
  "name": "html_small",
  "description": "A small search <with markup & quotes \"in\" it>.",
  "base": "$root/designs/benchmark.json",
  "variables": {"lambda": [0.2, 0.45], "c": [0.03, 0.10]},
  "optimizer": {"starts": 2, "max_evals": 1500, "seed": 5}
}
EOF

expect_exit "analyze writes its report" 0 "$BIKE" analyze \
    designs/benchmark.json --out "$TMP/analyze"
expect_exit "search writes its report" 0 "$BIKE" search "$TMP/s/small.json" \
    --out "$TMP/search" --quiet
expect_exit "compare writes its report" 0 "$BIKE" compare \
    designs/benchmark.json designs/tms.json --out "$TMP/compare"
expect_exit "analyze --formats png" 0 "$BIKE" analyze designs/tms.json \
    --formats png --out "$TMP/png"

pages="$TMP/analyze/report.html $TMP/search/report.html
       $TMP/compare/compare.html $TMP/png/report.html"
for p in $pages; do
    name=$(basename "$(dirname "$p")")/$(basename "$p")
    if [ -s "$p" ] && [ -s "${p%.html}.md" ]; then
        ok "$name beside its Markdown"
    else
        not_ok "$name beside its Markdown" "$(ls "$(dirname "$p")")"
        continue
    fi
    # Nothing to fetch: every src= is a data: URI, no script, no style
    # sheet or font from elsewhere.
    if grep -Eq 'src="[^d]|src="d[^a]|<script|<link|@import|url\((https?:)?//' \
        "$p"; then
        not_ok "$name: self-contained" \
            "$(grep -Eo '.{30}(src="[^d]|<script|<link|@import|url\(https?:).{30}' "$p" | head -3)"
    else
        ok "$name: self-contained"
    fi
done
grep -q "Content-Security-Policy" "$TMP/analyze/report.html" &&
    ok "the page forbids loads" || not_ok "the page forbids loads" "no CSP"
# The description is text, escaped, not markup.
if grep -qF 'A small search &lt;with markup &amp; quotes "in" it&gt;.' \
    "$TMP/search/report.html"; then
    ok "text is escaped"
else
    not_ok "text is escaped" "$(grep -o 'A small search[^<]*' "$TMP/search/report.html")"
fi
n=$(grep -c '<svg class="fig"' "$TMP/analyze/report.html")
[ "$n" -ge 8 ] && ok "analyze: $n figures inline as SVG" ||
    not_ok "analyze: figures inline as SVG" "$n"
if ! grep -q '<svg' "$TMP/png/report.html" &&
    [ "$(grep -c 'src="data:image/png;base64,' "$TMP/png/report.html")" -ge 8 ]; then
    ok "--formats png: figures as PNG data: URIs"
else
    not_ok "--formats png: figures as PNG data: URIs" \
        "$(grep -c 'data:image/png' "$TMP/png/report.html")"
fi
# Deterministic: the same page on a second run.
expect_exit "analyze again" 0 "$BIKE" analyze designs/benchmark.json \
    --out "$TMP/analyze2"
if cmp -s "$TMP/analyze/report.html" "$TMP/analyze2/report.html"; then
    ok "report.html is the same on a second run"
else
    not_ok "report.html is the same on a second run" "differs"
fi

if [ ! -x /usr/bin/chromium ]; then
    not_ok "chromium" "not installed (make deps installs it)"
else
    shots=${REPORT_SHOTS:-$TMP/shots}
    # shellcheck disable=SC2086
    if python3 "$root/tests/report/page_check.py" "$shots" $pages \
        > "$TMP/page.log" 2>&1; then
        n=$(grep -c '^ok ' "$TMP/page.log")
        ok "the pages in headless Chromium ($n checks)"
    else
        grep -v '^ok ' "$TMP/page.log" | head -20
        not_ok "the pages in headless Chromium" "see above"
    fi
fi
finish
