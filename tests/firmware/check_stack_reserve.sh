#!/usr/bin/env bash
# check_stack_reserve.sh ROOT WORK: the stack reserve of ports/mcu/baremetal/microbit.ld (16 KiB of
# RAM) is enforced at link time and measured at run time (CTest q3d_build_stack_reserve):
#  1. 8 KiB of .bss and a 4 KiB reserve (-Wl,--defsym __q3d_stack_bytes): links; under qemu-system-arm
#     (micro:bit) the program's stack high-water mark (q3d_fw_stack_used) is above its 1 KiB frame and
#     within the reserve;
#  2. 8 KiB of .bss and a 9 KiB reserve: the link fails with the linker script's ASSERT message;
#  3. a reserve that is not a multiple of 8: the link fails.
set -euo pipefail
root=$1
work=$2
mkdir -p "$work"
dir="$root/ports/mcu/baremetal"
link() {  # output stack_bytes
    arm-none-eabi-g++ -mcpu=cortex-m0 -mthumb -mfloat-abi=soft -Os -std=c++17 -fno-exceptions -fno-rtti \
        -DQ3D_FW_BAREMETAL -DSTATIC_BYTES=8192 -I"$dir" "$dir/startup.cpp" "$root/tests/firmware/stack_reserve.cpp" \
        -nostartfiles --specs=nano.specs -T"$dir/microbit.ld" "-Wl,--defsym,__q3d_stack_bytes=$2" -o "$1"
}
status=0
link "$work/fits.elf" 4096
if command -v qemu-system-arm >/dev/null; then
    rm -f "$work/fits.txt"
    timeout 60 qemu-system-arm -M microbit -display none -monitor none -serial none \
        -chardev file,id=semihost,path="$work/fits.txt" -semihosting-config enable=on,target=native,chardev=semihost \
        -kernel "$work/fits.elf" </dev/null || { echo "stack reserve: the 4 KiB build failed under qemu:"; status=1; }
    sed 's/^/stack reserve: 4 KiB build: /' "$work/fits.txt"
else
    echo "stack reserve: no qemu-system-arm, the 4 KiB build is linked only"
fi
if link "$work/over.elf" 9216 2>"$work/over.txt"; then
    echo "stack reserve: 8 KiB of .bss + a 9 KiB reserve linked for 16 KiB of RAM"; status=1
elif ! grep -q "exceed the RAM" "$work/over.txt"; then
    echo "stack reserve: the 9 KiB link failed without the ASSERT's message:"; cat "$work/over.txt"; status=1
else
    echo "stack reserve: 9 KiB reserve: $(grep -o 'q3d: .*' "$work/over.txt" | head -1)"
fi
if link "$work/odd.elf" 4100 2>"$work/odd.txt"; then
    echo "stack reserve: a reserve of 4100 bytes (not a multiple of 8) linked"; status=1
fi
[ $status -eq 0 ] && echo "stack reserve: enforced at link time, measured at run time"
exit $status
