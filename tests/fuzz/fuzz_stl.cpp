// tests/fuzz/fuzz_stl.cpp - libFuzzer entry for the STL loader (detection, binary and ASCII, weld, fit).
#include "fuzz_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fuzz::load_and_check(data, size, q3d::sim::mesh_format::stl, "fuzz.stl");
}
