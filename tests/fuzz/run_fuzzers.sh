#!/usr/bin/env bash
# run_fuzzers.sh BUILD_DIR SECONDS: run every q3d_fuzz_* for SECONDS each from a scratch corpus.
# A crash, a sanitizer report or a leak fails the run (libFuzzer exits non-zero) and leaves the
# reproducer in BUILD_DIR/fuzz-artifacts/.
set -euo pipefail
build=$1
seconds=${2:-30}
art="$build/fuzz-artifacts"
mkdir -p "$art"
found=0
for f in "$build"/tests/fuzz/q3d_fuzz_*; do
    [ -x "$f" ] || continue
    found=1
    name=$(basename "$f")
    corpus="$build/fuzz-corpus/$name"
    mkdir -p "$corpus"
    echo "fuzz: $name for ${seconds}s"
    "$f" -max_total_time="$seconds" -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
         -artifact_prefix="$art/$name-" "$corpus" 2>"$build/$name.log" || {
        tail -n 40 "$build/$name.log"; echo "fuzz: $name FAILED"; exit 1; }
    grep -E '^stat::number_of_executed_units' "$build/$name.log" || true
done
[ $found -eq 1 ] || { echo "fuzz: no fuzz targets were built"; exit 1; }
echo "fuzz: all passed"
