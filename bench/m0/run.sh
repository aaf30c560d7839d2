#!/usr/bin/env bash
# run.sh ROOT [--docs]: the Cortex-M benchmark (./build.sh m0-bench [--docs]).
#  1. meshes: q3d-sim meshc (the dev build's q3d-sim) writes the bunny, teapot, sphere and icosphere headers;
#  2. builds bench/m0's programs for the host, cortex-m0 and cortex-m4f (-Os), and the cortex-m0 ones
#     again linked with divider_model.S (cpu "cortex-m0+hwdiv": the count with ports/mcu's RP2040
#     division hook, src/rp2040_divider.S; docs/performance.md);
#  3. runs each program under qemu-system-arm -icount shift=0 (mps2-an385 for the ARMv6-M code,
#     mps2-an386 for the M4F) and natively on the host;
#  4. fails unless every calibration is within 1 % and every frame CRC equals the host's (and every
#     banded frame's CRC its full frame's), and unless every row's stack high-water mark is measured
#     and inside the 64 KiB stack reserve of ports/mcu/baremetal/mps2-an386.ld;
#  5. writes build/m0-bench/m0-bench.csv, m0-bench.md (tables.awk) and m0-sizes.md (sizes.sh), and
#     prints the table;
#  6. with --docs, after a run that passed: splices those tables into docs/performance.md between its
#     marker comments (docs.sh), so the doc's tables are this run's.
# Everything is deterministic: the same lib/ gives the same file.
# M0_BENCH_DEFINES="NAME=VALUE;..." (optional) compiles every program, host and Cortex-M, with those
# definitions: how the dials that are compile-time defaults are swept (docs/shading.md), e.g.
#   M0_BENCH_DEFINES="Q3D_ADAPTIVE_SEGMENT_MIN_INTERIOR=64" ./build.sh m0-bench
# Run it once more without them to restore the standard results.
set -euo pipefail
root=$1
docs=0
case "${2:-}" in
--docs) docs=1 ;;
"") ;;
*) echo "m0-bench: unknown option '$2' (the only option is --docs)"; exit 2 ;;
esac
out="$root/build/m0-bench"
jobs=$(nproc 2>/dev/null || echo 2)
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
run_modes=(flat gouraud phong combined adaptive rows_combined)
size_only=(all all_features)
start=$(date +%s)
mkdir -p "$out/meshes"

# 1. Meshes (only when q3d-sim changed).
cmake --preset dev -S "$root" >/dev/null
cmake --build "$root/build/dev" -j "$jobs" --target q3d-sim
sim="$root/build/dev/apps/q3d-sim/q3d-sim"
for s in bunny teapot sphere icosphere; do
    h="$out/meshes/m0_$s.hpp"
    if [ ! -f "$h" ] || [ "$sim" -nt "$h" ]; then "$sim" meshc --scene "$s" --name "m0_$s" -o "$h"; fi
done

# 2. Builds.
configure() {  # dir [cmake args...]
    local dir=$1; shift
    cmake -S "$root" -B "$dir" -G Ninja -DQ3D_BUILD_TESTS=OFF -DQ3D_BUILD_HOST_SIM=OFF -DQ3D_BUILD_PORTS=OFF \
          -DQ3D_INSTALL=OFF -DQ3D_WARNINGS_AS_ERRORS=ON -DQ3D_BUILD_M0_BENCH=ON -DQ3D_M0_BENCH_MESHES="$out/meshes" \
          "-DQ3D_M0_BENCH_DEFINES=${M0_BENCH_DEFINES:-}" "$@" >/dev/null
}
targets=()
for m in "${run_modes[@]}"; do targets+=("m0bench_$m"); done
configure "$out/native" -DCMAKE_BUILD_TYPE=Release
cmake --build "$out/native" -j "$jobs" --target "${targets[@]}"
cpus=(cortex-m0 cortex-m4f cortex-m0+hwdiv)
for cpu in "${cpus[@]}"; do
    hw=OFF
    tool=$cpu
    [ "$cpu" = cortex-m0+hwdiv ] && { hw=ON; tool=cortex-m0; }
    configure "$out/$cpu" -DCMAKE_BUILD_TYPE=MinSizeRel -DQ3D_M0_BENCH_HW_DIVIDE=$hw \
              -DCMAKE_TOOLCHAIN_FILE="$root/cmake/toolchains/arm-none-eabi-$tool.cmake"
    extra=()
    [ "$cpu" = cortex-m0 ] && for m in "${size_only[@]}"; do extra+=("m0bench_$m"); done
    cmake --build "$out/$cpu" -j "$jobs" --target "${targets[@]}" "${extra[@]}"
done
# The model must execute what the RP2040 hook executes: per entry point, the instructions from the
# entry to its first return (the path of every non-zero divisor) in the two objects.
arm-none-eabi-gcc -c "$root/ports/mcu/src/rp2040_divider.S" -o "$out/rp2040_divider.o"
arm-none-eabi-gcc -c "$here/divider_model.S" -o "$out/divider_model.o"
path_length() {  # object symbol: instructions from symbol to the first bx lr
    arm-none-eabi-objdump -d "$1" | awk -v s="<$2>:" '$2 == s { on = 1; next }
        on && /^ +[0-9a-f]+:/ { n++; if ($0 ~ /bx[ \t]+lr/) { print n; exit } }'
}
for s in __aeabi_uidiv __aeabi_idiv; do
    hw=$(path_length "$out/rp2040_divider.o" $s)
    model=$(path_length "$out/divider_model.o" $s)
    echo "m0-bench: $s: $hw instructions a call in ports/mcu/src/rp2040_divider.S, $model in the model"
    [ -n "$hw" ] && [ "$hw" = "$model" ] || { echo "m0-bench: the divider model differs from the RP2040 hook"; exit 1; }
