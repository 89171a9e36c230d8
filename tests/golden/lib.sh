# tests/golden/lib.sh: runs the cases of tests/golden/cases.txt (sourced
# by tests/cli/test_golden.sh and tests/golden/update.sh).  Needs BIKE
# (the binary, absolute) and GOLDEN_ROOT (the repository's top folder).

GOLDEN_DIR=$GOLDEN_ROOT/tests/golden

# golden_cases: the case lines of cases.txt as NAME<TAB>EXIT<TAB>FILES<TAB>ARGS.
golden_cases() {
    awk -F ' *[|] *' '!/^#/ && NF == 4 { printf "%s\t%s\t%s\t%s\n", $1, $2, $3, $4 }' \
        "$GOLDEN_DIR/cases.txt"
}

# golden_run W NAME ARGS: runs bikedesign ARGS from the top folder with
# {W} and {OUT} replaced (OUT = W/NAME/out); stdout goes to
# W/NAME/stdout.json, stderr to W/NAME/stderr.txt.  Prints the exit code.
golden_run() {
    w=$1; name=$2; args=$3
    rm -rf "$w/$name"
    mkdir -p "$w/$name"
    # shellcheck disable=SC2086
    set -- $(printf '%s\n' "$args" |
        sed -e "s#{OUT}#$w/$name/out#g" -e "s#{W}#$w#g")
    (cd "$GOLDEN_ROOT" && "$BIKE" "$@") > "$w/$name/stdout.json" \
        2> "$w/$name/stderr.txt" < /dev/null
    echo $?
}
