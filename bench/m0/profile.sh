#!/usr/bin/env bash
# profile.sh ROOT MODE [SCENE] [CPU] [BUDGET_Q8]: where a Cortex-M frame's instructions go, per function
# (./build.sh m0-profile MODE ...). The m0-bench program of MODE (flat gouraud phong combined
# adaptive rows_combined), built to draw one full-frame row of SCENE (bunny teapot sphere icosphere; combined k = 3, adaptive
# at BUDGET_Q8 / 256 LSB, default 256), runs under qemu-system-arm with the translation and execution
# logs on (-d in_asm,exec,nochain); every executed block adds its instruction count to its function.
# qemu 7.2 has no TCG plugins, so this is the instruction-exact profile it allows. The counts are the
# whole program's (start-up, clears, CRC too): the row's own total is in the printed "row," line.
# Writes build/m0-profile/MODE-SCENE-CPU.txt (functions by instructions, with entry counts) and prints
# the top 40. Needs m0-bench's meshes (run ./build.sh m0-bench once).
set -euo pipefail
root=$1 mode=$2 scene=${3:-bunny} cpu=${4:-cortex-m0} budget=${5:-256}
out="$root/build/m0-profile"
meshes="$root/build/m0-bench/meshes"
case $mode in flat) m=0 ;; gouraud) m=1 ;; phong) m=2 ;; combined) m=3 ;; adaptive) m=4 ;; rows_combined) m=6 ;;
    *) echo "m0-profile: mode '$mode': one of flat gouraud phong combined adaptive rows_combined" >&2; exit 2 ;; esac
case $scene in bunny) s=0 ;; teapot) s=1 ;; sphere) s=2 ;; icosphere) s=3 ;;
    *) echo "m0-profile: scene '$scene': one of bunny teapot sphere icosphere" >&2; exit 2 ;; esac
case $cpu in cortex-m0) board=mps2-an385 ;; cortex-m4f) board=mps2-an386 ;;
    *) echo "m0-profile: cpu '$cpu': cortex-m0 or cortex-m4f" >&2; exit 2 ;; esac
[ -f "$meshes/m0_icosphere.hpp" ] || { echo "m0-profile: no meshes in $meshes: run ./build.sh m0-bench first" >&2; exit 1; }
command -v c++filt >/dev/null || { echo "m0-profile: c++filt (binutils) is missing" >&2; exit 1; }

dir="$out/$cpu-$scene-$budget"
cmake -S "$root" -B "$dir" -G Ninja -DQ3D_BUILD_TESTS=OFF -DQ3D_BUILD_HOST_SIM=OFF -DQ3D_BUILD_PORTS=OFF \
      -DQ3D_INSTALL=OFF -DQ3D_BUILD_M0_BENCH=ON -DQ3D_M0_BENCH_MESHES="$meshes" -DCMAKE_BUILD_TYPE=MinSizeRel \
      -DCMAKE_TOOLCHAIN_FILE="$root/cmake/toolchains/arm-none-eabi-$cpu.cmake" \
      "-DQ3D_M0_BENCH_DEFINES=M0_BENCH_PROFILE_SCENE=$s;M0_BENCH_PROFILE_ROW=$budget" >/dev/null
cmake --build "$dir" --target "m0bench_$mode" >/dev/null
elf="$dir/bench/m0/m0bench_$mode"
report="$out/$mode-$scene-$cpu.txt"
fifo=$(mktemp -u)
mkfifo "$fifo"
trap 'rm -f "$fifo"' EXIT
# Block sizes come from the translation log (IN: lines, one line per guest instruction); a block
# translated again (icount may shorten one) takes its latest size. "Trace" lines name the block's pc
# and function. A function's entries: executions of the lowest pc seen in it.
awk '
    /^IN: / { sym = substr($0, 5); tb = ""; next }
    /^0x[0-9a-f]+:  / { if (tb == "") { tb = substr($1, 3, 8); n[tb] = 0; fn[tb] = sym } n[tb]++; next }
    /^Trace / { split($0, a, "/"); pc = a[2]
        k = (pc in fn) ? fn[pc] : "?"; ins[k] += n[pc]; total += n[pc]
        if (!(k in lo) || pc < lo[k]) lo[k] = pc
        ex[pc]++
        if (k ~ /^(__|mem(cpy|set|move)$)/) { via[owner " <- " k] += n[pc]; if (k != last) calls[owner " <- " k]++ }
        else owner = k
        last = k; next }
    { tb = "" }
    END { for (k in ins) printf "%d %d %s\n", ins[k], ex[lo[k]], k; printf "%d 0 (total)\n", total
          for (k in via) printf "%d %d %s\n", via[k], calls[k], k >helpers }
' helpers="$report.helpers.raw" "$fifo" | sort -rn >"$report.raw" &
qemu-system-arm -M "$board" -icount shift=0 -display none -monitor none -serial none \
    -semihosting-config enable=on,target=native -d in_asm,exec,nochain -D "$fifo" -kernel "$elf" >"$out/$mode-$scene-$cpu.out"
wait
grep '^row,' "$out/$mode-$scene-$cpu.out" || true
{
    printf '%12s %6s %9s  %s\n' instructions share entries function
    total=$(awk '$3 == "(total)" { print $1 }' "$report.raw")
    awk -v t="$total" '$3 != "(total)" { f = $3; for (i = 4; i <= NF; ++i) f = f " " $i
        printf "%12d %5.1f%% %9d  %s\n", $1, 100 * $1 / t, $2, f }' "$report.raw" | c++filt
    # Library helpers (libgcc, memcpy, memset) charged to the function that called them: "caller <-
    # helper", with the helper's instructions (nested helpers included) and the caller's entries to it.
    printf '\n%12s %6s %9s  %s\n' instructions share calls "caller <- helper"
    sort -rn "$report.helpers.raw" | awk -v t="$total" '{ f = $3; for (i = 4; i <= NF; ++i) f = f " " $i
        printf "%12d %5.1f%% %9d  %s\n", $1, 100 * $1 / t, $2, f }' | c++filt
} >"$report"
rm -f "$report.raw" "$report.helpers.raw"
head -41 "$report"
echo "m0-profile: $report"
