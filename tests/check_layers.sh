#!/bin/sh
# check_layers.sh: the layering rule of ARCHITECTURE.md, checked.
#
# The layers, lowest first: core io app report cli.  A file under
# src/LAYER/ or include/LAYER/ may include the project headers of its own
# layer and of lower layers only; a header that is in no layer is an
# error.  The core uses neither cJSON nor PLplot.  Run from the top of the
# repository (make check-layers); exits 1 on a violation, naming the file,
# the line and the header.  tests/cli/test_layers.sh shows that it fails.
set -u
root=${1:-.}
cd "$root" || exit 2
layers="core io app report cli"
# The headers the Makefile writes into $(BUILD)/gen/.
generated="version.h"
rank() {
    i=0
    for l in $layers; do
        [ "$l" = "$1" ] && { echo "$i"; return; }
        i=$((i + 1))
    done
    echo -1
}
bad=0
# Which layer holds each project header.
hdr_layer() {
    for l in $layers; do
        [ -f "include/$l/$1" ] && { echo "$l"; return; }
    done
    echo ""
}
for l in $layers; do
    r=$(rank "$l")
    for f in $(find "src/$l" "include/$l" -name '*.[ch]' 2>/dev/null | sort); do
        grep -n '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' "$f" |
        while IFS= read -r line; do
            n=${line%%:*}
            h=$(printf '%s\n' "$line" | sed 's/.*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/')
            hl=$(hdr_layer "$(basename "$h")")
            if [ -z "$hl" ]; then
                # A private header beside the source file is fine.
                [ -f "$(dirname "$f")/$h" ] && continue
                # Headers the Makefile generates (build/gen/) belong to the
                # one file that includes them.
                case " $generated " in *" $h "*) continue ;; esac
                echo "$f:$n: \"$h\" is in no layer (include/<layer>/)"
                echo x
                continue
            fi
            if [ "$(rank "$hl")" -gt "$r" ]; then
                echo "$f:$n: $l includes \"$h\" of the higher layer $hl"
                echo x
            fi
        done
    done
done > "${TMPDIR:-/tmp}/check_layers.$$" 2>&1
if grep -q '^x$' "${TMPDIR:-/tmp}/check_layers.$$"; then
    grep -v '^x$' "${TMPDIR:-/tmp}/check_layers.$$" >&2
    bad=1
fi
rm -f "${TMPDIR:-/tmp}/check_layers.$$"
if grep -rlE 'cJSON|plplot' src/core include/core >/dev/null 2>&1; then
    echo "src/core uses cJSON or PLplot:" \
        "$(grep -rlE 'cJSON|plplot' src/core include/core | tr '\n' ' ')" >&2
    bad=1
fi
if [ "$bad" -ne 0 ]; then
    echo "check_layers: FAILED (a lower layer may not use a higher one)" >&2
    exit 1
fi
echo "check_layers: ok ($(find src include -name '*.[ch]' | wc -l) files," \
    "layers $layers)"
