#!/usr/bin/env bash
# q3d's one entry point for people and CI. Each command installs the Debian packages it needs when they
# are missing (apt-get; through sudo when not root), configures with a CMake preset and builds.
#
#   ./build.sh demo [q3d-sim options]   render the default scene to ./q3d-demo.png (release build)
#   ./build.sh test                     build everything (dev preset) and run the whole test suite
#   ./build.sh sanitize                 the whole suite under ASan + UBSan
#   ./build.sh firmware                 cross-build for Cortex-M0/M4F and check the objects (see tests/firmware)
#   ./build.sh examples                 the example firmware on the host and under qemu-system-arm: equal CRCs
#   ./build.sh cross                    aarch64, armhf, Cortex-M0/M4F builds run under qemu: bit-identical results
#   ./build.sh pi [q3d-pi options]      build q3d-pi (Raspberry Pi SPI panels) and run it (docs/raspberry-pi.md)
#   ./build.sh fuzz [SECONDS]           build the libFuzzer targets and run each for SECONDS (default 30)
#   ./build.sh m0-bench                 Cortex-M0/M4F instructions per frame under qemu -> build/m0-bench/ (bench/m0)
#   ./build.sh m0-profile MODE [SCENE] [CPU] [BUDGET_Q8]
#                                       one m0-bench frame's instructions per function (bench/m0/profile.sh)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
here=$(pwd)
jobs=$(nproc 2>/dev/null || echo 2)

# Packages by purpose (the README lists why each is needed).
pkgs_build=(cmake ninja-build g++ pkg-config)
pkgs_sim=(libstb-dev libassimp-dev libmeshoptimizer-dev)
pkgs_test=(libgtest-dev libgmock-dev libbenchmark-dev libgpiod-dev valgrind)
pkgs_firmware=(gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib binutils-arm-none-eabi)
pkgs_cross=(g++-aarch64-linux-gnu g++-arm-linux-gnueabihf qemu-user qemu-system-arm)
pkgs_fuzz=(clang libclang-rt-dev)
# The target's libraries for the aarch64 / armhf builds of the port and q3d-pi (Debian multiarch).
pkgs_multiarch=(libgpiod-dev libstb-dev libgtest-dev libassimp-dev libmeshoptimizer-dev)
pkgs_pi=(libgpiod-dev)

need() {
    local missing=()
    for p in "$@"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'ok installed' || missing+=("$p")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    echo "q3d: installing missing Debian packages: ${missing[*]}"
    local sudo=()
    [ "$(id -u)" -eq 0 ] || sudo=(sudo)
    "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
    "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# need_arch ARCH...: the multiarch packages for each Debian architecture (adds the architecture first).
need_arch() {
    local sudo=() added=0
    [ "$(id -u)" -eq 0 ] || sudo=(sudo)
    for a in "$@"; do
        if ! dpkg --print-foreign-architectures | grep -qx "$a"; then
            echo "q3d: adding the Debian architecture $a (dpkg --add-architecture $a)"
            "${sudo[@]}" dpkg --add-architecture "$a"
            added=1
        fi
    done
    [ "$added" -eq 0 ] || "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
    local want=()
    for a in "$@"; do for p in "${pkgs_multiarch[@]}"; do want+=("$p:$a"); done; done
    need "${want[@]}"
}

preset_build() {  # preset [targets...]
    local preset=$1; shift
    cmake --preset "$preset" -S "$root" >/dev/null
    if [ $# -gt 0 ]; then
        cmake --build "$root/build/$preset" -j "$jobs" --target "$@"
    else
        cmake --build "$root/build/$preset" -j "$jobs"
    fi
}

cmd=${1:-help}
[ $# -gt 0 ] && shift
cd "$root"
case "$cmd" in
demo)
    need "${pkgs_build[@]}" "${pkgs_sim[@]}"
    cmake --preset release -S "$root" -DQ3D_BUILD_TESTS=OFF -DQ3D_BUILD_BENCH=OFF >/dev/null
    cmake --build "$root/build/release" -j "$jobs" --target q3d-sim
    cd "$here" && exec "$root/build/release/host_sim/q3d-sim" "$@"
    ;;
test)
    need "${pkgs_build[@]}" "${pkgs_sim[@]}" "${pkgs_test[@]}"
    preset_build dev
    ctest --preset dev
    ;;
sanitize)
    need "${pkgs_build[@]}" "${pkgs_sim[@]}" "${pkgs_test[@]}"
    preset_build sanitize
    ctest --preset sanitize
    ;;
firmware)
    need "${pkgs_build[@]}" "${pkgs_firmware[@]}"
    for p in cortex-m0 cortex-m4f; do
        preset_build "$p"
        bash "$root/tests/firmware/check_objects.sh" "$root/build/$p"
    done
    ;;
examples)
    need "${pkgs_build[@]}" "${pkgs_test[@]}" "${pkgs_firmware[@]}" qemu-system-arm
    preset_build dev q3d_example_firmware
    bash "$root/examples/firmware/run_qemu.sh" "$root"
    ;;
cross)
    need "${pkgs_build[@]}" "${pkgs_sim[@]}" "${pkgs_test[@]}" "${pkgs_cross[@]}" "${pkgs_firmware[@]}"
    need_arch arm64 armhf
    bash "$root/tests/firmware/check_cross.sh" "$root"
    ;;
pi)
    need "${pkgs_build[@]}" "${pkgs_sim[@]}" "${pkgs_pi[@]}"
    cmake --preset release -S "$root" -DQ3D_BUILD_TESTS=OFF -DQ3D_BUILD_BENCH=OFF >/dev/null
    cmake --build "$root/build/release" -j "$jobs" --target q3d-pi
    cd "$here" && exec "$root/build/release/ports/linux/q3d-pi/q3d-pi" "$@"
    ;;
fuzz)
    need "${pkgs_build[@]}" "${pkgs_sim[@]}" "${pkgs_fuzz[@]}"
    preset_build fuzz
    bash "$root/tests/fuzz/run_fuzzers.sh" "$root/build/fuzz" "${1:-30}"
    ;;
m0-bench)
    need "${pkgs_build[@]}" "${pkgs_sim[@]}" "${pkgs_test[@]}" "${pkgs_firmware[@]}" qemu-system-arm
    bash "$root/bench/m0/run.sh" "$root"
    ;;
m0-profile)
    need "${pkgs_build[@]}" "${pkgs_sim[@]}" "${pkgs_test[@]}" "${pkgs_firmware[@]}" qemu-system-arm
    [ -f "$root/build/m0-bench/meshes/m0_icosphere.hpp" ] || bash "$root/bench/m0/run.sh" "$root"
    bash "$root/bench/m0/profile.sh" "$root" "$@"
    ;;
*)
    sed -n '2,/^set -euo/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//'
    [ "$cmd" = help ] || exit 2
    ;;
esac
