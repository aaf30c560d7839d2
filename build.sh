#!/usr/bin/env bash
# q3d's one entry point for people and CI. Each command configures with a CMake preset and builds; the
# Debian packages come from `./build.sh deps` (only demo and test install their own when missing, so
# the README's two commands work on a fresh machine). A command whose packages are missing stops and
# names the `./build.sh deps GROUP` to run.
#
#   ./build.sh deps [GROUP...]          install the Debian packages of each GROUP (apt-get, through sudo
#                                       when not root; default all): demo test sanitize firmware examples
#                                       cross pi fuzz bench all. cross also adds the Debian architectures
#                                       arm64 and armhf (dpkg --add-architecture) for the target libraries
#   ./build.sh demo [q3d-sim options]   render the default scene to ./q3d-demo.png (release build)
#   ./build.sh test                     build everything (dev preset) and run the whole test suite
#   ./build.sh sanitize                 the whole suite under ASan + UBSan
#   ./build.sh firmware                 cross-build for Cortex-M0/M4F and check the objects (see tests/firmware)
#   ./build.sh examples                 the example firmware on the host and under qemu-system-arm: equal CRCs
#   ./build.sh cross                    aarch64, armhf, Cortex-M0/M4F builds run under qemu: bit-identical results
#   ./build.sh pi [q3d-pi options]      build q3d-pi (Raspberry Pi SPI panels) and run it (docs/raspberry-pi.md)
#   ./build.sh fuzz [SECONDS]           build the libFuzzer targets and run each for SECONDS (default 30)
#   ./build.sh m0-bench [--docs]        Cortex-M0/M4F instructions per frame under qemu -> build/m0-bench/ (bench/m0);
#                                       --docs also writes its tables into docs/performance.md
#   ./build.sh m0-profile MODE [SCENE] [CPU] [BUDGET_Q8]
#                                       one m0-bench frame's instructions per function (bench/m0/profile.sh)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
here=$(pwd)
jobs=$(nproc 2>/dev/null || echo 2)

# Packages by purpose (the README lists why each is needed); the groups below combine them.
pkgs_build=(cmake ninja-build g++ pkg-config)
pkgs_sim=(libstb-dev libassimp-dev libmeshoptimizer-dev)
pkgs_test=(libgtest-dev libgmock-dev libbenchmark-dev libgpiod-dev valgrind)
pkgs_firmware=(gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib binutils-arm-none-eabi)
pkgs_qemu_system=(qemu-system-arm)
pkgs_cross=(g++-aarch64-linux-gnu g++-arm-linux-gnueabihf qemu-user)
pkgs_fuzz=(clang libclang-rt-dev)
pkgs_pi=(libgpiod-dev)
# The target's libraries for the aarch64 / armhf builds of the port and q3d-pi (Debian multiarch), as
# PACKAGE:ARCH for each of cross_archs (zlib1g-dev: assimp's CMake package links libz.so by path).
cross_archs=(arm64 armhf)
pkgs_multiarch=(libgpiod-dev libstb-dev libgtest-dev libassimp-dev libmeshoptimizer-dev zlib1g-dev)

groups=(demo test sanitize firmware examples cross pi fuzz bench)

# group_deps GROUP: sets want (packages) and want_archs (foreign Debian architectures) for GROUP.
group_deps() {
    want_archs=()
    case "$1" in
    demo) want=("${pkgs_build[@]}" "${pkgs_sim[@]}") ;;
    test | sanitize) want=("${pkgs_build[@]}" "${pkgs_sim[@]}" "${pkgs_test[@]}") ;;
    firmware) want=("${pkgs_build[@]}" "${pkgs_firmware[@]}") ;;
    examples | bench)
        want=("${pkgs_build[@]}" "${pkgs_sim[@]}" "${pkgs_test[@]}" "${pkgs_firmware[@]}" "${pkgs_qemu_system[@]}") ;;
    cross)
        want=("${pkgs_build[@]}" "${pkgs_sim[@]}" "${pkgs_test[@]}" "${pkgs_firmware[@]}" "${pkgs_qemu_system[@]}"
              "${pkgs_cross[@]}")
        want_archs=("${cross_archs[@]}")
        local a p
        for a in "${cross_archs[@]}"; do for p in "${pkgs_multiarch[@]}"; do want+=("$p:$a"); done; done ;;
    pi) want=("${pkgs_build[@]}" "${pkgs_sim[@]}" "${pkgs_pi[@]}") ;;
    fuzz) want=("${pkgs_build[@]}" "${pkgs_sim[@]}" "${pkgs_fuzz[@]}") ;;
    *) echo "q3d: unknown dependency group '$1' (groups: ${groups[*]} all)" >&2; exit 2 ;;
    esac
}

