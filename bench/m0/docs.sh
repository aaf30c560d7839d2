#!/usr/bin/env bash
# docs.sh OUT TABLES_DOC SIZES_DOC: splices a finished m0-bench run's tables (in OUT, build/m0-bench)
# into the docs, so their tables are always the last run's (./build.sh m0-bench --docs):
#   TABLES_DOC (docs/m0-bench.md)  <!-- m0-bench:begin ... --> ... <!-- m0-bench:end -->
#                                  gets OUT/m0-bench.md (tables.awk)
#   SIZES_DOC (docs/performance.md) <!-- m0-sizes:begin ... --> ... <!-- m0-sizes:end -->
#                                  gets OUT/m0-sizes.md up to the end of its table (the per-symbol
#                                  lists stay in OUT)
# Everything outside the markers is left as it is. Fails, leaving the docs unchanged, when a marker
# pair or an input file is missing.
set -euo pipefail
out=$1
tables_doc=$2
sizes_doc=$3
for f in "$out/m0-bench.md" "$out/m0-sizes.md"; do
    [ -f "$f" ] || { echo "m0-bench --docs: $f missing (run ./build.sh m0-bench first)"; exit 1; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The size table without the per-program symbol lists that follow it.
awk '/^\|/ { table = 1 } table && !/^\|/ { exit } { print }' "$out/m0-sizes.md" >"$work/sizes"

# splice DOC NAME FILE: the lines of DOC between NAME's markers become FILE's lines, set off by blank
# lines (so a table ends before the end marker); the result in $work/NAME.
splice() {
    awk -v name="$2" -v file="$3" '
        index($0, "<!-- " name ":begin") == 1 {
            print; print ""; while ((getline line < file) > 0) print line; close(file); inside = 1; begun = 1
            next }
        index($0, "<!-- " name ":end") == 1 { print ""; inside = 0; ended = 1 }
        !inside { print }
        END { exit !(begun && ended && !inside) }' "$1" >"$work/$2" ||
        { echo "m0-bench --docs: $1 has no <!-- $2:begin --> ... <!-- $2:end --> pair"; exit 1; }
}
splice "$tables_doc" m0-bench "$out/m0-bench.md"
splice "$sizes_doc" m0-sizes "$work/sizes"
cp "$work/m0-bench" "$tables_doc"
cp "$work/m0-sizes" "$sizes_doc"
echo "m0-bench --docs: $tables_doc and $sizes_doc have the tables of $out"
