#!/bin/sh
# test_serve.sh: `bikedesign serve`, its API with curl (answers checked
# against the CLI's and against Meijaard et al. 2007, Table 2: weave
# 4.292382 m/s, capsize 6.024262 m/s), hostile requests (path traversal as
# ../, %2e%2e, absolute paths, links out of the folder, huge bodies, bad
# JSON, deep nesting, unknown routes, wrong methods, foreign Host and
# Origin, bad Content-Length and Transfer-Encoding headers and the requests
# libmicrohttpd answers itself, as raw bytes), one search at a time and
# its cancel, a short session under valgrind, then the page in headless
# Chromium (tests/serve/page_test.py).
# Screenshots go to $SERVE_SHOTS (default: a scratch folder).
. "$(dirname "$0")/lib.sh"
here=$(cd "$(dirname "$0")" && pwd)
# Failed checks are also listed at the end (run.sh shows the last lines).
: > "$TMP/failed"
not_ok() {
    echo "not ok $1: $2"
    echo "not ok $1: $2" >> "$TMP/failed"
    failures=$((failures + 1))
}
root=$(cd "$here/../.." && pwd)

# A scratch designs folder: the repository's designs, bad designs of the
# corpus, links that point out of it, configs whose base escapes it.
D=$TMP/designs
cp -r "$root/designs" "$D"
mkdir -p "$TMP/outside"
echo '{"secret": true}' > "$TMP/outside/secret.json"
cp "$D/benchmark.json" "$TMP/outside/x.json"
ln -s "$TMP/outside/secret.json" "$D/evil.json"
ln -s "$TMP/outside" "$D/out"
ln -s benchmark.json "$D/inner_link.json"
for f in "$root"/tests/bad/design_*.json; do
    cp "$f" "$D/bad_$(basename "$f")"
done
cat > "$D/searches/escape.json" << 'EOF'
{"name": "escape", "base": "../../outside/x.json", "variables": {"c": [0.03, 0.1]}}
EOF
cat > "$D/searches/absolute.json" << EOF
{"name": "absolute", "base": "$TMP/outside/x.json", "variables": {"c": [0.03, 0.1]}}
EOF
cat > "$D/searches/linked.json" << 'EOF'
{"name": "linked", "base": "../inner_link.json", "variables": {"c": [0.03, 0.1]}}
EOF
cat > "$D/searches/tiny.json" << 'EOF'
{"name": "tiny", "base": "../benchmark.json",
 "variables": {"c": [0.03, 0.10], "lambda": [0.26, 0.43], "mH": [2, 15]},
 "optimizer": {"starts": 2, "max_evals": 600, "seed": 7, "threads": 2}}
EOF