done
built=$(date +%s)

# 3. Runs, $jobs at a time.
run_qemu() {  # cpu mode
    local board=mps2-an385
    [ "$1" = cortex-m4f ] && board=mps2-an386
    local txt="$out/$1/$2.txt"
    rm -f "$txt"
    timeout 900 qemu-system-arm -M "$board" -icount shift=0 -display none -monitor none -serial none \
        -chardev file,id=semihost,path="$txt" -semihosting-config enable=on,target=native,chardev=semihost \
        -kernel "$out/$1/bench/m0/m0bench_$2" </dev/null || echo "exit,$?" >>"$txt"
}
for m in "${run_modes[@]}"; do
    "$out/native/bench/m0/m0bench_$m" >"$out/native/$m.txt" || echo "exit,$?" >>"$out/native/$m.txt"
done
for cpu in "${cpus[@]}"; do
    for m in "${run_modes[@]}"; do
        run_qemu "$cpu" "$m" &
        while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
    done
done
wait
ran=$(date +%s)

# 4. Checks: calibration, exit status, CRC against the host, per row.
status=0
for cpu in "${cpus[@]}"; do
    for m in "${run_modes[@]}"; do
        txt="$out/$cpu/$m.txt"
        if ! awk -F, -v who="$cpu $m" '
            $1 == "calibration" { seen = 1; e = $2 - $3; if (e < 0) e = -e; ok = $2 > 0 && e * 100 <= $2
                printf "m0-bench: %s calibration: %d instructions expected, %d measured (%+.4f %%)\n", who, $2, $3, ($3 - $2) * 100 / $2
                exit !ok }
            END { if (!seen) exit 1 }' "$txt"; then
            echo "m0-bench: $cpu $m: calibration missing or off by more than 1 %"; status=1
        fi
        if grep -qE '^(error|exit),' "$txt"; then
            echo "m0-bench: $cpu $m failed:"; grep -E '^(error|exit),' "$txt" | sed 's/^/    /'; status=1
        fi
        # The stack high-water mark: measured (not 0) and inside the MPS2 linker script's 64 KiB reserve.
        if ! awk -F, '$1 == "row" && ($11 <= 0 || $11 > 65536) { print "    " $0; bad = 1 } END { exit bad }' "$txt"; then
            echo "m0-bench: $cpu $m: a row's stack high-water mark is 0 or beyond the 64 KiB reserve"; status=1
        fi
        if ! diff <(awk -F, '$1 == "row" { print $2, $3, $4, $5, $6, $10 }' "$out/native/$m.txt") \
                  <(awk -F, '$1 == "row" { print $2, $3, $4, $5, $6, $10 }' "$txt") >"$out/$cpu/$m.crcdiff"; then
            echo "m0-bench: $cpu $m: frame CRCs DIFFER from the host's (scene mode k budget band crc; < host, > $cpu):"
            cat "$out/$cpu/$m.crcdiff"; status=1
        fi
    done
done
for m in "${run_modes[@]}"; do  # bands are bit-identical to the full frame (band.hpp)
    awk -F, -v m="$m" '$1 == "row" { key = $2 SUBSEP $3 SUBSEP $4 SUBSEP $5
            if ($6 == 0) full[key] = $10; else band[key, $6] = $10 }
        END { bad = 0
              for (k in band) { split(k, w, SUBSEP); f = w[1] SUBSEP w[2] SUBSEP w[3] SUBSEP w[4]
                  if (band[k] != full[f]) { print "m0-bench: " m " " w[1] " " w[5] "-line bands: CRC " band[k] " != full frame " full[f]; bad = 1 } }
              exit bad }' "$out/native/$m.txt" || status=1
done

# 5. The CSV, the markdown tables and the size table.
csv="$out/m0-bench.csv"
echo "cpu,scene,mode,k,budget_lsb,band_lines,instructions,pixels,code_bytes,ram_bytes,stack_bytes" >"$csv"
for cpu in "${cpus[@]}"; do
    for m in "${run_modes[@]}"; do
        code=$(bash "$here/code_bytes.sh" "$out/$cpu/bench/m0/m0bench_$m")
        awk -F, -v cpu="$cpu" -v code="$code" '$1 == "row" {
            print cpu "," $2 "," $3 "," $4 "," $5 "," $6 "," $7 "," $8 "," code "," $9 "," $11 }' "$out/$cpu/$m.txt" >>"$csv"
    done
done
calib=$(grep -h '^calibration,' "$out/cortex-m0/gouraud.txt" | head -1)
awk -F, -v calib="$calib" -f "$here/tables.awk" "$csv" >"$out/m0-bench.md"
bash "$here/sizes.sh" "$out" >"$out/m0-sizes.md"
cat "$out/m0-bench.md" "$out/m0-sizes.md"
echo
echo "m0-bench: $(($(wc -l <"$csv") - 1)) rows in $csv; build $((built - start)) s, runs $((ran - built)) s," \
     "total $(($(date +%s) - start)) s"
[ $status -eq 0 ] && echo "m0-bench: every frame CRC equals the host's" || echo "m0-bench: FAILED"
if [ $docs -eq 1 ]; then
    [ $status -eq 0 ] || { echo "m0-bench --docs: the run failed, the docs left as they were"; exit $status; }
    bash "$here/docs.sh" "$out" "$root/docs/m0-bench.md" "$root/docs/performance.md"
fi
exit $status
