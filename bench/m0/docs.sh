#!/usr/bin/env bash
# docs.sh OUT DOC: splices a finished m0-bench run's tables (in OUT, build/m0-bench) into DOC
# (docs/performance.md), so the doc's tables are always the last run's (./build.sh m0-bench --docs).
#   <!-- m0-bench:begin ... -->  ...  <!-- m0-bench:end -->   gets OUT/m0-bench.md (tables.awk)
#   <!-- m0-sizes:begin ... -->  ...  <!-- m0-sizes:end -->   gets OUT/m0-sizes.md up to the end of its
#                                                             table (the per-symbol lists stay in OUT)
# Everything outside the markers is left as it is. Fails, leaving DOC unchanged, when a marker pair
# or an input file is missing.
set -euo pipefail
out=$1
doc=$2
for f in "$out/m0-bench.md" "$out/m0-sizes.md"; do
    [ -f "$f" ] || { echo "m0-bench --docs: $f missing (run ./build.sh m0-bench first)"; exit 1; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$doc" "$work/doc"
# The size table without the per-program symbol lists that follow it.
awk '/^\|/ { table = 1 } table && !/^\|/ { exit } { print }' "$out/m0-sizes.md" >"$work/sizes"

# splice NAME FILE: the lines between NAME's markers become FILE's lines, set off by blank lines
# (so a table ends before the end marker).
splice() {
    awk -v name="$1" -v file="$2" '
        index($0, "<!-- " name ":begin") == 1 {
            print; print ""; while ((getline line < file) > 0) print line; close(file); inside = 1; begun = 1
            next }
        index($0, "<!-- " name ":end") == 1 { print ""; inside = 0; ended = 1 }
        !inside { print }
        END { exit !(begun && ended && !inside) }' "$work/doc" >"$work/next" ||
        { echo "m0-bench --docs: $doc has no <!-- $1:begin --> ... <!-- $1:end --> pair"; exit 1; }
    mv "$work/next" "$work/doc"
}
splice m0-bench "$out/m0-bench.md"
splice m0-sizes "$work/sizes"
cp "$work/doc" "$doc"
echo "m0-bench --docs: $doc has the tables of $out"