# start_server [WRAPPER...]: runs the server on a free port; sets URL, PID.
start_server() {
    "$@" "$BIKE" serve --port 0 --designs "$D" > "$TMP/serve.out" \
        2> "$TMP/serve.err" &
    PID=$!
    i=0
    URL=
    while [ $i -lt 1200 ] && [ -z "$URL" ]; do
        URL=$(sed -n 's/^bikedesign serve: \(http[^ ]*\).*/\1/p' \
            "$TMP/serve.out" 2>/dev/null)
        [ -n "$URL" ] || sleep 0.05
        i=$((i + 1))
    done
    URL=${URL%/}
    HOSTPORT=${URL#http://}
}

# req NAME CODE METHOD PATH [BODY-FILE|- [CURL-ARGS...]]: one request
# (BODY-FILE - for none; the body's type is $CT, JSON unless set); the
# answer's body lands in $TMP/body, its headers in $TMP/hdr.
req() {
    name=$1; want=$2; method=$3; path=$4; shift 4
    data=
    if [ $# -gt 0 ]; then data=$1; shift; fi
    rm -f "$TMP/body" "$TMP/hdr" # no answer leaves no body to check
    if [ -n "$data" ] && [ "$data" != - ]; then
        code=$(curl -s -o "$TMP/body" -D "$TMP/hdr" -w '%{http_code}' \
            -X "$method" -H "Content-Type: ${CT:-application/json}" \
            --data-binary "@$data" "$@" "$URL$path")
    else
        code=$(curl -s -o "$TMP/body" -D "$TMP/hdr" -w '%{http_code}' \
            -X "$method" "$@" "$URL$path")
    fi
    if [ "$code" = "$want" ]; then ok "$name"; else
        not_ok "$name" "HTTP $code, want $want: $(head -c 300 "$TMP/body")"
    fi
}

# has NAME TEXT: the last body contains TEXT.
has() {
    if grep -qF -- "$2" "$TMP/body"; then ok "$1"; else
        not_ok "$1" "body lacks '$2': $(head -c 300 "$TMP/body")"
    fi
}

# lacks NAME TEXT: the last body (there must be one) lacks TEXT.
lacks() {
    if [ ! -f "$TMP/body" ]; then
        not_ok "$1" "no body"
    elif grep -qF -- "$2" "$TMP/body"; then
        not_ok "$1" "body has '$2': $(head -c 300 "$TMP/body")"
    else ok "$1"; fi
}

# py NAME EXPR: a Python expression over b (the last body as JSON) must
# be true.  The checks are collected and run by one python3 at the end (a
# python3 start costs seconds on a loaded machine); in EXPR, j(PATH) reads
# another JSON file and T is the scratch folder.
nchk=0
mkdir -p "$TMP/chk"
py() {
    nchk=$((nchk + 1))
    cp "$TMP/body" "$TMP/chk/$nchk.json" 2> /dev/null || : > "$TMP/chk/$nchk.json"
    printf '%s\t%s\t%s\n' "$nchk" "$1" "$2" >> "$TMP/chk/list"
}

run_checks() {
    [ -f "$TMP/chk/list" ] || return 0
    python3 - "$TMP" << 'PYEOF' > "$TMP/chk/out"
import json, sys
T = sys.argv[1]
def j(path):
    with open(path) as f:
        return json.load(f)
def same(b, c, skip=('file', 'out')):
    """Every key of c (a --json object) but skip is in b with the same
    value; raises naming the keys that are missing or differ."""
    bad = [k for k in c if k not in skip and (k not in b or b[k] != c[k])]
    if bad:
        raise AssertionError("keys missing or different: %s" % bad)
    return True
for line in open(T + "/chk/list"):
    n, name, expr = line.rstrip("\n").split("\t", 2)
    try:
        b = j("%s/chk/%s.json" % (T, n))
        good, why = eval(expr), "false: " + expr
    except Exception as e:
        good, why = False, "%s: %s (%s)" % (type(e).__name__, e, expr)
    if good:
        print("ok " + name)
    else:
        body = open("%s/chk/%s.json" % (T, n)).read()[:300]
        print("not ok %s: %s; body: %s" % (name, why, body))
PYEOF
    cat "$TMP/chk/out"
    grep '^not ok' "$TMP/chk/out" >> "$TMP/failed"
    failures=$((failures + $(grep -c '^not ok' "$TMP/chk/out")))
}

# wrap FILE '{"speed": 2}': {"design": <FILE>, "speed": 2}.
wrap() {
    inner=${2#\{}
    inner=${inner%\}}
    if [ -n "$inner" ]; then
        printf '{"design": %s, %s}\n' "$(cat "$1")" "$inner"
    else
        printf '{"design": %s}\n' "$(cat "$1")"
    fi
}

# edited KEY VALUE: the benchmark with "KEY": VALUE.
edited() {
    sed "s/\"$1\": [^,}]*/\"$1\": $2/" "$D/benchmark.json"
}

alive() {
    req "server still answers ($1)" 200 GET /api/params
}

T0=$(date +%s)
start_server
[ -n "$URL" ] || { not_ok start "no address: $(cat "$TMP/serve.err")"; finish; exit; }
ok "serve prints its address ($URL)"

# ---- the page and the plain routes -------------------------------------
req "GET / serves the page" 200 GET /
has "the page is the app" 'src="/app.js"'
if grep -qi '^Content-Security-Policy: default-src .self.' "$TMP/hdr"; then
    ok "CSP keeps the page to itself"; else not_ok "CSP" "$(cat "$TMP/hdr")"; fi
if grep -qi '^Content-Type: text/html' "$TMP/hdr"; then ok "HTML type"; else
    not_ok "HTML type" "$(cat "$TMP/hdr")"; fi
req "GET /app.js" 200 GET /app.js
req "GET /api/params" 200 GET /api/params
py "26 parameters with units" "len(b['params']) == 26 and b['params'][2]['name'] == 'lambda' and b['params'][2]['unit'] == 'rad'"
req "GET /api/designs" 200 GET /api/designs
py "lists benchmark.json" "any(d['file'] == 'benchmark.json' for d in b['designs'])"
py "lists the search configs" "any(c['file'] == 'searches/lowspeed.json' for c in b['configs'])"
py "links are not listed" "not any(d['file'] in ('evil.json', 'inner_link.json', 'out/x.json') for d in b['designs'] + b['invalid'])"
py "bad designs are listed as invalid, with the message" "any(e['file'] == 'bad_design_IBxx_negative.json' and '\"IBxx\"' in e['error'] for e in b['invalid'])"
py "escaping configs are invalid" "all(any(e['file'] == f and 'designs folder' in e['error'] for e in b['invalid']) for f in ('searches/escape.json', 'searches/absolute.json', 'searches/linked.json'))"

# ---- one design ----------------------------------------------------------
req "GET a design" 200 GET "/api/design?file=benchmark.json"
py "the design's values" "b['design']['w'] == 1.02 and b['design']['name'] == 'benchmark'"
req "subfolder design" 404 GET "/api/design?file=measured/none.json"
req "missing file: 404" 404 GET "/api/design?file=nope.json"
has "... says so" "nope.json: no such file"
req "no file argument" 400 GET "/api/design"
has "... names the argument" '\"file\": missing query argument'

# ---- hostile names ---------------------------------------------------------
for n in "../outside/x.json" "%2e%2e%2foutside%2fx.json" "..%2F..%2Fetc%2Fpasswd" \
         "%2Fetc%2Fpasswd" "$TMP/outside/x.json" ".hidden.json" "a/b/c.json" \
         "searches/../../outside/x.json" "x.txt" "%00.json" "bench%5cmark.json"; do
    req "refused name $n" 400 GET "/api/design?file=$n"
    has "... with the rule ($n)" "not a"
done
req "a link to a file outside is refused" 400 GET "/api/design?file=evil.json"
has "... as a link" "links are not followed"
lacks "... without its content" "secret"
req "a link inside is refused too" 400 GET "/api/design?file=inner_link.json"
req "a linked folder is refused" 400 GET "/api/design?file=out/x.json"
has "... as a link" "its folder is a link"
req "path traversal in the URL" 404 GET "/../../../etc/passwd" - --path-as-is
lacks "... reads nothing" "root:"
req "encoded traversal in the URL" 404 GET "/%2e%2e/%2e%2e/etc/passwd" - --path-as-is
lacks "... reads nothing" "root:"
req "too many query arguments" 400 GET "/api/design?file=a.json&a=1&b=2&c=3&d=4&e=5&f=6&g=7&h=8"

# Every bad design of the corpus: the listing's message is the CLI's
# (less the folder), and loading it gives that message with HTTP 400.
t0=$(date +%s)
curl -s -o "$TMP/body" "$URL/api/designs"
: > "$TMP/cli_msgs"
nbad=0
for f in "$D"/bad_design_*.json; do
    b=$(basename "$f")
    case $b in *_ok_*) continue;; esac
    "$BIKE" eig "$f" > /dev/null 2> "$TMP/cli.err"
    printf '%s\t%s\n' "$b" "$(sed -n "s|^bikedesign: eig: $D/||p" "$TMP/cli.err" | head -n 1)" >> "$TMP/cli_msgs"
    nbad=$((nbad + 1))
done
py "$nbad bad designs of tests/bad: the API's message is the CLI's" "all(l.split('\t')[1].rstrip('\n') != '' and [e['error'] for e in b['invalid'] if e['file'] == l.split('\t')[0]] == [l.split('\t')[1].rstrip('\n')] for l in open(T + '/cli_msgs'))"
req "loading one gives it with HTTP 400" 400 GET "/api/design?file=bad_design_w_negative.json"
has "... the message" 'bad_design_w_negative.json: line 3: \"w\": wheelbase must be > 0'
echo "summary: bad corpus $(($(date +%s) - t0)) s"

# ---- eig -----------------------------------------------------------------
wrap "$D/benchmark.json" '{}' > "$TMP/eig.json"
req "eig of the benchmark" 200 POST /api/eig "$TMP/eig.json"
cp "$TMP/body" "$TMP/eig_resp.json"
py "weave speed 4.292382 m/s (Meijaard 2007)" "abs(b['weave_speed'] - 4.292382) < 1e-6"
py "capsize speed 6.024262 m/s (Meijaard 2007)" "abs(b['capsize_speed'] - 6.024262) < 1e-6"
py "1001 speeds, 4 modes" "len(b['speeds']) == 1001 and len(b['real']) == 4 and all(len(r) == 1001 for r in b['real'])"
py "modes named" "b['mode_names'] == ['weave', 'capsize', 'caster', 'other'] and b['modes'][0][500] == 0"
"$BIKE" eig "$D/benchmark.json" --eigenvalues --json > "$TMP/cli_eig.json" 2> /dev/null || not_ok "cli eig" "exit $?"
py "eig: every key of eig --eigenvalues --json but file equals the CLI's, file null" "same(b, j(T + '/cli_eig.json')) and b['file'] is None and b['sweep_agrees'] is True and b['design'] == 'benchmark'"
py "... and the page's keys: the design analysed, its quantities, totals, time" "b['applied_design']['w'] == 1.02 and b['applied_design']['name'] == 'benchmark' and abs(b['total']['mass'] - 94) < 1e-12 and b['compute_ms'] >= 0"
# A sweep too coarse for the stable set (2 speeds: 0 and 10 m/s, both
# unstable): the sweep's warning, in the CLI's words.
wrap "$D/benchmark.json" '{"points": 2, "from": 0, "to": 10}' > "$TMP/x.json"
req "eig over 2 speeds" 200 POST /api/eig "$TMP/x.json"
"$BIKE" eig "$D/benchmark.json" --points 2 --eigenvalues --json > "$TMP/cli_eig2.json" 2> /dev/null || not_ok "cli eig" "exit $?"
py "... every key equals the CLI's, the warning too" "same(b, j(T + '/cli_eig2.json')) and b['sweep_agrees'] is False and 'Trust the exact set' in b['warnings'][0]"
py "quantities of the benchmark" "abs(b['quantities']['kF'] - 0.28 / (3 * 0.35 ** 2)) < 1e-15"
wrap "$D/benchmark.json" '{"apply": {"kF": 0.5, "c": 0.06}}' > "$TMP/apply.json"
req "eig with apply" 200 POST /api/eig "$TMP/apply.json"
py "apply kF sets IFyy = kF mF rF^2" "abs(b['applied_design']['IFyy'] - 0.5 * 3 * 0.35 ** 2) < 1e-15 and b['applied_design']['IFxx'] == b['applied_design']['IFyy'] / 2 and b['applied_design']['c'] == 0.06"
# A law closing the loop, as eig --control takes it: the balance-assist
# bicycle under its assist (Haitjema, Alizadehsaravi & Moore 2026).
LAW=roll-rate:0=0/1.5=-12.48/4.7=0
wrap "$D/measured/balanceassistv1.json" "{\"control\": \"$LAW\"}" > "$TMP/x.json"
req "eig with a control law" 200 POST /api/eig "$TMP/x.json"
"$BIKE" eig "$D/measured/balanceassistv1.json" --control "$LAW" --eigenvalues --json > "$TMP/cli_eigc.json" 2> /dev/null || not_ok "cli eig --control" "exit $?"
py "... every key equals eig --control --eigenvalues --json's" "same(b, j(T + '/cli_eigc.json')) and b['control']['gain'] == [[0, 0], [1.5, -12.48], [4.7, 0]] and b['exact'] is True"
wrap "$D/benchmark.json" '{"control": "roll-rate:2=1/1=0"}' > "$TMP/x.json"
req "a law whose speeds go down" 400 POST /api/eig "$TMP/x.json"
has "... names the key" '\"control\"'
wrap "$D/benchmark.json" '{"apply": {"nope": 1}}' > "$TMP/x.json"
req "apply of an unknown quantity" 400 POST /api/eig "$TMP/x.json"
wrap "$D/benchmark.json" '{"apply": {"mF": -1}}' > "$TMP/x.json"
req "apply to an unrealizable design" 400 POST /api/eig "$TMP/x.json"
has "... names it" 'design (after \"apply\")'
wrap "$D/benchmark.json" '{"points": 1}' > "$TMP/x.json"
req "points 1" 400 POST /api/eig "$TMP/x.json"
has "... with the rule" '\"points\": must be a whole number from 2 to 10001'
wrap "$D/benchmark.json" '{"points": 20000}' > "$TMP/x.json"
req "points 20000" 400 POST /api/eig "$TMP/x.json"
wrap "$D/benchmark.json" '{"from": 5, "to": 2}' > "$TMP/x.json"
req "to below from" 400 POST /api/eig "$TMP/x.json"
wrap "$D/benchmark.json" '{"to": 1e300}' > "$TMP/x.json"
req "to 1e300" 400 POST /api/eig "$TMP/x.json"
wrap "$D/benchmark.json" '{"extra": 1}' > "$TMP/x.json"
req "unknown key" 400 POST /api/eig "$TMP/x.json"
has "... named" 'request: \"extra\": unknown key'
edited w -1 > "$TMP/neg.json"
wrap "$TMP/neg.json" '{}' > "$TMP/x.json"
req "negative wheelbase" 400 POST /api/eig "$TMP/x.json"
has "... the loader's message" 'design: \"w\": wheelbase must be > 0'
printf '{"design": {"w": 1}, "design": {"w": 2}}' > "$TMP/x.json"
req "duplicate key" 400 POST /api/eig "$TMP/x.json"
has "... named" 'duplicate key'
printf '{"design": ' > "$TMP/x.json"
req "truncated JSON" 400 POST /api/eig "$TMP/x.json"
has "... says so" 'request: not valid JSON'
printf '' > "$TMP/x.json"
req "empty body" 400 POST /api/eig "$TMP/x.json"
printf '[1, 2]' > "$TMP/x.json"
req "an array" 400 POST /api/eig "$TMP/x.json"
printf '{"a": "\000"}' > "$TMP/x.json"
req "a NUL byte" 400 POST /api/eig "$TMP/x.json"
{ printf '{"design": '; printf '%.0s[' $(seq 100); printf '%.0s]' $(seq 100); printf '}'; } > "$TMP/x.json"
req "nesting 100 deep" 400 POST /api/eig "$TMP/x.json"
has "... refused" 'nested deeper than 32 levels'
head -c 200000 /dev/zero | tr '\000' '[' > "$TMP/x.json"
req "200000 open brackets" 400 POST /api/eig "$TMP/x.json"
{ printf '{"design": "'; head -c 300000 /dev/zero | tr '\000' x; printf '"}'; } > "$TMP/big.json"
req "a 300 kB body (Content-Length)" 413 POST /api/eig "$TMP/big.json"
has "... says why" 'body too large'
code=$(curl -s -o /dev/null -w '%{http_code}' -H 'Content-Type: application/json' \
    -H 'Transfer-Encoding: chunked' --data-binary "@$TMP/big.json" "$URL/api/eig")
if [ "$code" = 000 ] || [ "$code" = 413 ]; then ok "a 300 kB chunked body: connection closed"; else
    not_ok "chunked body" "HTTP $code"; fi
alive "after the huge bodies"
CT=text/plain req "text/plain body" 415 POST /api/eig "$TMP/eig.json"
CT=application/x-www-form-urlencoded req "form body" 415 POST /api/eig "$TMP/eig.json"
# Uploads that announce 2000 bytes and close after 0, 10 or 1000 of them:
# each must free its connection at once (64 left open until the 30 s idle
# timeout filled the connection limit: every request then waited).
# Refused ones (not JSON, a foreign Origin) are answered when their
# headers arrive, before any body is read.
python3 "$root/tests/serve/raw_http.py" abort 127.0.0.1 "${HOSTPORT##*:}" 100
req "after 100 aborted uploads a request answers at once (within 5 s of a 30 s lockout)" 200 GET /api/params - --max-time 5
python3 "$root/tests/serve/raw_http.py" abort 127.0.0.1 "${HOSTPORT##*:}" 100 mixed
req "... and after 100 more, with foreign Origins and other types" 200 GET /api/params - --max-time 5
printf 'POST /api/eig HTTP/1.1\r\nHost: %s\r\nContent-Type: application/json\r\nOrigin: http://attacker.example\r\nContent-Length: 100\r\n\r\n' "$HOSTPORT" > "$TMP/x.http"
python3 "$root/tests/serve/raw_http.py" send 127.0.0.1 "${HOSTPORT##*:}" "$TMP/x.http" > "$TMP/x.out"
if head -n 1 "$TMP/x.out" | grep -q '^HTTP/1.1 403'; then ok "a foreign Origin is refused before its body is sent"; else
    not_ok "refused before the body" "$(head -c 300 "$TMP/x.out")"; fi

# ---- routes, methods, hosts ---------------------------------------------
req "unknown API route" 404 GET /api/nope
has "... JSON error" '"error":"request: no such route: GET /api/nope"'
req "unknown page" 404 GET /nope.html
req "GET on a POST route" 405 GET /api/eig
if grep -qi '^Allow: POST' "$TMP/hdr"; then ok "Allow: POST"; else not_ok "Allow" "$(cat "$TMP/hdr")"; fi
req "DELETE a design" 405 DELETE "/api/design?file=benchmark.json"
req "PUT the page" 405 PUT / "$TMP/eig.json"
req "a foreign Host (DNS rebinding)" 403 GET /api/designs - -H 'Host: evil.example:80'
req "a foreign Origin" 403 POST /api/eig "$TMP/eig.json" -H 'Origin: http://evil.example'
req "the page's own Origin" 200 POST /api/eig "$TMP/eig.json" -H "Origin: http://$HOSTPORT"
req "HTTP/1.0 without Host" 403 GET /api/designs - --http1.0 -H 'Host:'
# Names: %00 would end the C string there (benchmark.json%00.txt read as
# benchmark.json); bytes that are not UTF-8 come back as U+FFFD in valid
# JSON.
req "a name with %00 is refused, not cut" 400 GET "/api/design?file=benchmark.json%00.txt"
req "... also inside it" 400 GET "/api/design?file=bench%00mark.json"
req "a page path with %00" 404 GET "/index.html%00.png"
req "a name that is not UTF-8" 400 GET "/api/design?file=%ff%fe.json"
py "... the error is valid JSON with U+FFFD" "b['status'] == 400 and chr(0xfffd) in b['error']"
if python3 -c 'import json,sys; json.loads(open(sys.argv[1], "rb").read().decode("utf-8"))' "$TMP/body" 2> /dev/null; then
    ok "... and UTF-8"; else not_ok "utf-8" "$(head -c 200 "$TMP/body" | od -c | head -3)"; fi
# Two Host or Content-Length headers: two answers to one question.
printf 'GET /api/designs HTTP/1.1\r\nHost: %s\r\nHost: attacker.example\r\nConnection: close\r\n\r\n' "$HOSTPORT" > "$TMP/x.http"
python3 "$root/tests/serve/raw_http.py" send 127.0.0.1 "${HOSTPORT##*:}" "$TMP/x.http" > "$TMP/x.out"
if head -n 1 "$TMP/x.out" | grep -q '^HTTP/1.1 400' && grep -q '"error":"request: the Host header is given more than once","status":400' "$TMP/x.out"; then
    ok "two Host headers: 400 (JSON)"; else not_ok "two Host headers" "$(head -c 300 "$TMP/x.out")"; fi
printf 'POST /api/eig HTTP/1.1\r\nHost: %s\r\nContent-Type: application/json\r\nContent-Length: 2\r\nContent-Length: 2\r\nConnection: close\r\n\r\n{}' "$HOSTPORT" > "$TMP/x.http"
python3 "$root/tests/serve/raw_http.py" send 127.0.0.1 "${HOSTPORT##*:}" "$TMP/x.http" > "$TMP/x.out"
if head -n 1 "$TMP/x.out" | grep -q '^HTTP/1.1 400' && [ "$(grep -c '^HTTP/1.1' "$TMP/x.out")" -eq 1 ]; then
    ok "two Content-Length headers: 400"; else not_ok "two Content-Length headers" "$(head -c 300 "$TMP/x.out")"; fi
# Where the body ends (RFC 9112, 6): the server reads a connection's
# first head before libmicrohttpd does (serve_head.c), so a Content-Length
# that is not decimal digits (libmicrohttpd answered it with its HTML
# page, its header block twice: 0.9.75's bug, docs/page.md) is the
# server's JSON 400, one over 256 kB its 413, and so are request lines and
# headers libmicrohttpd cannot read (414, 431, 505, 400) and 7000 cookies
# (431, also sent twice by libmicrohttpd); Transfer-Encoding with
# Content-Length, twice, or other than chunked (which libmicrohttpd waited
# on until the idle timeout) is the server's JSON too.  Every answer is
# one, with one header block, and the connection closes after it.  Left to
# libmicrohttpd: a bad chunk size (in the body), and a bad Content-Length
# in a later request of a kept-alive connection (cl_second).
H=$TMP/h
mkdir -p "$H"
post="POST /api/eig HTTP/1.1\r\nHost: $HOSTPORT\r\nContent-Type: application/json\r\n"
get="GET /api/params HTTP/1.1\r\nHost: $HOSTPORT\r\n"
for v in -1:-1 abc:abc 1e9:1e9 0x10:0x10 empty: comma:'5, 5' plus:+5 space:'2 ' huge:99999999999999999999; do
    printf "${post}Content-Length: %s\r\n\r\n{}" "${v#*:}" > "$H/cl_${v%%:*}.http"
done
printf "${get}Content-Length: abc\r\n\r\n${get}\r\n" > "$H/cl_pipelined.http"
printf "${get}\r\n${get}Content-Length: abc\r\n\r\n" > "$H/cl_second.http"
printf "${post}Content-Length: 2\r\nContent-Length: abc\r\n\r\n{}" > "$H/cl_twice_bad.http"
printf "${post}Content-Length : 2\r\n\r\n{}" > "$H/cl_name_space.http"
printf "${post}Content-Length: 2\r\n 3\r\n\r\n{}" > "$H/cl_folded.http"
printf "${post}Transfer-Encoding: gzip\r\n\r\n{}" > "$H/te_gzip.http"
printf "${post}Transfer-Encoding: gzip, chunked\r\n\r\n2\r\n{}\r\n0\r\n\r\n" > "$H/te_list.http"
printf "${get}Transfer-Encoding: chunked\r\nContent-Length: 7\r\n\r\n2\r\n{}\r\n0\r\n\r\n" > "$H/te_cl.http"
printf "${get}Transfer-Encoding: chunked\r\nTransfer-Encoding: chunked\r\n\r\n2\r\n{}\r\n0\r\n\r\n" > "$H/te_twice.http"
printf "${post}Transfer-Encoding: chunked\r\n\r\nzz\r\n{}\r\n0\r\n\r\n" > "$H/chunk_bad.http"
{ printf 'GET /'; head -c 70000 /dev/zero | tr '\000' a; printf " HTTP/1.1\r\nHost: $HOSTPORT\r\n\r\n"; } > "$H/uri_long.http"
{ printf "${get}X-Big: "; head -c 70000 /dev/zero | tr '\000' b; printf '\r\n\r\n'; } > "$H/header_long.http"
{ printf "${get}Cookie: "; printf '%.0sa=b;' $(seq 7000); printf '\r\n\r\n'; } > "$H/cookies.http"
printf "GET /api/params HTTP/2.0\r\nHost: $HOSTPORT\r\n\r\n" > "$H/http2.http"
printf "GET /api/params HTTP/9.9\r\nHost: $HOSTPORT\r\n\r\n" > "$H/http99.http"
printf "${get}NoColon\r\n\r\n" > "$H/no_colon.http"
printf 'GET /api/params FOO/1.1\r\n\r\n' > "$H/version_bad.http"
printf 'GARBAGE\r\n\r\n' > "$H/garbage.http"
(cd "$H" && python3 "$root/tests/serve/raw_http.py" shapes 127.0.0.1 "${HOSTPORT##*:}" *.http) > "$TMP/shapes"
# shape NAME WHAT WANT...: the answer to $H/NAME.http is one of WANT
# (raw_http.py shape, without the message).
shape() {
    n=$1; what=$2; shift 2
    got=$(sed -n "s/^$n\.http: //p" "$TMP/shapes")
    for w in "$@"; do
        if [ "${got%% | *}" = "$w" ]; then ok "$what: $w"; return; fi
    done
    not_ok "$what" "answer '$got', want one of: $*"
}
# The server's JSON, one header block (libmicrohttpd's page, its header
# twice, before).
for v in -1 abc 1e9 0x10 empty comma plus space; do
    shape "cl_$v" "Content-Length '$(sed -n 's/^Content-Length: \(.*\)\r$/\1/p' "$H/cl_$v.http")': JSON, once" "400 json"
done
shape cl_huge "Content-Length 99999999999999999999: JSON 413" "413 json"
shape cl_pipelined "a request after a bad Content-Length is not answered" "400 json"
shape cl_twice_bad "Content-Length 2, then abc: 400" "400 json"
shape cl_name_space "a space before the colon (RFC 9112, 5.1): 400" "400 json"
shape cl_folded "a folded Content-Length (RFC 9112, 5.2): 400" "400 json"
# Left to libmicrohttpd: the second request of a connection (its head is
# not read first); the first is answered (keep-alive), then libmicrohttpd's
# page, its header twice, closes the connection.
if grep -qE '^cl_second\.http: 200 other then [0-9]+ more bytes$' "$TMP/shapes"; then
    ok "a bad Content-Length in a connection's second request: libmicrohttpd's (documented)"; else
    not_ok "cl_second" "$(grep cl_second "$TMP/shapes")"; fi
shape te_gzip "Transfer-Encoding gzip: 501 at once (was no answer until the idle timeout)" "501 json"
shape te_list "Transfer-Encoding 'gzip, chunked': 501" "501 json"
shape te_cl "Transfer-Encoding and Content-Length: 400" "400 json"
shape te_twice "Transfer-Encoding twice: 400" "400 json"
shape chunk_bad "a bad chunk size (libmicrohttpd)" "400 html"
shape uri_long "a 70 kB URI: 414" "414 json"
shape header_long "a 70 kB header: 431" "431 json"
shape cookies "7000 cookies: 431, JSON, once" "431 json"
shape http2 "HTTP/2.0: 505" "505 json"
shape http99 "HTTP/9.9: 505" "505 json"
shape no_colon "a header line without a colon: 400" "400 json"
shape version_bad "a version FOO/1.1: 400" "400 json"
shape garbage "a request line without a space: 400" "400 json"
if grep -qF 'te_cl.http: 400 json | request: both Transfer-Encoding and Content-Length are given' "$TMP/shapes" &&
    grep -qF "te_gzip.http: 501 json | request: Transfer-Encoding 'gzip' is not supported (chunked is)" "$TMP/shapes" &&
    grep -qF "cl_abc.http: 400 json | request: Content-Length 'abc' is not a number of bytes (decimal digits)" "$TMP/shapes" &&
    grep -qF "cookies.http: 431 json | request: more than 200 cookies" "$TMP/shapes"; then
    ok "... they say why"; else not_ok "messages" "$(grep -e te_ -e cl_abc -e cookies "$TMP/shapes")"; fi
# A connection the server answers itself keeps the page's headers.
python3 "$root/tests/serve/raw_http.py" send 127.0.0.1 "${HOSTPORT##*:}" "$H/cl_abc.http" > "$TMP/x.out"
if grep -q '^Content-Type: application/json' "$TMP/x.out" && grep -q '^Content-Security-Policy: default-src' "$TMP/x.out" &&
    grep -q '^Connection: close' "$TMP/x.out"; then ok "... with the server's headers and Connection: close"; else
    not_ok "refusal headers" "$(head -c 600 "$TMP/x.out")"; fi
alive "after the requests libmicrohttpd would answer"
# The server reads first heads without waiting on any one client: 40
# clients sending theirs in parts, and another answered meanwhile; 200
# requests in one write on one connection (keep-alive) all answered.
python3 "$root/tests/serve/raw_http.py" slow 127.0.0.1 "${HOSTPORT##*:}" 40 > "$TMP/slow.out"
if grep -qx 'fast: 200' "$TMP/slow.out" && grep -qx 'slow: 40 of 40 answered 200' "$TMP/slow.out"; then
    ok "40 slow clients: all answered, and another at once meanwhile"; else not_ok "slow clients" "$(cat "$TMP/slow.out")"; fi
python3 "$root/tests/serve/raw_http.py" pipeline 127.0.0.1 "${HOSTPORT##*:}" 200 > "$TMP/pipe.out"
if grep -qx '200 of 200 answered 200' "$TMP/pipe.out"; then ok "200 pipelined requests answered"; else
    not_ok "pipelined" "$(cat "$TMP/pipe.out")"; fi

# ---- sim and gains --------------------------------------------------------
wrap "$D/benchmark.json" '{"speed": 2, "control": "roll-rate", "gain": -25}' > "$TMP/sim.json"
req "sim with roll-rate feedback" 200 POST /api/sim "$TMP/sim.json"
"$BIKE" sim "$D/benchmark.json" --speed 2 --control roll-rate:-25 --json > "$TMP/cli_sim.json" 2> /dev/null || not_ok "cli sim" "exit $?"
py "sim: every key of sim --json but file equals the CLI's, file null" "same(b, j(T + '/cli_sim.json')) and b['file'] is None and len(b['t']) == 501 and b['t'][-1] == 5 and 'rear_x' not in b"
# A gain schedule (sim --control FEEDBACK:SCHEDULE): the gain at the
# run's speed, the torque limit.
wrap "$D/measured/balanceassistv1.json" "{\"speed\": 2, \"control\": \"$LAW\", \"torque_limit\": 7}" > "$TMP/x.json"
req "sim with a gain schedule" 200 POST /api/sim "$TMP/x.json"
"$BIKE" sim "$D/measured/balanceassistv1.json" --speed 2 --control "$LAW" --torque-limit 7 --json > "$TMP/cli_simc.json" 2> /dev/null || not_ok "cli sim --control" "exit $?"
py "... every key equals sim --control SCHEDULE --json's" "same(b, j(T + '/cli_simc.json')) and b['gain_schedule'] == [[0, 0], [1.5, -12.48], [4.7, 0]] and abs(b['gain'] + 12.48 * 2.7 / 3.2) < 1e-12"
wrap "$D/benchmark.json" "{\"speed\": 2, \"control\": \"$LAW\", \"gain\": 3}" > "$TMP/x.json"
req "a schedule and a gain" 400 POST /api/sim "$TMP/x.json"
has "... names the gain" '\"gain\"'
# The nonlinear Whipple bicycle (the app layer's run, as sim --model
# nonlinear).  MPRS07 (Meijaard et al. 2007) section 6, Fig. 5: from
# upright at 4.6 m/s with a roll rate of 0.5 rad/s the benchmark's lean
# and steer die out and the forward speed stays within about 4.55 to
# 4.7 m/s; the IFToMM benchmark "uncontrolled bicycle" asks a relative
# energy drift below 1e-3 (well-resolved codes about 1e-6).
wrap "$D/benchmark.json" '{"speed": 4.6, "model": "nonlinear", "x0": [0, 0, 0.5, 0]}' > "$TMP/x.json"
req "nonlinear sim at 4.6 m/s, roll rate 0.5 rad/s" 200 POST /api/sim "$TMP/x.json"
py "... stays upright: fell false, decays, |roll| at 5 s below a quarter of its peak (MPRS07 Fig. 5)" "b['model'] == 'nonlinear' and b['fell'] is False and b['fall_time'] is None and b['stable'] is True and b['decays'] is True and abs(b['phi'][-1]) < 0.25 * b['peak_roll'] and b['rows'] == 501"
py "... forward speed within 4.55 to 4.7 m/s (MPRS07 Fig. 5), energy drift below 1e-6" "4.55 < b['speed_range'][0] and b['speed_range'][1] < 4.7 and b['forward_speed'][0] == 4.6 and b['energy_drift'] < 1e-6"
py "... the contact paths: rear from the origin, front a wheelbase ahead, forward over 5 s" "len(b['rear_x']) == len(b['front_y']) == len(b['yaw']) == 501 and b['rear_x'][0] == 0 and b['rear_y'][0] == 0 and abs(b['front_x'][0] - 1.02) < 1e-9 and 20 < b['rear_x'][-1] < 24"
wrap "$D/benchmark.json" '{"speed": 2, "model": "nonlinear", "x0": [0, 0, 0.5, 0]}' > "$TMP/x.json"
req "nonlinear sim at 2 m/s (below the weave speed)" 200 POST /api/sim "$TMP/x.json"
py "... ends as it falls (sim's rule): the rear wheel leaves the ground, the end time, the rows up to it" "b['ended'] is True and b['end_reason'] == 'rear_wheel_lifts' and b['fell'] is False and 0.5 < b['end_time'] < 5 and abs(b['t'][-1] - b['end_time']) < 1e-12 and b['stable'] is False and 'the rear wheel left the ground' in b['end_message'] and len(b['rear_x']) == b['rows']"
# A request without "step" runs with sim's output step and tolerances (the
# one default, bike_sim_defaults), so the falling run ends where `sim
# --model nonlinear` ends: the same reason, time and rows, every key
# equal (x0 28.6479 deg/s in radians as sim converts it; with a step of
# 5 ms the end time differs in the ninth digit).
X0=$(python3 -c "import math; print(repr(28.6479 * (math.pi / 180.0)))")
wrap "$D/benchmark.json" "{\"speed\": 2, \"model\": \"nonlinear\", \"x0\": [0, 0, $X0, 0]}" > "$TMP/x.json"
req "nonlinear sim at 2 m/s without a step" 200 POST /api/sim "$TMP/x.json"
"$BIKE" sim "$D/benchmark.json" --model nonlinear --speed 2 --x0 0,0,28.6479,0 --json > "$TMP/cli_fall.json" 2> /dev/null || not_ok "cli sim" "exit $?"
py "... ends as sim --model nonlinear --speed 2 --x0 0,0,28.6479,0 (end_reason, end_time, every key)" "same(b, j(T + '/cli_fall.json')) and b['end_reason'] == 'rear_wheel_lifts' and b['step'] == 0.01"
wrap "$D/benchmark.json" '{"speed": 4.6, "model": "nonlinear", "hold_speed": true}' > "$TMP/x.json"
req "nonlinear sim with the speed held" 200 POST /api/sim "$TMP/x.json"
"$BIKE" sim "$D/benchmark.json" --speed 4.6 --model nonlinear --hold-speed --json > "$TMP/cli_nl.json" 2> /dev/null || not_ok "cli sim" "exit $?"
py "... every key equals sim --model nonlinear --hold-speed --json's" "same(b, j(T + '/cli_nl.json')) and b['hold_speed'] is True"
# Fair service: simulations run on the heavy queue (2 threads), not on the
# HTTP threads (4), so while 8 nonlinear 60 s runs are under way a GET
# /api/params answers while most of them still run (on the HTTP threads
# it waited for one of the four it held to end).  How many had ended is
# printed, not judged: on a loaded machine two short runs may end within
# the 0.3 s before the GET (a check on it failed under a load of 15).
wrap "$D/benchmark.json" '{"speed": 4.6, "model": "nonlinear", "x0": [0, 0, 0.5, 0], "duration": 60}' > "$TMP/x.json"
rm -f "$TMP"/load_*.out
pids=
for k in 1 2 3 4 5 6 7 8; do
    curl -s -o "$TMP/load_$k.out" -H 'Content-Type: application/json' --data-binary "@$TMP/x.json" "$URL/api/sim" &
    pids="$pids $!"
done
sleep 0.3
req "while 8 simulations run, GET /api/params answers" 200 GET /api/params
done_before=$(ls "$TMP"/load_*.out 2> /dev/null | wc -l)
if [ "$done_before" -lt 8 ]; then ok "... while simulations still run"; else
    not_ok "fair service" "all 8 simulations ended before GET /api/params answered"; fi
echo "summary: fair service: $done_before of 8 simulations had ended when GET /api/params answered"
wait $pids
n200=$(grep -l '"model":"nonlinear"' "$TMP"/load_*.out 2> /dev/null | wc -l)
if [ "$n200" -eq 8 ]; then ok "... and all 8 are answered"; else not_ok "queued sims" "$n200 of 8 answered"; fi
# Bounded work.  fuzz_serve found a front frame 5.9 m ahead of the rear
# wheel with roll-rate feedback (fuzz/serve/sim_too_fast.req): its 1 s
# took 1.6 s of a core while each refused state restarted the integration
# from the last row; restarted from the last accepted step, it fell over
# at 0.997 s within milliseconds (now its rear wheel leaves the ground at
# 0.836 s).  A steer damper of
# 10^6 N m s/rad (fuzz/serve/sim_stiff.req) is stiff for any explicit
# method: the run ends at the request's work bound (BIKE_API_MAX_RHS)
# with a message (its simulated time far short of the 60 s asked).
for seed in sim_too_fast sim_stiff; do
    sed 's/^[^{]*//' "$root/fuzz/serve/$seed.req" | tr -d '\r' | sed -n '/^{/,$p' > "$TMP/x_$seed.json"
done
req "the fuzz design with a long front frame: answered" 200 POST /api/sim "$TMP/x_sim_too_fast.json"
py "... it ends before 1 s" "b['ended'] is True and b['end_time'] < 1"
req "a design too stiff for the tolerances: answered" 200 POST /api/sim "$TMP/x_sim_stiff.json"
py "... the run ends at the work bound, long before its end" "b['failed'] is True and 'work bound' in b['fail_message'] and b['final_time'] < 5"
wrap "$D/benchmark.json" '{"speed": 2, "model": "whipple"}' > "$TMP/x.json"
req "an unknown model" 400 POST /api/sim "$TMP/x.json"
has "... the CLI's rule" '\"model\": needs \"linear\" or \"nonlinear\"'
wrap "$D/benchmark.json" '{"speed": 2, "hold_speed": true}' > "$TMP/x.json"
req "hold_speed with the linear model" 400 POST /api/sim "$TMP/x.json"
has "... the CLI's rule" 'the linear model runs at a constant speed'
wrap "$D/benchmark.json" '{"speed": 2, "model": "nonlinear", "x0": [1.6, 0, 0, 0]}' > "$TMP/x.json"
req "nonlinear from a roll of 91.7 deg" 400 POST /api/sim "$TMP/x.json"
has "... the model's message (as sim --x0)" '\"x0\": the nonlinear model cannot start there: roll 91.67'
wrap "$D/benchmark.json" '{"speed": 2, "duration": 1000}' > "$TMP/x.json"
req "duration 1000 s" 400 POST /api/sim "$TMP/x.json"
wrap "$D/benchmark.json" '{"speed": 2, "step": 0.001, "duration": 60}' > "$TMP/x.json"
req "60001 rows" 400 POST /api/sim "$TMP/x.json"
has "... the row limit" 'more than 20001 rows'
wrap "$D/benchmark.json" '{"speed": -1}' > "$TMP/x.json"
req "negative speed" 400 POST /api/sim "$TMP/x.json"
wrap "$D/benchmark.json" '{}' > "$TMP/x.json"
req "no speed" 400 POST /api/sim "$TMP/x.json"
wrap "$D/benchmark.json" '{"speed": 2, "x0": [1, 2]}' > "$TMP/x.json"
req "x0 of 2 numbers" 400 POST /api/sim "$TMP/x.json"
# x0 has sim --x0's rule (bike_sim_check_x0: each value of magnitude below
# 1e6 rad, rad/s, where a run ends as blown up): a roll rate of 1500 deg/s
# (26.2 rad/s, refused by the old bound of 10) runs as sim runs it, and one
# beyond the bound is refused in sim's words.
X0=$(python3 -c "import math; print(repr(1500 * (math.pi / 180.0)))")
wrap "$D/benchmark.json" "{\"speed\": 5, \"x0\": [0, 0, $X0, 0]}" > "$TMP/x.json"
req "x0 with a roll rate of 1500 deg/s" 200 POST /api/sim "$TMP/x.json"
"$BIKE" sim "$D/benchmark.json" --speed 5 --x0 0,0,1500 --json > "$TMP/cli_kick.json" 2> /dev/null || not_ok "cli sim --x0 0,0,1500" "exit $?"
py "... every key equals sim --x0 0,0,1500 --json's" "same(b, j(T + '/cli_kick.json')) and b['x0'][2] > 26"
wrap "$D/benchmark.json" '{"speed": 5, "x0": [0, 0, 1e6, 0]}' > "$TMP/x.json"
req "x0 at the blow-up bound 1e6 rad/s" 400 POST /api/sim "$TMP/x.json"
RULE='its roll rate must be finite and of magnitude below 1e+06 rad/s (57295780 deg/s), the bound at which a run ends as blown up'
has "... refused with sim --x0's rule" "request: \\\"x0\\\": $RULE"
if "$BIKE" sim "$D/benchmark.json" --speed 5 --x0 0,0,6e7 > /dev/null 2> "$TMP/err"; then
    not_ok "sim --x0 0,0,6e7 refused" "exit 0"
elif grep -qF -- "--x0 0,0,6e+07,0: $RULE" "$TMP/err"; then
    ok "sim --x0 0,0,6e7: refused with the same rule, naming --x0"
else
    not_ok "sim --x0 0,0,6e7: the same rule" "$(cat "$TMP/err")"
fi
wrap "$D/benchmark.json" '{"speed": 0.5, "control": "none", "duration": 60, "step": 0.01}' > "$TMP/x.json"
req "an exploding response is an outcome" 200 POST /api/sim "$TMP/x.json"
py "... ended (not failed) with the rows before" "b['failed'] is False and b['ended'] is True and b['end_time'] > 0 and b['rows'] > 0 and b['decays'] is False"
wrap "$D/benchmark.json" '{"speed": 2, "feedback": "roll-rate"}' > "$TMP/g.json"
req "gains at 2 m/s" 200 POST /api/gains "$TMP/g.json"
"$BIKE" gains "$D/benchmark.json" --speed 2 --feedback roll-rate --json > "$TMP/cli_g.json" 2> /dev/null || not_ok "cli gains" "exit $?"
py "gains: every key of gains --json but file equals the CLI's, file null" "same(b, j(T + '/cli_g.json')) and b['file'] is None and b['outcome'] == 'chosen'"
py "... and the page's root locus: at most 2,000 samples, 4 branches" "0 < len(b['locus']['k']) <= 2000 and all(len(x) == len(b['locus']['k']) for x in b['locus']['real'] + b['locus']['imag']) and len(b['locus']['real']) == 4"
wrap "$D/benchmark.json" '{"speed": 2, "feedback": "roll-angle"}' > "$TMP/x.json"
req "gains where none stabilizes (roll-angle at 2 m/s)" 200 POST /api/gains "$TMP/x.json"
"$BIKE" gains "$D/benchmark.json" --speed 2 --feedback roll-angle --json > "$TMP/cli_g0.json" 2> /dev/null; rc=$?; [ "$rc" -eq 1 ] || not_ok "cli gains (none: exit 1)" "exit $rc"
py "... every key of gains --json equals the CLI's, in its words" "same(b, j(T + '/cli_g0.json')) and b['outcome'] == 'no gain stabilizes' and b['gain'] is None"
wrap "$D/benchmark.json" '{"speed": 2, "feedback": "yaw"}' > "$TMP/x.json"
req "unknown feedback" 400 POST /api/gains "$TMP/x.json"
wrap "$D/benchmark.json" '{"speeds": [4, 5]}' > "$TMP/x.json"
req "handling at 4 and 5 m/s" 200 POST /api/handling "$TMP/x.json"
"$BIKE" handling "$D/benchmark.json" --speed 4,5 --json > "$TMP/cli_h.json" 2> /dev/null || not_ok "cli handling" "exit $?"
py "handling: every key of handling --json but file equals the CLI's, file null" "same(b, j(T + '/cli_h.json')) and b['file'] is None and len(b['speeds']) == 2"
wrap "$D/benchmark.json" '{"speeds": []}' > "$TMP/x.json"
req "handling without a speed" 400 POST /api/handling "$TMP/x.json"
has "... names the key and the rule" '\"speeds\": must be an array of 1 to 64 speeds'
wrap "$D/benchmark.json" '{"speeds": [5, -1]}' > "$TMP/x.json"
req "handling at a negative speed" 400 POST /api/handling "$TMP/x.json"

# ---- saving ---------------------------------------------------------------
# save FILE [overwrite]: the body saving the benchmark with c = 0.07.
save() {
    ow=
    [ $# -gt 1 ] && ow=', "overwrite": true'
    printf '{"file": "%s", "design": %s%s}\n' "$1" "$(edited c 0.07)" "$ow" > "$TMP/save.json"
}
save new_design.json
req "save a new design" 200 POST /api/design "$TMP/save.json"
py "... not replacing" "b['saved'] and not b['replaced']"
if "$BIKE" eig "$D/new_design.json" --json > "$TMP/new_eig.json" 2> /dev/null; then
    ok "the saved file loads with the CLI"; else not_ok "saved" "$(cat "$D/new_design.json")"; fi
cp "$D/new_design.json" "$TMP/body"
py "... and holds the design" "b['c'] == 0.07 and b['w'] == 1.02"
req "save it again (the server wrote it)" 200 POST /api/design "$TMP/save.json"
py "... replaces it" "b['replaced']"
cp "$D/tms.json" "$TMP/tms.before"
save tms.json
req "save over a file the server did not write" 409 POST /api/design "$TMP/save.json"
has "... asks for overwrite" 'overwrite'
if cmp -s "$D/tms.json" "$TMP/tms.before"; then ok "... and leaves it alone"; else not_ok "tms" "changed"; fi
save tms.json overwrite
req "with overwrite it replaces it" 200 POST /api/design "$TMP/save.json"
save evil.json overwrite
req "overwrite a link: replaces the link" 200 POST /api/design "$TMP/save.json"
if [ ! -L "$D/evil.json" ] && grep -q secret "$TMP/outside/secret.json"; then
    ok "... never its target outside"; else not_ok "link" "target written or link kept"; fi
for n in ../x.json "$TMP/outside/y.json" out/y.json searches/x.json nosuch/x.json .x.json; do
    save "$n"
    case $n in out/*) want=400;; nosuch/*) want=404;; *) want=400;; esac
    req "refused save to $n" $want POST /api/design "$TMP/save.json"
done
if [ ! -e "$TMP/outside/y.json" ] && [ ! -e "$TMP/x.json.saved" ]; then ok "nothing written outside"; else
    not_ok "outside" "written"; fi
if ls -A "$D" | grep -q '^\.'; then not_ok "no temporary files left" "$(ls -A "$D")"; else ok "no temporary files left"; fi
# The page never overwrites what someone else changed: the server
# remembers what it wrote (device, inode, size, modification time).
save mine.json
req "save mine.json" 200 POST /api/design "$TMP/save.json"
printf ' ' >> "$D/mine.json"
cp "$D/mine.json" "$TMP/mine.before"
req "the user edited it: a second save is refused" 409 POST /api/design "$TMP/save.json"
has "... saying it changed since" 'changed since this server wrote it'
if cmp -s "$D/mine.json" "$TMP/mine.before"; then ok "... and the edit is kept"; else not_ok "edit kept" "mine.json rewritten"; fi
save mine.json overwrite
req "... with overwrite it is replaced" 200 POST /api/design "$TMP/save.json"
save mine.json
req "... and is the server's again" 200 POST /api/design "$TMP/save.json"
touch -d '2001-01-01' "$D/mine.json"
req "... touched (same bytes, another time): refused" 409 POST /api/design "$TMP/save.json"
save mine2.json
req "save mine2.json" 200 POST /api/design "$TMP/save.json"
rm "$D/mine2.json"; ln -s benchmark.json "$D/mine2.json"
req "replaced by a link: a second save is refused" 409 POST /api/design "$TMP/save.json"
has "... by a link" 'replaced by a link'
if [ -L "$D/mine2.json" ]; then ok "... the link kept"; else not_ok "link kept" "replaced"; fi
mkdir "$D/adir.json"
save adir.json
req "save onto a folder: 409, not 500" 409 POST /api/design "$TMP/save.json"
has "... is a folder" 'is a folder'
save adir.json overwrite
req "... also with overwrite" 409 POST /api/design "$TMP/save.json"
if [ -d "$D/adir.json" ]; then ok "... the folder kept"; else not_ok "folder" "gone"; fi
rmdir "$D/adir.json"

# ---- configs and the search -------------------------------------------------
req "GET a config" 200 GET "/api/config?file=searches/lowspeed.json"
py "14 variables with bounds" "len(b['variables']) == 14 and b['variables'][0]['name'] == 'w' and b['variables'][0]['lower'] == 0.95"
for c in escape absolute linked; do
    req "config $c: base outside the folder refused" 400 GET "/api/config?file=searches/$c.json"
    lacks "... no absolute path in the message ($c)" "$D"
done
req "status before any search" 200 GET /api/search
py "... idle" "b['state'] == 'idle' and b['run'] == 0"
req "no result yet" 409 GET /api/search/result
printf '{"file": "searches/tiny.json"}' > "$TMP/s.json"
req "start the tiny search" 202 POST /api/search/start "$TMP/s.json"
i=0
while [ $i -lt 1200 ]; do
    curl -s -o "$TMP/body" "$URL/api/search"
    grep -q '"state":"running"' "$TMP/body" || break
    sleep 0.05
    i=$((i + 1))
done
py "the search ends: done" "b['state'] == 'done' and b['evaluations'] > 0"
req "its result" 200 GET /api/search/result
cp "$TMP/body" "$TMP/res.json"
py "winner beside base" "b['winner_design']['name'] == 'tiny_best' and b['base_design']['name'] == 'benchmark' and len(b['variables']) == 3 and b['status']['state'] == 'done'"
cp "$D/searches/tiny.json" "$TMP/tiny_cli.json"
sed -i "s|\"../benchmark.json\"|\"$D/benchmark.json\"|" "$TMP/tiny_cli.json"
"$BIKE" search "$TMP/tiny_cli.json" --out "$TMP/cli_search" --json > "$TMP/cli_s.json" 2> /dev/null || not_ok "cli search" "exit $?"
py "search: every key of search --json equals the API's (the same seed), but the paths and the wall time" "same(b, j(T + '/cli_s.json'), ('config', 'base', 'best_design', 'out', 'seconds')) and b['config'] == 'searches/tiny.json' and b['base'] == 'benchmark.json' and b['verified'] is True and list(b['variables']) == ['c', 'lambda', 'mH']"
cat > "$TMP/long.json" << 'EOF'
{"config": {"name": "long", "base": "benchmark.json",
 "variables": {"c": [0.03, 0.1], "lambda": [0.26, 0.43], "mH": [2, 15]},
 "optimizer": {"starts": 4, "max_evals": 5000000, "threads": 2}}}
EOF
req "start a long posted search" 202 POST /api/search/start "$TMP/long.json"
req "a second search is refused" 409 POST /api/search/start "$TMP/s.json"
has "... one at a time" 'one at a time'
sleep 0.3
req "progress while running" 200 GET /api/search
py "... counts evaluations, the budget at the bound of both front ends (2e7)" "b['state'] == 'running' and b['budget'] == 20000000"
req "cancel it" 202 POST /api/search/cancel "$TMP/s.json"
i=0
while [ $i -lt 400 ]; do
    curl -s -o "$TMP/body" "$URL/api/search"
    grep -q '"state":"running"' "$TMP/body" || break
    sleep 0.05
    i=$((i + 1))
done
py "it stops: cancelled" "b['state'] == 'cancelled'"
req "no result after a cancel" 409 GET /api/search/result
has "... says why" 'cancelled'
req "cancel with nothing running" 409 POST /api/search/cancel "$TMP/s.json"
printf '{"file": "searches/tiny.json", "starts": 1024, "max_evals": 100000000}' > "$TMP/x.json"
req "a search over the server's budget" 400 POST /api/search/start "$TMP/x.json"
printf '{"file": "searches/tiny.json", "starts": 3, "max_evals": 7000000}' > "$TMP/x.json"
req "a search just over the bound of bikedesign search (2.1e7)" 400 POST /api/search/start "$TMP/x.json"
has "... the same bound as the CLI's (without --force)" 'the server runs at most 20000000'
# A candidate of the sweep scorer with 10^6 points costs as 10^6 exact
# ones (about 1 s): 100 of them are 10^8, over the bound.
cat > "$TMP/costly.json" << 'EOF'
{"name": "costly", "base": "../benchmark.json", "variables": {"c": [0.03, 0.1]},
 "scorer": {"method": "sweep", "points": 1000000},
 "optimizer": {"starts": 1, "max_evals": 100}}
EOF
printf '{"config": %s}' "$(cat "$TMP/costly.json")" | sed 's#"\.\./benchmark.json"#"benchmark.json"#' > "$TMP/x.json"
req "a search of 100 candidates of a 10^6-point scorer: costed, over the budget" 400 POST /api/search/start "$TMP/x.json"
has "... says why" 'needs 100000000 evaluations (starts x max_evals x 1000000 points of the sweep scorer)'
cp "$TMP/costly.json" "$D/searches/costly.json"
"$BIKE" search "$D/searches/costly.json" --out "$TMP/costly_out" > /dev/null 2> "$TMP/costly.err"; rc=$?
if [ "$rc" -eq 2 ] && grep -q 'x 1000000 points of the sweep scorer = 1e+08 evaluations' "$TMP/costly.err" && [ ! -e "$TMP/costly_out" ]; then
    ok "... and bikedesign search refuses it the same way (exit 2, nothing written)"; else not_ok "search costed" "exit $rc: $(cat "$TMP/costly.err")"; fi
printf '{"file": "searches/escape.json"}' > "$TMP/x.json"
req "a search whose base escapes" 400 POST /api/search/start "$TMP/x.json"
printf '{"config": {"name": "x", "base": "/etc/passwd", "variables": {"c": [0, 1]}}}' > "$TMP/x.json"
req "a posted config with an absolute base" 400 POST /api/search/start "$TMP/x.json"
lacks "... nothing of the file" "root:"
printf '{"file": "searches/tiny.json", "config": {}}' > "$TMP/x.json"
req "file and config both" 400 POST /api/search/start "$TMP/x.json"
alive "after every bad request"
kill "$PID"
wait "$PID"; rc=$?
if [ "$rc" -eq 0 ]; then ok "SIGTERM stops it (exit 0)"; else not_ok "stop" "exit $rc"; fi

# ---- serve --json: the address as one JSON object, a start failure as the
# error object of every command ---------------------------------------------
"$BIKE" serve --port 0 --designs "$D" --json > "$TMP/serve.out" 2> "$TMP/serve.err" &
PID=$!
i=0
while [ $i -lt 1200 ] && [ ! -s "$TMP/serve.out" ]; do sleep 0.05; i=$((i + 1)); done
sleep 0.1
head -n 1 "$TMP/serve.out" > "$TMP/body"
cp "$TMP/body" "$TMP/serve_json.json"
py "serve --json: the first line is one object {url, host, port, designs, loopback}" "sorted(b) == ['designs', 'host', 'loopback', 'port', 'url'] and b['url'] == 'http://127.0.0.1:%d/' % b['port'] and b['port'] > 0 and b['host'] == '127.0.0.1' and b['designs'] == T + '/designs' and b['loopback'] is True and open(T + '/serve.out').read().count(chr(10)) == 1"
URL=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["url"].rstrip("/"))' "$TMP/serve_json.json")
HOSTPORT=${URL#http://}
req "serve --json: the url answers" 200 GET /api/params
"$BIKE" serve --port "${HOSTPORT##*:}" --designs "$D" --json > "$TMP/body" 2> /dev/null; rc=$?
if [ "$rc" -eq 1 ]; then ok "serve --json on a busy port: exit 1"; else not_ok "busy port" "exit $rc"; fi
py "... prints the error object" "b['command'] == 'serve' and 'cannot listen' in b['error'] and b['exit_code'] == 1"
"$BIKE" serve --designs "$TMP/nosuch" --json > "$TMP/body" 2> /dev/null; rc=$?
py "serve --json with no designs folder: the error object names it (exit 2)" "b['file'] == T + '/nosuch' and b['exit_code'] == 2 and $rc == 2"
kill "$PID"
wait "$PID"; rc=$?
if [ "$rc" -eq 0 ]; then ok "serve --json stops on SIGTERM (exit 0)"; else not_ok "stop --json" "exit $rc"; fi

# ---- the Host rule on other addresses ------------------------------------
# serve_on NAME OPTION...: a server with these options (and --json, the
# scratch designs, --port 0 unless given); sets URL, PORT, PID; its first
# line in $TMP/on_NAME.json, its stderr in $TMP/on_NAME.err.
serve_on() {
    on=$1; shift
    case " $* " in *" --port "*) ;; *) set -- "$@" --port 0;; esac
    "$BIKE" serve --designs "$D" --json "$@" > "$TMP/on_$on.json" 2> "$TMP/on_$on.err" &
    PID=$!
    i=0
    while [ $i -lt 1200 ] && ! grep -q '"url"' "$TMP/on_$on.json" 2> /dev/null; do
        kill -0 "$PID" 2> /dev/null || break
        sleep 0.05; i=$((i + 1))
    done
    URL=$(sed -n 's/.*"url":"\([^"]*\)\/".*/\1/p' "$TMP/on_$on.json")
    PORT=${URL##*:}
}
stop_server() { kill "$PID" 2> /dev/null; wait "$PID" 2> /dev/null; }
# hreq NAME CODE HOST [CURL-ARGS...]: GET /api/designs with this Host
# header (through $URL).
hreq() { name=$1; want=$2; h=$3; shift 3; req "$name" "$want" GET /api/designs - -H "Host: $h" "$@"; }

# A wildcard address: the machine's addresses and localhost; a page of
# another site whose name was pointed at this machine (DNS rebinding)
# names its own host in Host and Origin, and may not save a design.
serve_on any --host 0.0.0.0
cp "$TMP/on_any.json" "$TMP/body"
py "--host 0.0.0.0: not loopback" "b['loopback'] is False and b['host'] == '0.0.0.0'"
if grep -q 'warning: .* is reachable from the network and has no login' "$TMP/on_any.err"; then
    ok "... warns on stderr (with --json too)"; else not_ok "warning" "$(cat "$TMP/on_any.err")"; fi
req "... the printed URL answers" 200 GET /api/params
hreq "... Host 127.0.0.1" 200 "127.0.0.1:$PORT"
hreq "... Host localhost" 200 "localhost:$PORT"
own=$(hostname -I 2> /dev/null | awk '{print $1}')
if [ -n "$own" ]; then hreq "... Host one of the machine's addresses ($own)" 200 "$own:$PORT"; fi
save rebound.json
req "... a DNS-rebinding page cannot save (Host attacker.example)" 403 POST /api/design "$TMP/save.json" -H "Host: attacker.example:$PORT" -H "Origin: http://attacker.example:$PORT"
if [ ! -e "$D/rebound.json" ]; then ok "... nothing written"; else not_ok "rebinding" "rebound.json written"; fi
hreq "... nor read" 403 "attacker.example:$PORT"
stop_server
serve_on allow --host 0.0.0.0 --allow-host Bikes.Example,192.0.2.99
hreq "--allow-host: a name allowed" 200 "bikes.example:$PORT"
hreq "... an address allowed" 200 "192.0.2.99:$PORT"
hreq "... another still refused" 403 "attacker.example:$PORT"
stop_server

# The IPv4 loopback as an IPv6 socket sees it is loopback.
serve_on mapped --host ::ffff:127.0.0.1
cp "$TMP/on_mapped.json" "$TMP/body"
py "--host ::ffff:127.0.0.1: loopback" "b['loopback'] is True and b['url'] == 'http://[::ffff:127.0.0.1]:%d/' % b['port']"
if [ -s "$TMP/on_mapped.err" ]; then not_ok "... no warning" "$(cat "$TMP/on_mapped.err")"; else ok "... no warning"; fi
req "... the printed URL answers" 200 GET /api/params
hreq "... Host 127.0.0.1" 200 "127.0.0.1:$PORT"
hreq "... a foreign Host refused" 403 "attacker.example:$PORT"
stop_server

# Port 80 (browsers leave it out of Host) on another loopback address
# (its printed URL must answer): 127.0.0.X, another X when busy.
if [ "$(id -u)" -eq 0 ]; then
    for x in $(python3 -c 'import random; print(*random.sample(range(2, 255), 5))'); do
        serve_on p80 --host "127.0.0.$x" --port 80
        [ -n "$URL" ] && break
    done
    if [ -n "$URL" ]; then
        req "--host 127.0.0.$x --port 80: the printed URL answers" 200 GET /api/params
        code=$(curl -s -o "$TMP/body" -w '%{http_code}' "http://127.0.0.$x/api/params")
        if [ "$code" = 200 ]; then ok "... and http://127.0.0.$x/ (Host without a port)"; else
            not_ok "port 80" "HTTP $code: $(head -c 300 "$TMP/body")"; fi
        code=$(curl -s -o "$TMP/body" -w '%{http_code}' -H "Origin: http://127.0.0.$x" -H 'Content-Type: application/json' -d '{}' "http://127.0.0.$x/api/search/cancel")
        if [ "$code" = 409 ]; then ok "... its Origin without a port too"; else
            not_ok "port 80 origin" "HTTP $code: $(head -c 300 "$TMP/body")"; fi
        stop_server
    else
        not_ok "port 80" "no server: $(cat "$TMP/on_p80.err")"
    fi
else
    echo "summary: port 80 skipped (not root)"
fi

# The folder moved after the server opened it: a config and its base
# design both come from where the server opened (its descriptor), not
# one of them from a new folder of the old name.
mkdir -p "$TMP/mv1/searches"
cp "$D/benchmark.json" "$TMP/mv1/benchmark.json"
printf '{"name": "m", "base": "../benchmark.json", "variables": {"c": [0.03, 0.1]}}' > "$TMP/mv1/searches/m.json"
D0=$D; D=$TMP/mv1
serve_on moved
D=$D0
mv "$TMP/mv1" "$TMP/mv2"
mkdir -p "$TMP/mv1/searches"
cp "$TMP/mv2/searches/m.json" "$TMP/mv1/searches/m.json"
sed 's/"w": *1.02/"w": 1.5/' "$D/benchmark.json" > "$TMP/mv1/benchmark.json"
req "a moved folder: GET /api/config" 200 GET "/api/config?file=searches/m.json"
py "... its base design from the same folder (w 1.02, not the new folder's 1.5)" "b['base_design']['w'] == 1.02"
stop_server

# Stopping an idle server is prompt: SIGTERM to its exit (status 0, as
# --help says) within 0.5 s.  A bound on latency, not a benchmark: the
# stop waits on nothing when no request is in flight (measured 3 to 16 ms,
# under strace too); 0.5 s leaves a loaded machine a wide margin, and a
# wait of the order of a poll timeout, a join or a sleep (1 s) exceeds it.
serve_on idle
req "an idle server: answers" 200 GET /api/params
sleep 0.3
t0=$(date +%s%N)
kill "$PID"
wait "$PID"; rc=$?
ms=$((($(date +%s%N) - t0) / 1000000))
if [ "$rc" -eq 0 ] && [ "$ms" -lt 500 ]; then ok "... stops on SIGTERM within 0.5 s (exit 0)"; else
    not_ok "idle stop" "exit $rc after $ms ms"; fi

# Out of descriptors (ulimit -n 32, 50 connections held open, sending
# nothing): accept4 fails with EMFILE while the listening socket stays
# readable, and the server leaves it alone for 100 ms at a time instead of
# calling accept4 at full speed (it took 1.5 s of CPU in 2 s before; the
# bound of 0.5 s is a property, not a timing: a back-off costs a few ms),
# says so once under --log, answers again once they close, and stops
# cleanly.
rm -f "$TMP/on_fd.json"
(ulimit -n 32 && exec "$BIKE" serve --port 0 --designs "$D" --json --log > "$TMP/on_fd.json" 2> "$TMP/on_fd.err") &
PID=$!
i=0
while [ $i -lt 1200 ] && ! grep -q '"url"' "$TMP/on_fd.json" 2> /dev/null; do
    kill -0 "$PID" 2> /dev/null || break
    sleep 0.05; i=$((i + 1))
done
PORT=$(sed -n 's/.*"port":\([0-9]*\).*/\1/p' "$TMP/on_fd.json")
if [ -n "$PORT" ]; then
    python3 "$root/tests/serve/raw_http.py" flood 127.0.0.1 "$PORT" "$PID" 50 > "$TMP/flood.out" 2>&1
    if python3 -c 'import re, sys; m = re.search(r"^cpu: ([0-9.]+) s", open(sys.argv[1]).read(), re.M); sys.exit(not (m and float(m.group(1)) < 0.5))' "$TMP/flood.out"; then
        ok "ulimit -n 32, 50 connections held: no busy loop (< 0.5 s of CPU in 2 s)"; else not_ok "EMFILE busy loop" "$(cat "$TMP/flood.out")"; fi
    if grep -qx 'after: 200' "$TMP/flood.out"; then ok "... answers once they close"; else
        not_ok "EMFILE after" "$(cat "$TMP/flood.out")"; fi
    n=$(grep -c '^(accept) Too many open files: no new connection for 100 ms at a time' "$TMP/on_fd.err")
    if [ "$n" -eq 1 ]; then ok "... says so once under --log"; else
        not_ok "EMFILE log" "$n lines: $(head -c 400 "$TMP/on_fd.err")"; fi
    kill "$PID"
    wait "$PID"; rc=$?
    if [ "$rc" -eq 0 ] && grep -q 'stopping (signal 15)' "$TMP/on_fd.err"; then ok "... and stops cleanly on SIGTERM (exit 0)"; else
        not_ok "EMFILE stop" "exit $rc: $(tail -c 300 "$TMP/on_fd.err")"; fi
else
    not_ok "EMFILE" "no server under ulimit -n 32: $(cat "$TMP/on_fd.err")"
    kill "$PID" 2> /dev/null; wait "$PID" 2> /dev/null
fi

# Bad usage: exit 2 with the error object naming the option.
"$BIKE" serve --host 256.1.1.1 --json > "$TMP/body" 2> /dev/null; rc=$?
py "--host 256.1.1.1: bad usage (exit 2), the option named" "b['option'] == '--host' and b['exit_code'] == 2 and $rc == 2"
"$BIKE" serve --allow-host bad_name --json > "$TMP/body" 2> /dev/null; rc=$?
py "--allow-host bad_name: bad usage (exit 2)" "b['option'] == '--allow-host' and b['exit_code'] == 2 and $rc == 2"

echo "summary: API checks $(($(date +%s) - T0)) s"
T0=$(date +%s)
# ---- a short session under valgrind: no leak, no memory error -------------
if command -v valgrind > /dev/null 2>&1 && ! grep -aq __asan_init "$BIKE"; then
    OPENBLAS_NUM_THREADS=1 start_server valgrind -q --leak-check=full \
        --errors-for-leak-kinds=definite,indirect --error-exitcode=99 \
        --log-file="$TMP/vg.log"
    if [ -n "$URL" ]; then
        req "valgrind: designs" 200 GET /api/designs
        req "valgrind: eig" 200 POST /api/eig "$TMP/eig.json"
        req "valgrind: sim" 200 POST /api/sim "$TMP/sim.json"
        req "valgrind: huge body" 413 POST /api/eig "$TMP/big.json"
        printf '{"design": ' > "$TMP/x.json"
        req "valgrind: truncated" 400 POST /api/eig "$TMP/x.json"
        # (The save before the search: under valgrind the search's
        # threads can hold the server past the connection timeout.)
        save valgrind_design.json
        req "valgrind: save" 200 POST /api/design "$TMP/save.json"
        # A long search, cancelled by the stop (the verification of a
        # finished one takes a minute under valgrind).
        req "valgrind: search" 202 POST /api/search/start "$TMP/long.json"
        sleep 1
        kill "$PID"
        wait "$PID"; rc=$?
        if [ "$rc" -eq 0 ]; then ok "valgrind: no leak or memory error"; else
            not_ok "valgrind" "exit $rc: $(grep -m 20 '==' "$TMP/vg.log")"; fi
    else
        not_ok "valgrind" "server did not start: $(cat "$TMP/serve.err")"
    fi
fi

echo "summary: valgrind session $(($(date +%s) - T0)) s"
T0=$(date +%s)
# ---- the page in headless Chromium ----------------------------------------
if [ ! -x /usr/bin/chromium ]; then
    not_ok "chromium" "not installed (make deps installs it)"
else
    rm -rf "$D" && cp -r "$root/designs" "$D"
    shots=${SERVE_SHOTS:-$TMP/shots}
    if python3 "$root/tests/serve/page_test.py" "$BIKE" "$D" "$shots" > "$TMP/page.log" 2>&1; then
        cat "$TMP/page.log"
    else
        cat "$TMP/page.log"
        grep '^not ok' "$TMP/page.log" >> "$TMP/failed"
        not_ok "page scenario" "see above"
    fi
fi
echo "summary: page scenario $(($(date +%s) - T0)) s"
run_checks
if [ -s "$TMP/failed" ]; then
    echo "failed checks:"
    cat "$TMP/failed"
fi
finish
