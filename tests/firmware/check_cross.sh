#!/usr/bin/env bash
# check_cross.sh ROOT: q3d_firmware_scene built natively, for aarch64 and armhf (run under qemu-user)
# and for Cortex-M0 (micro:bit) and Cortex-M4F (MPS2-AN386) bare metal (run under qemu-system-arm with
# semihosting) must print the same hashes: results are bit-identical on every platform. For aarch64 and
# armhf also the Linux port: its tests under qemu-user, and q3d-pi's --dry-run glass equal to x86-64's.
set -euo pipefail
root=$1
jobs=$(nproc 2>/dev/null || echo 2)
native="$root/build/firmware-native"
cmake -S "$root" -B "$native" -G Ninja -DCMAKE_BUILD_TYPE=MinSizeRel -DQ3D_BUILD_TESTS=OFF \
      -DQ3D_BUILD_HOST_SIM=OFF -DQ3D_BUILD_PORTS=OFF -DQ3D_BUILD_FIRMWARE_CHECKS=ON -DQ3D_WARNINGS_AS_ERRORS=ON >/dev/null
cmake --build "$native" -j "$jobs" --target q3d_firmware_scene
"$native/tests/firmware/q3d_firmware_scene" > "$native/hashes.txt"
status=0
for preset in aarch64 armhf; do
    cmake --preset "$preset" -S "$root" -DQ3D_BUILD_TESTS=ON >/dev/null  # the port's tests too
    cmake --build "$root/build/$preset" -j "$jobs" --target q3d_firmware_scene q3d_firmware_api
    emu=qemu-aarch64; [ "$preset" = armhf ] && emu=qemu-arm
    "$emu" "$root/build/$preset/tests/firmware/q3d_firmware_scene" > "$root/build/$preset/hashes.txt"
    if diff -u "$native/hashes.txt" "$root/build/$preset/hashes.txt"; then
        echo "cross: $preset matches x86-64 ($(wc -l < "$native/hashes.txt") hashes)"
    else
        echo "cross: $preset DIFFERS from x86-64"; status=1
    fi
done
# The Linux port and q3d-pi: built for aarch64 and armhf against the multiarch libgpiod (and
# the 2.2.4 test copy beside the repo when there), port tests under qemu-user, and the --dry-run glass of
# three frames bit-identical to x86-64's.
pi_targets=(q3d-pi q3d_panel_linux q3d_panel_gpio_v1 q3d_panel_driver)
[ -d "$root/../shared/vendor/libgpiod-2.2.4" ] && pi_targets+=(q3d-pi-gpiod2 q3d_panel_gpio_v2 q3d_panel_gpio_real2)
pi_native="$root/build/dev"
cmake --preset dev -S "$root" >/dev/null
cmake --build "$pi_native" -j "$jobs" --target q3d-pi
"$pi_native/apps/q3d-pi/q3d-pi" --dry-run --frames 3 -o "$pi_native/pi-glass.png" >/dev/null
for preset in aarch64 armhf; do
    pi_start=$(date +%s)
    cmake --build "$root/build/$preset" -j "$jobs" --target "${pi_targets[@]}"
    ctest --test-dir "$root/build/$preset" -R 'GpioLines|GpioReal|LinuxSpidev|LinuxPlan|ThreadedBus|DoubleBuffer|PanelDriver' -j "$jobs" \
        --output-on-failure || { echo "cross: $preset port tests FAILED under qemu-user"; status=1; }
    emu=qemu-aarch64; [ "$preset" = armhf ] && emu=qemu-arm
    tri=aarch64-linux-gnu; [ "$preset" = armhf ] && tri=arm-linux-gnueabihf
    qroot=/; [ -e "/usr/lib/$tri/libc.so.6" ] || qroot=/usr/$tri
    glass="$root/build/$preset/pi-glass.png"
    timeout 300 "$emu" -L "$qroot" "$root/build/$preset/apps/q3d-pi/q3d-pi" --dry-run --frames 3 -o "$glass" >/dev/null ||
        { echo "cross: $preset q3d-pi --dry-run failed under qemu-user"; status=1; }
    if cmp -s "$pi_native/pi-glass.png" "$glass"; then
        echo "cross: $preset q3d-pi --dry-run --frames 3 glass equals x86-64's ($(( $(date +%s) - pi_start )) s)"
    else
        echo "cross: $preset q3d-pi glass DIFFERS from x86-64"; status=1
    fi
done
for preset in cortex-m0 cortex-m4f; do
    cmake --preset "$preset" -S "$root" >/dev/null
    cmake --build "$root/build/$preset" -j "$jobs" --target q3d_firmware_scene
    board=microbit; [ "$preset" = cortex-m4f ] && board=mps2-an386
    out="$root/build/$preset/hashes.txt"; rm -f "$out"
    timeout 300 qemu-system-arm -M "$board" -display none -chardev file,id=semihost,path="$out" \
        -semihosting-config enable=on,target=native,chardev=semihost \
        -kernel "$root/build/$preset/tests/firmware/q3d_firmware_scene" < /dev/null ||
        { echo "cross: $preset program failed under qemu-system-arm"; status=1; }
    if diff -u "$native/hashes.txt" "$root/build/$preset/hashes.txt"; then
        echo "cross: $preset ($board, qemu-system-arm) matches x86-64"
    else
        echo "cross: $preset DIFFERS from x86-64"; status=1
    fi
done
cat "$native/hashes.txt"
exit $status
