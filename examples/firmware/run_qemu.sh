#!/usr/bin/env bash
# examples/firmware/run_qemu.sh ROOT: the example firmware on the host (build/dev) and on the two qemu
# boards (cortex-m0: micro:bit, 8-line bands; cortex-m4f: MPS2-AN386, 16-line bands). Each prints the
# CRC-32 of the frame its glass received; the boards' must equal the host's, and the host's must equal
# a whole-frame render's (the host program checks that itself).
set -euo pipefail
root=$1
jobs=${JOBS:-2}
cmake --build "$root/build/dev" -j "$jobs" --target q3d_example_firmware
host_out=$("$root/build/dev/examples/firmware/q3d_example_firmware")
echo "$host_out" | sed 's/^/examples: host: /'
want=$(echo "$host_out" | sed -n 's/^frame crc32 //p')
[ -n "$want" ] || { echo "examples: the host build printed no CRC"; exit 1; }
status=0
for preset in cortex-m0 cortex-m4f; do
    board=microbit; [ "$preset" = cortex-m4f ] && board=mps2-an386
    cmake --preset "$preset" -S "$root" >/dev/null
    cmake --build "$root/build/$preset" -j "$jobs" --target q3d_example_firmware
    elf="$root/build/$preset/examples/firmware/q3d_example_firmware"
    arm-none-eabi-size "$elf" | sed "s/^/examples: $preset: /"
    out="$root/build/$preset/example-firmware.txt"; rm -f "$out"
    timeout 300 qemu-system-arm -M "$board" -display none -monitor none -serial none \
        -chardev file,id=semihost,path="$out" -semihosting-config enable=on,target=native,chardev=semihost \
        -kernel "$elf" < /dev/null || { echo "examples: $preset failed under qemu-system-arm"; status=1; }
    got=$(sed -n 's/^frame crc32 //p' "$out" 2>/dev/null || true)
    if [ "$got" = "$want" ]; then
        echo "examples: $preset ($board, qemu-system-arm): frame crc32 $got, equal to the host's"
    else
        echo "examples: $preset ($board): frame crc32 '${got}' differs from the host's $want"; cat "$out" || true
        status=1
    fi
done
exit $status
