#!/usr/bin/env bash
# check_pi.sh Q3D_PI Q3D_SIM WORKDIR: q3d-pi --dry-run's glass equals q3d-sim's for the same options, its
# usage and device errors say what is wrong, and SIGTERM stops it cleanly with the one-line summary.
set -uo pipefail
pi=$1 sim=$2 work=$3
mkdir -p "$work" && cd "$work" || exit 1
status=0
bad() { echo "check_pi: FAIL: $*"; status=1; }

same_glass() {  # name "pi options" "sim panel options"
    local name=$1 pio=$2 simo=$3
    # shellcheck disable=SC2086
    "$pi" --dry-run --no-overlay $pio -o "pi-$name.png" > "pi-$name.txt" 2>&1 || { bad "$name: q3d-pi failed: $(cat "pi-$name.txt")"; return; }
    # shellcheck disable=SC2086
    "$sim" panel -q $simo -o "sim-$name.png" > "sim-$name.txt" 2>&1 || { bad "$name: q3d-sim failed: $(cat "sim-$name.txt")"; return; }
    cmp -s "pi-$name.png" "sim-$name.png" && echo "check_pi: $name: glass equals q3d-sim panel's" || bad "$name: glass differs"
}

same_glass teapot "--scene teapot --frames 3" "--scene teapot --frames 3"
same_glass ili9341 "--panel ili9341 --rotation 1 --mirror --scene torus --frames 2 --partial --diff rows" \
    "--panel ili9341 --rotation 1 --mirror --scene torus --frames 2 --partial --diff rows"
same_glass ili9488 "--panel ili9488 --rotation 2 --scene sphere --band 7 --frames 1" "--panel ili9488 --rotation 2 --scene sphere --band 7"
same_glass st7735 "--panel st7735 --size 160x80 --rotation 3 --pattern --frames 2" \
    "--panel st7735 --size 160x80 --rotation 3 --pattern --frames 2"
same_glass gc9a01 "--panel gc9a01 --scene teapot --frames 2 --partial --diff prev" \
    "--panel gc9a01 --scene teapot --frames 2 --partial --diff prev"

# Options q3d-sim panel has no words for: the glass equals q3d-sim render's rgb565 image.
"$pi" --dry-run --no-overlay --frames 1 --shading gouraud -o pi-gouraud.png > /dev/null &&
    "$sim" render -q --scene teapot --shading gouraud --format rgb565 --size 240x240 -o sim-gouraud.png &&
    cmp -s pi-gouraud.png sim-gouraud.png && echo "check_pi: gouraud: glass equals q3d-sim render --format rgb565" ||
    bad "gouraud: glass differs from q3d-sim render"

expect() {  # code "needle" args...: exit code and a message part
    local code=$1 needle=$2; shift 2
    local out rc
    out=$("$pi" "$@" 2>&1); rc=$?
    [ "$rc" -eq "$code" ] && [[ "$out" == *"$needle"* ]] && echo "check_pi: '$*' -> $rc: $needle" ||
        bad "'$*' gave $rc: $out (wanted $code and '$needle')"
}
expect 2 "unknown option --frobnicate" --frobnicate
expect 2 "bad value for --rotation" --rotation 5
expect 1 "--size takes 240x240, 135x240, 240x280, 240x320" --dry-run --size 100x100
expect 2 "-o writes the virtual panel's glass: add --dry-run" -o x.png
expect 2 "--dc must be wired" --dc -1
expect 0 "pimoroni-displayhatmini" --board list
expect 0 "usage: q3d-pi" --help
expect 2 "unknown board 'nope'" --board nope
if ls /dev/gpiochip* > /dev/null 2>&1; then
    echo "check_pi: this machine has GPIO chips: the no-chip message is not checked"
else
    expect 1 "no /dev/gpiochip* at all" --frames 1
fi
expect 1 "/dev/gpiochip-q3d-none does not exist" --chip /dev/gpiochip-q3d-none --frames 1

# SIGTERM: the frame in flight finishes, the panel is switched off, the summary is printed, exit 0.
"$pi" --dry-run --frames 0 > term.txt 2>&1 &
pid=$!
sleep 2
kill -TERM "$pid"
wait "$pid"; rc=$?
if [ "$rc" -eq 0 ] && grep -q "^q3d-pi: [0-9]* frames in .* mean .* fps, .* bytes" term.txt; then
    echo "check_pi: SIGTERM: $(cat term.txt)"
else
    bad "SIGTERM gave $rc: $(cat term.txt)"
fi
exit $status
