#!/bin/sh
# test_report_html.sh: report.html beside every report.md (analyze,
# search, compare: compare.html), self-contained (nothing to fetch: no
# src= but data: URIs, no script, a Content-Security-Policy), the PNG as a
# data: URI under --formats png; with pdf in --formats also report.pdf,
# printed by the browser, its dates fixed; the page and the PDF the same
# bytes on a second run; no browser: exit 1 naming it, nothing written; then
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
expect_exit "analyze --formats png,pdf" 0 "$BIKE" analyze designs/tms.json \
    --formats png,pdf --out "$TMP/png"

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
    bad='src="[^d]|src="d[^a]|<script|<link|@import|url\((https?:)?//'
    if grep -Eq "$bad" "$p"; then
        not_ok "$name: self-contained" \
            "$(grep -Eo ".{30}($bad).{30}" "$p" | head -3)"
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
    not_ok "text is escaped" \
        "$(grep -o 'A small search[^<]*' "$TMP/search/report.html")"
fi
n=$(grep -c '<svg class="fig"' "$TMP/analyze/report.html")
[ "$n" -ge 8 ] && ok "analyze: $n figures inline as SVG" ||
    not_ok "analyze: figures inline as SVG" "$n"
npng=$(grep -c 'src="data:image/png;base64,' "$TMP/png/report.html")
if ! grep -q '<svg' "$TMP/png/report.html" && [ "$npng" -ge 8 ]; then
    ok "--formats png: figures as PNG data: URIs"
else
    not_ok "--formats png: figures as PNG data: URIs" \
        "$(grep -c 'data:image/png' "$TMP/png/report.html")"
fi
# The PDF: printed, several A4 pages, its dates fixed.
pdf=$TMP/png/report.pdf
if [ "$(head -c 5 "$pdf" 2>/dev/null)" = "%PDF-" ]; then
    ok "report.pdf written"
else
    not_ok "report.pdf written" "$(ls "$TMP/png")"
fi
npages=$(python3 -c "import re, sys
print(len(re.findall(rb'/Type\s*/Page\b(?!s)', open(sys.argv[1], 'rb').read())))
" "$pdf" 2>/dev/null)
[ "${npages:-0}" -ge 4 ] && ok "report.pdf: $npages pages" ||
    not_ok "report.pdf has pages" "${npages:-none}"
dates=$(grep -ac "Date (D:20000101000000" "$pdf")
[ "$dates" -ge 1 ] && ok "report.pdf: dates fixed" ||
    not_ok "report.pdf: dates fixed" "$(grep -ao 'Date (D:[0-9]*' "$pdf")"
# Deterministic: the same page and PDF on a second run.
expect_exit "analyze again" 0 "$BIKE" analyze designs/tms.json \
    --formats png,pdf --out "$TMP/png2"
for f in report.html report.pdf; do
    if cmp -s "$TMP/png/$f" "$TMP/png2/$f"; then
        ok "$f is the same on a second run"
    else
        not_ok "$f is the same on a second run" "differs"
    fi
done
# No browser: the work failed (exit 1), the message names it, no folder.
BIKE_CHROMIUM=$TMP/no-such-browser expect_exit "no browser for the PDF" 1 \
    "$BIKE" analyze designs/tms.json --formats svg,pdf --out "$TMP/nopdf"
expect_err "no browser: the message names it" "no-such-browser"
[ ! -e "$TMP/nopdf" ] && ok "no browser: nothing written" ||
    not_ok "no browser: nothing written" "$(ls "$TMP/nopdf")"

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
