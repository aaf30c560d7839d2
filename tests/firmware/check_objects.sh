#!/usr/bin/env bash
# check_objects.sh BUILD_DIR: the firmware constraints, proven on a cross build's objects.
#  - no object of lib/ or of the firmware-style translation units references a floating-point helper,
#    an allocation function, exception machinery, RTTI or iostream;
#  - the Gouraud-only program links no Phong code (no per-pixel normalisation or pow);
#  - arm-none-eabi-size of every object is printed.
set -euo pipefail
build=$1
nm=arm-none-eabi-nm
size=arm-none-eabi-size
command -v $nm >/dev/null || { echo "check_objects: $nm not found (./build.sh deps firmware)"; exit 1; }

objdir=$(mktemp -d)
trap 'rm -rf "$objdir"' EXIT
archives=("$build/lib/libq3d.a" "$build/tests/firmware/libq3d_firmware_api.a")
for a in "${archives[@]}"; do
    [ -f "$a" ] || { echo "check_objects: missing $a"; exit 1; }
    mkdir -p "$objdir/$(basename "$a" .a)"
    (cd "$objdir/$(basename "$a" .a)" && arm-none-eabi-ar x "$a")
done
mapfile -t objects < <(find "$objdir" \( -name '*.o' -o -name '*.obj' \) | sort)
[ ${#objects[@]} -gt 0 ] || { echo "check_objects: no objects found"; exit 1; }

# Floating point: every AEABI float/double helper (__aeabi_f*, __aeabi_d*, conversions *2f / *2d) and the
# libgcc soft-float names. Allocation, exceptions, RTTI, iostream by their (mangled) names.
forbidden='^(__aeabi_f.*|__aeabi_d.*|__aeabi_[a-z0-9]*2f|__aeabi_[a-z0-9]*2d|__(add|sub|mul|div|neg|cmp|eq|ne|lt|le|gt|ge|unord)[sd]f[23]|__(fix|fixuns|float|floatun|extend|trunc)[a-z]*[sd]f[a-z]*|malloc|free|calloc|realloc|aligned_alloc|posix_memalign|_Znw.*|_Zna.*|_Zdl.*|_Zda.*|__cxa_throw|__cxa_allocate_exception|__cxa_begin_catch|__cxa_rethrow|__gxx_personality_v0|__dynamic_cast|_ZTI.*|_ZTS.*|_ZSt4cout|_ZSt4cerr|_ZNSt8ios_base.*|.*basic_ostream.*|.*basic_istream.*|sinf?|cosf?|sqrtf?|powf?)$'
bad=0
for o in "${objects[@]}"; do
    hits=$($nm -u "$o" | awk '{print $NF}' | grep -E "$forbidden" || true)
    if [ -n "$hits" ]; then
        echo "check_objects: $(basename "$o") references forbidden symbols:"; echo "$hits" | sed 's/^/    /'
        bad=1
    fi
done

# The example firmware (examples/firmware), a whole linked image with its start-up code: none of it either.
example="$build/examples/firmware/q3d_example_firmware"
if [ -f "$example" ]; then
    hits=$($nm --defined-only "$example" | awk '{print $NF}' | grep -E "$forbidden" || true)
    if [ -n "$hits" ]; then
        echo "check_objects: the example firmware links forbidden symbols:"; echo "$hits" | sed 's/^/    /'
        bad=1
    else
        echo "check_objects: examples/firmware image free of float, allocation, exceptions, RTTI, iostream"
    fi
fi

# Gouraud-only firmware: the per-pixel Phong machinery must not be linked.
prog="$build/tests/firmware/q3d_firmware_gouraud"
[ -f "$prog" ] || { echo "check_objects: missing $prog"; exit 1; }
# Functions only (text symbols): a default-constructed table object is data, not Phong code.
phong=$($nm -C --defined-only "$prog" | awk '$2 ~ /^[TtWw]$/' | grep -iE 'phong|combined|adaptive|normalize_n|pow_unit|pow_table|smooth' || true)
if [ -n "$phong" ]; then
    echo "check_objects: the Gouraud-only program links Phong code:"; echo "$phong" | head -20 | sed 's/^/    /'
    bad=1
fi

echo "arm-none-eabi-size of every object ($(basename "$build")):"
$size -t "${objects[@]}" | sed "s|$objdir/||"
echo "q3d_firmware_gouraud (linked, with newlib's startup):"
$size "$prog" | sed "s|$build/||"
[ $bad -eq 0 ] && echo "check_objects: $(basename "$build"): ${#objects[@]} objects clean" || exit 1
