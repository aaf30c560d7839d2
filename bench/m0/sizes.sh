#!/usr/bin/env bash
# sizes.sh OUT: the firmware size table (markdown) from a finished m0-bench run in OUT (build/m0-bench):
# code bytes per cortex-m0 program (code_bytes.sh) against issue 12's targets, the RAM of its bunny rows
# split into buffers, vertex cache, other static RAM and measured stack, and, for every program over its
# target, the largest symbols (arm-none-eabi-nm --size-sort).
set -euo pipefail
out=$1
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
dir="$out/cortex-m0/bench/m0"
kib() { awk -v b="$1" 'BEGIN { printf "%.1f", b / 1024 }'; }

# program, what it links, target in KiB (0: none)
programs=(
    "flat|flat only, features fixed (specular)|0"
    "gouraud|gouraud only, features fixed|12"
    "phong|phong only, features fixed|20"
    "combined|combined only (k at run time), features fixed|20"
    "adaptive|adaptive only (budget at run time), features fixed|24"
    "all|all five modes chosen at run time, features fixed|40"
    "all_features|all five modes and all 8 feature sets chosen at run time|40"
)
echo "Code: cortex-m0, -Os, without the mesh data (bench/m0/code_bytes.sh); RAM: the bunny rows of the"
echo "program's mode (buffers + vertex cache + other static RAM + measured stack), in bytes."
echo
echo "| program | links | code bytes | KiB | target | RAM full frame | RAM 16-line bands | RAM 8-line bands |"
echo "|---|---|---:|---:|---:|---|---|---|"
missed=()
for p in "${programs[@]}"; do
    IFS='|' read -r name what target <<<"$p"
    code=$(bash "$here/code_bytes.sh" "$dir/m0bench_$name")
    verdict="-"
    if [ "$target" -gt 0 ]; then
        if [ "$code" -le $((target * 1024)) ]; then verdict="<= $target KiB: met"
        else verdict="<= $target KiB: over by $(kib $((code - target * 1024))) KiB"; missed+=("$name"); fi
    fi
    ram=("-" "-" "-")
    txt="$out/cortex-m0/$name.txt"
    if [ -f "$txt" ]; then
        static=$(awk -F, '$1 == "static" { print $2 }' "$txt")
        i=0
        for band in 0 16 8; do
            # the first row at this band (adaptive: 1 LSB); RAM = buffers + cache + static + stack
            ram[i]=$(awk -F, -v band=$band -v st="$static" '$1 == "row" && $2 == "bunny" && $6 == band {
                lines = band > 0 ? band : 240
                printf "%d = %d + %d + %d + %d", $9, 240 * lines * 4, $12, st, $11; exit }' "$txt")
            i=$((i + 1))
        done
    fi
    echo "| m0bench_$name | $what | $code | $(kib "$code") | $verdict | ${ram[0]} | ${ram[1]} | ${ram[2]} |"
done
for name in "${missed[@]}"; do
    echo
    echo "Largest symbols of m0bench_$name (arm-none-eabi-nm --size-sort -S -C, bytes; mesh data left out):"
    echo
    arm-none-eabi-nm --size-sort -S -C --defined-only "$dir/m0bench_$name" |
        awk '$3 ~ /^[TtWwRrVv]$/ && $4 !~ /^m0_(bunny|teapot|sphere)/' | tail -8 | tac |
        while read -r _ size _ sym; do echo "- $((16#$size)) \`${sym:0:110}\`"; done
done
