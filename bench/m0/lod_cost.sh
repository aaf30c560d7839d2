#!/usr/bin/env bash
# lod_cost.sh ROOT: what simplification, levels of detail and the vertex-cache order cost and save on a
# Cortex-M0: the bunny's gouraud frame (m0-bench's scene, 240x240, one full-frame row) in instructions
# under qemu-system-arm -icount, with the PSNR against the full mesh from q3d-sim (docs/simulator.md).
#  1. q3d-sim meshc (the dev build) writes the bunny: in its own order (--keep-order), in cache order,
#     simplified to 1000 and 1500 triangles, and as a 3-level chain (--lods 3) at 1, 1/2 and 1/4 of
#     its size (positions halved and quartered in the header, scale kept: the model drawn smaller);
#  2. m0-bench's gouraud program is built twice for cortex-m0 (MinSizeRel, no trade rows), its four
#     scene slots holding four of those variants each, and run under qemu;
#  3. prints one line per variant: triangles, vertices drawn, instructions, pixels.
set -euo pipefail
root=$1
out="$root/build/m0-lod"
mkdir -p "$out"
cmake --preset dev -S "$root" >/dev/null
cmake --build "$root/build/dev" --target q3d-sim
sim="$root/build/dev/apps/q3d-sim/q3d-sim"
bunny="$root/host_sim/assets/bunny.obj"

# 1. Meshes. shrink IN OUT NAME DIV: the header with NAME for lodA and positions divided by DIV.
shrink() {
    sed "s/lodA/$3/g" "$1" | awk -v div="$4" '
        /_positions\[/ { on = 1; print; next }
        on && /^};/ { on = 0 }
        on { line = "   "; for (i = 1; i <= NF; ++i) { v = $i; sub(",", "", v); v = v / div
                 v = v >= 0 ? int(v + 0.5) : -int(-v + 0.5); line = line " " v "," }
             print line; next }
        { print }' >"$2"
}
"$sim" meshc "$bunny" --lods 3 --name lodA -o "$out/lodA.hpp"
shrink "$out/lodA.hpp" "$out/lodH.hpp" lodH 2
shrink "$out/lodA.hpp" "$out/lodQ.hpp" lodQ 4
slot() {  # DIR SLOT INCLUDE MESH
    printf '#pragma once\n#include "%s"\ninline constexpr q3d::mesh m0_%s = %s;\n' "$3" "$2" "$4" >"$1/m0_$2.hpp"
}
for set in one two; do mkdir -p "$out/$set"; cp "$out"/lod?.hpp "$out/$set/"; done
"$sim" meshc "$bunny" --keep-order --name m0_bunny -o "$out/one/m0_bunny.hpp" --quiet
slot "$out/one" teapot lodA.hpp "lodA_lods[0]"
"$sim" meshc "$bunny" --max-triangles 1000 --name m0_sphere -o "$out/one/m0_sphere.hpp"
"$sim" meshc "$bunny" --max-triangles 1500 --name m0_icosphere -o "$out/one/m0_icosphere.hpp"
slot "$out/two" bunny lodH.hpp "lodH_lods[0]"
slot "$out/two" teapot lodH.hpp "lodH_lods[1]"
slot "$out/two" sphere lodQ.hpp "lodQ_lods[0]"
slot "$out/two" icosphere lodQ.hpp "lodQ_lods[2]"

# 2. Builds and runs.
for set in one two; do
    dir="$out/build-$set"
    cmake -S "$root" -B "$dir" -G Ninja -DQ3D_BUILD_TESTS=OFF -DQ3D_BUILD_HOST_SIM=OFF -DQ3D_BUILD_PORTS=OFF \
          -DQ3D_INSTALL=OFF -DQ3D_BUILD_M0_BENCH=ON -DQ3D_M0_BENCH_MESHES="$out/$set" -DQ3D_M0_BENCH_TRADE_ROWS=OFF \
          -DCMAKE_BUILD_TYPE=MinSizeRel -DCMAKE_TOOLCHAIN_FILE="$root/cmake/toolchains/arm-none-eabi-cortex-m0.cmake" \
          >/dev/null
    cmake --build "$dir" --target m0bench_gouraud >/dev/null
    timeout 900 qemu-system-arm -M mps2-an385 -icount shift=0 -display none -monitor none -serial none \
        -chardev file,id=semihost,path="$out/$set.txt" -semihosting-config enable=on,target=native,chardev=semihost \
        -kernel "$dir/bench/m0/m0bench_gouraud" </dev/null
done

# 3. The table (full-frame rows: band 0).
names_one=("bunny, its own order, 1.0x" "bunny, cache order, 1.0x" "1000 triangles, 1.0x" "1500 triangles, 1.0x")
names_two=("bunny, cache order, 0.5x" "level 1, 0.5x" "bunny, cache order, 0.25x" "level 2, 0.25x")
echo "variant,instructions,pixels"
for set in one two; do
    i=0
    while IFS=, read -r _ scene _ _ _ band instr pixels _; do
        [ "$band" = 0 ] || continue
        if [ $set = one ]; then name=${names_one[$i]}; else name=${names_two[$i]}; fi
        echo "$name,$instr,$pixels"
        i=$((i + 1))
    done < <(grep '^row,' "$out/$set.txt")
done
