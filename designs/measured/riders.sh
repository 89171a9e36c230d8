#!/bin/sh
# designs/measured/riders.sh BIKEDESIGN: writes what the measured designs
# carry beside their parameters, as bikedesign writes it:
# - each design's "description": what the bicycle is (from the package's
#   files and notes and the works that measured it), then how its
#   correlations were computed; the table below, written into the design by
#   `import --description` (the design's "description" line is replaced);
# - for the bicycles on which BicycleParameters places a rider (its
#   rider_on_bike: Jason on Browser, Browserins, Rigid and Balanceassistv1,
#   Charlie on Rigidcl, Child on Gyro) that rider, described apart
#   ("included": false: the 26 parameters stay the bicycle's), and the
#   bicycle's fit geometry ("fit"): the "rider" and "fit" that `import
#   --rider` writes from the package's raw files (tests/data/), the rider
#   under the exact rule.
# Run from the repository's root; rewrites each design in place (run again
# on them, it writes the same bytes).
set -eu
bin=${1:-./bikedesign}
BP=tests/data/bp/bicycles
RD=tests/data/riders
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# The descriptions: a design's name, a tab, its description (no final
# period: a report may put the description in a sentence).
cat > "$tmp/descriptions" << 'END'
balanceassistv1	A Gazelle Grenoble/Arroyo e-bike with a steering motor (balance assist v1), measured without rider. The correlations of the parameters ("correlation") are computed by bikedesign import from the same bicycle's raw measurements, bicycles/Balanceassistv1/RawData/Balanceassistv1Measured.txt, to first order (the parameter file keeps only standard deviations; its values and standard deviations are rounded, up to 36 % for the deviations, so these are the correlations of the unrounded raw-data parameters)
browser	Batavus Browser, a Dutch city bicycle, measured without rider by Moore et al. (2009). The correlations of the parameters ("correlation") are computed by bikedesign import from the same bicycle's raw measurements, bicycles/Browser/RawData/BrowserMeasured.txt, to first order (the parameter file keeps only standard deviations)
browserins	The Batavus Browser with its instrumentation, measured without rider by Moore et al. (2009). The correlations of the parameters ("correlation") are computed by bikedesign import from the same bicycle's raw measurements, bicycles/Browserins/RawData/BrowserinsMeasured.txt, to first order (the parameter file keeps only standard deviations)
crescendo	Batavus Crescendo, measured without rider by Moore et al. (2009). The correlations of the parameters ("correlation") are computed by bikedesign import from the same bicycle's raw measurements, bicycles/Crescendo/RawData/CrescendoMeasured.txt, to first order (the parameter file keeps only standard deviations)
fisher	A Gary Fisher mountain bicycle, measured without rider by Moore et al. (2009). The correlations of the parameters ("correlation") are computed by bikedesign import from the same bicycle's raw measurements, bicycles/Fisher/RawData/FisherMeasured.txt, to first order (the parameter file keeps only standard deviations)
gyro	Gyro, a small bicycle (wheels of 0.15 m radius, a wheelbase of 0.55 m) with a flywheel in its front wheel, on which BicycleParameters seats its rider Child; the package names neither its make nor who measured it. The correlations of the parameters ("correlation") come from the same raw measurements, to first order, computed by bikedesign import
pista	Bianchi Pista, a track bicycle, measured without rider by Moore et al. (2009). The correlations of the parameters ("correlation") are computed by bikedesign import from the same bicycle's raw measurements, bicycles/Pista/RawData/PistaMeasured.txt, to first order (the parameter file keeps only standard deviations)
rigid	The Davis instrumented bicycle with its rigid rider harness, measured without rider by Moore (2012). The correlations of the parameters ("correlation") are computed by bikedesign import from the same bicycle's raw measurements, bicycles/Rigid/RawData/RigidMeasured.txt, to first order, with the package's rule for the steer axis tilt (the parameter file keeps only standard deviations)
rigidcl	The Davis instrumented bicycle as set up for Luke and Charlie's experiments (the rigid rider harness and the seat at their position; only the frame masses and pendulum periods differ from Rigid's), measured without rider by Moore (2012). The correlations of the parameters ("correlation") come from the same raw measurements, to first order, computed by bikedesign import
silver	Silver, a bicycle of the BicycleParameters package whose files name neither its make nor who measured it; no uncertainties (its Parameters file has none) and no correlations (its raw file holds no bicycle)
stratos	Batavus Stratos, measured without rider by Moore et al. (2009). The correlations of the parameters ("correlation") come from the same raw measurements, to first order, computed by bikedesign import
yellow	Yellow, a bicycle the package names no further, measured without rider by Moore et al. (2009). The correlations of the parameters ("correlation") are computed by bikedesign import from the same bicycle's raw measurements, bicycles/Yellow/RawData/YellowMeasured.txt, to first order (the parameter file keeps only standard deviations)
yellowrev	Yellow with its fork reversed (a trail of 0.180 m instead of 0.047 m), measured without rider by Moore et al. (2009). The correlations of the parameters ("correlation") are computed by bikedesign import from the same bicycle's raw measurements, bicycles/Yellowrev/RawData/YellowrevMeasured.txt, to first order (the parameter file keeps only standard deviations)
END
while IFS='	' read -r name text; do
    bike=$(printf '%s' "$name" | cut -c1 | tr a-z A-Z)$(printf '%s' "$name" | cut -c2-)
    f=$BP/$bike/Parameters/${bike}Benchmark.txt
    [ -f "$f" ] || f=$BP/$bike/RawData/${bike}Measured.txt
    "$bin" import "$f" --description "$text" -o "$tmp/described.json" \
        --force > /dev/null 2>&1
    grep '^  "description": ' "$tmp/described.json" > "$tmp/line"
    d=designs/measured/$name.json
    # io.c writes "description" after "name".
    awk -v line="$tmp/line" '
        /^  "description": / { next }
        { print }
        /^  "name": / { while ((getline l < line) > 0) print l }' "$d" \
        > "$tmp/new.json"
    mv "$tmp/new.json" "$d"