# (The listings are read whole before matching: a grep -q that exits at its first match would end the
# writer with SIGPIPE, which pipefail turns into a failure when the match comes early.)
installed() { [[ "$(dpkg-query -W -f='${Status}' "$1" 2>/dev/null)" == *"ok installed"* ]]; }
has_arch() {
    [ "$1" = "$(dpkg --print-architecture)" ] && return 0
    local archs
    archs=$(dpkg --print-foreign-architectures)
    grep -qx "$1" <<<"$archs"
}

# missing_of GROUP: sets missing and missing_archs to what GROUP lacks on this machine.
missing_of() {
    group_deps "$1"
    missing=() missing_archs=()
    local p a
    for a in "${want_archs[@]}"; do has_arch "$a" || missing_archs+=("$a"); done
    for p in "${want[@]}"; do installed "$p" || missing+=("$p"); done
}

# deps GROUP...: install what the groups lack (architectures first, then one apt-get install).
deps() {
    local names=() g a
    [ $# -gt 0 ] || set -- all
    for g in "$@"; do
        if [ "$g" = all ]; then names+=("${groups[@]}"); else names+=("$g"); fi
    done
    local pkgs=() archs=()
    for g in "${names[@]}"; do
        missing_of "$g"
        pkgs+=("${missing[@]}")
        archs+=("${missing_archs[@]}")
    done
    if [ ${#pkgs[@]} -eq 0 ] && [ ${#archs[@]} -eq 0 ]; then
        echo "q3d: the Debian packages for $* are installed"
        return 0
    fi
    local sudo=()
    [ "$(id -u)" -eq 0 ] || sudo=(sudo)
    for a in $(printf '%s\n' "${archs[@]}" | sort -u); do
        echo "q3d: adding the Debian architecture $a (dpkg --add-architecture $a)"
        "${sudo[@]}" dpkg --add-architecture "$a"
    done
    mapfile -t pkgs < <(printf '%s\n' "${pkgs[@]}" | sort -u)
    echo "q3d: installing Debian packages for $*: ${pkgs[*]}"
    "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
    "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${pkgs[@]}"
}

# require GROUP: stop, naming the command that installs them, when GROUP's packages are missing.
require() {
    missing_of "$1"
    [ ${#missing[@]} -eq 0 ] && [ ${#missing_archs[@]} -eq 0 ] && return 0
    echo "q3d: ./build.sh $cmd needs Debian packages that are not installed:" >&2
    [ ${#missing_archs[@]} -eq 0 ] || echo "  the Debian architectures ${missing_archs[*]} (dpkg --add-architecture)" >&2
    [ ${#missing[@]} -eq 0 ] || echo "  ${missing[*]}" >&2
    echo "q3d: install them with: ./build.sh deps $1" >&2
    exit 1
}

# run_release PROGRAM ARGS...: build apps/PROGRAM in the release preset (no tests) and run it from the
# caller's folder.
run_release() {
    local program=$1; shift
    cmake --preset release -S "$root" -DQ3D_BUILD_TESTS=OFF -DQ3D_BUILD_BENCH=OFF >/dev/null
    cmake --build "$root/build/release" -j "$jobs" --target "$program"
    cd "$here" && exec "$root/build/release/apps/$program/$program" "$@"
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
deps)
    deps "$@"
    ;;
demo)
    deps demo
    run_release q3d-sim "$@"
    ;;
test)
    deps test
    preset_build dev
    ctest --preset dev
    ;;
sanitize)
    require sanitize
    preset_build sanitize
    ctest --preset sanitize
    ;;
firmware)
    require firmware
    for p in cortex-m0 cortex-m4f; do
        preset_build "$p"
        bash "$root/tests/firmware/check_objects.sh" "$root/build/$p"
    done
    ;;
examples)
    require examples
    preset_build dev q3d_example_firmware
    bash "$root/examples/firmware/run_qemu.sh" "$root"
    ;;
cross)
    require cross
    bash "$root/tests/firmware/check_cross.sh" "$root"
    ;;
pi)
    require pi
    run_release q3d-pi "$@"
    ;;
fuzz)
    require fuzz
    preset_build fuzz q3d_fuzzers
    bash "$root/tests/fuzz/run_fuzzers.sh" "$root/build/fuzz" "${1:-30}"
    ;;
m0-bench)
    require bench
    bash "$root/bench/m0/run.sh" "$root" "$@"
    ;;
m0-profile)
    require bench
    [ -f "$root/build/m0-bench/meshes/m0_icosphere.hpp" ] || bash "$root/bench/m0/run.sh" "$root"
    bash "$root/bench/m0/profile.sh" "$root" "$@"
    ;;
*)
    sed -n '2,/^set -euo/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//'
    [ "$cmd" = help ] || exit 2
    ;;
esac
