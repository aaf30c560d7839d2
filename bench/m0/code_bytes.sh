#!/usr/bin/env bash
# code_bytes.sh ELF: the flash a benchmark program needs without its mesh data: the sizes of .text
# (code and const tables), .ARM.exidx and .data's initial values, minus the m0_bunny/teapot/sphere/icosphere
# arrays and mesh objects (arm-none-eabi-nm -S). Includes the start-up code, libgcc's helpers
# (__aeabi_lmul, __aeabi_ldivmod, ...) and the benchmark's own harness (counter, CRC, output: ~1 KB).
set -euo pipefail
elf=$1
flash=$(arm-none-eabi-size -A "$elf" | awk '$1 == ".text" || $1 == ".ARM.exidx" || $1 == ".data" { s += $2 } END { print s }')
mesh=0
while read -r _ size _ name; do
    case "$name" in m0_bunny* | m0_teapot* | m0_sphere* | m0_icosphere*) mesh=$((mesh + 16#$size)) ;; esac
done < <(arm-none-eabi-nm -S --defined-only "$elf")
echo $((flash - mesh))
