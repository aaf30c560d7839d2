# embed.cmake - turn a file into a C++ source holding it as a const byte array, so the installed q3d-sim
# needs no asset files. Run as: cmake -DIN=file -DOUT=file.cpp -DSYMBOL=name -P embed.cmake
# The array gets a terminating zero byte that the size does not count (text assets read as C strings).
file(READ "${IN}" hex HEX)
string(LENGTH "${hex}" hex_len)
math(EXPR byte_count "${hex_len} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
# Break the one long line every 32 bytes so compilers and editors stay happy.
string(REGEX REPLACE "((0x[0-9a-f][0-9a-f],){32})" "\\1\n" bytes "${bytes}")
file(WRITE "${OUT}.tmp"
"// Generated from ${IN} by host_sim/assets/embed.cmake; do not edit.\n"
"#include <cstddef>\n"
"namespace q3d::sim::assets {\n"
"extern const unsigned char ${SYMBOL}[] = {\n${bytes}0x00};\n"
"extern const std::size_t ${SYMBOL}_size = ${byte_count};\n"
"} // namespace q3d::sim::assets\n")
file(COPY_FILE "${OUT}.tmp" "${OUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUT}.tmp")
