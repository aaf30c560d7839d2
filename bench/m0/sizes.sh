#!/usr/bin/env bash
# sizes.sh OUT: the firmware size table (markdown) from a finished m0-bench run in OUT (build/m0-bench):
# code bytes per cortex-m0 program (code_bytes.sh) against its target (the programs list below), the
# RAM of its bunny rows split into buffers, vertex cache, other static RAM and measured stack, and, for
# every program over its target, the largest symbols (arm-none-eabi-nm --size-sort).
set -euo pipefail
out=$1
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
dir="$out/cortex-m0/bench/m0"
kib() { awk -v b="$1" 'BEGIN { printf "%.1f", b / 1024 }'; }
# The benchmark's own code inside code_bytes: main (the row loops, inlined), the CRC, the counter, the
# text output and the start-up (with its stack paint and high-water scan); scene set-up (set_camera,
# set_lighting) is what a firmware needs too.
harness_bytes() {
    arm-none-eabi-nm -S -C --defined-only "$1" | awk '
        $3 ~ /^[TtWwRr]$/ {
            name = $0; sub(/^[^ ]+ [^ ]+ [^ ]+ /, "", name)
            if (name ~ /^main$|^q3d_(reset_handler|fault_handler|fw_write|fw_exit|fw_stack_(paint|used|reserved)|vectors)|^(m0bench::(line|fill_stack|known_loop)|q3d::crc32)|anonymous namespace\)::(consume|full_frame|banded_frame|run_row|run_mode|print_row|static_ram|paint_below_sp)/)
                s += ("0x" $2) + 0 }
        END { print s + 0 }'
}

# "name<TAB>bytes" of every defined code or const symbol but the mesh data.
nm_rows() {
    arm-none-eabi-nm -S -C --defined-only "$1" | awk '$3 ~ /^[TtWwRrVv]$/ {
        name = $0; sub(/^[^ ]+ [^ ]+ [^ ]+ /, "", name)
        if (name !~ /^m0_(bunny|teapot|sphere|icosphere)/) printf "%s\t%d\n", name, ("0x" $2) + 0 }'
}

# program, what it links, target in KiB (0: none)
programs=(
    "flat|flat only, features fixed (specular)|0"
    "gouraud|gouraud only, features fixed|12"
    "phong|phong only, features fixed|20"
    "combined|combined only (k at run time), features fixed|20"
    "adaptive|adaptive only (budget at run time), features fixed|24"
    "all|all five modes chosen at run time, features fixed|40"
    "all_features|all five modes and all 16 feature sets chosen at run time|40"
)
echo "Code: cortex-m0, -Os, without the mesh data (bench/m0/code_bytes.sh); RAM: the bunny rows of the"
echo "program's mode (buffers + vertex memory + other static RAM + measured stack), in bytes."
echo
echo "| program | links | code bytes | KiB | of which harness | target | RAM full frame | RAM 16-line bands | RAM 8-line bands |"
echo "|---|---|---:|---:|---:|---|---|---|---|"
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
    echo "| m0bench_$name | $what | $code | $(kib "$code") | $(harness_bytes "$dir/m0bench_$name") | $verdict | ${ram[0]} | ${ram[1]} | ${ram[2]} |"
done
for name in "${missed[@]}"; do
    echo
    echo "Where the code of m0bench_$name goes (bytes by part; arm-none-eabi-nm -S -C, mesh data left out), then its"
    echo "largest symbols (arm-none-eabi-nm --size-sort):"
    echo
    nm_rows "$dir/m0bench_$name" | awk -F'\t' '
        function part(n) {
            if (n ~ /^main$|^q3d_(reset_handler|fault_handler|fw_write|fw_exit|fw_stack_(paint|used|reserved)|vectors)|^(m0bench::(line|fill_stack|known_loop)|q3d::crc32)|anonymous namespace\)::(consume|full_frame|banded_frame|run_row|run_mode|print_row|static_ram|paint_below_sp)/) return "benchmark harness"
            if (n ~ /^__|^mem(cpy|set|move)$/) return "libgcc / libc (64-bit multiply and divide, memcpy)"
            if (n ~ /look_at|perspective|focal_length|sin_table|rotation|set_camera|set_lighting|shade::prepare|pow_table::build|unit_exact|orthonormal|ratio\(|operator\*\(q3d::mat4/) return "scene set-up (camera, projection, lighting, specular table)"
            if (n ~ /rasterize_triangle|edge_dda|make_plane|emit_rows|plane/) return "rasterizer (triangle set-up, edges, planes)"
            if (n ~ /draw_indexed|draw_polygon|geo::|clip|viewport|project|transform/) return "geometry (vertex loop, clip, project, triangulate)"
            if (n ~ /shade::/) return "shading (vertex lighting, span kernels)"
            return "other"
        }
        { bytes[part($1)] += $2; total += $2 }
        END { for (p in bytes) printf "- %s: %d\n", p, bytes[p] | "sort -t: -k2 -nr"; close("sort -t: -k2 -nr")
              printf "- total: %d\n", total }'
    echo
    nm_rows "$dir/m0bench_$name" | sort -t$'\t' -k2 -nr | awk 'NR <= 8' |
        while IFS=$'\t' read -r sym size; do echo "- $size \`${sym:0:110}\`"; done
done