done < "$tmp/descriptions"
for pair in browser:Browser:Jason browserins:Browserins:Jason \
    rigid:Rigid:Jason balanceassistv1:Balanceassistv1:Jason \
    rigidcl:Rigidcl:Charlie gyro:Gyro:Child; do
    name=${pair%%:*}
    rest=${pair#*:}
    bike=${rest%%:*}
    rider=${rest#*:}
    "$bin" import "$BP/$bike/RawData/${bike}Measured.txt" \
        --rider "$RD/$rider/RawData/${rider}YeadonMeas.txt" \
        --rider-config "$RD/$rider/RawData/${rider}${bike}YeadonCFG.txt" \
        -o "$tmp/ridden.json" --force > /dev/null 2>&1
    # The members "rider" and "fit" of the ridden design (io.c writes them
    # after the 26 parameters, before "uncertainty"), the rider apart.
    sed -n '/^  "rider": {$/,/^  "fit": /p' "$tmp/ridden.json" |
        sed 's/^    "included": true,$/    "included": false,/' > "$tmp/members"
    d=designs/measured/$name.json
    # (Again: the rider and fit it has are replaced.)
    sed '/^  "rider": {$/,/^  "fit": /d' "$d" > "$tmp/old.json"
    awk -v members="$tmp/members" '
        /^  "uncertainty": \{$/ && !done {
            while ((getline line < members) > 0) print line
            done = 1
        }
        { print }' "$tmp/old.json" > "$tmp/new.json"
    # The design must read back, and carry the rider apart.
    "$bin" eig "$tmp/new.json" > "$tmp/eig.txt" 2> /dev/null
    grep -q "without rider (rider $rider," "$tmp/eig.txt"
    mv "$tmp/new.json" "$d"
done
