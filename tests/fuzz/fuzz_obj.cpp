// tests/fuzz/fuzz_obj.cpp - libFuzzer entry for the OBJ loader (parse, triangulate, fit, normals).
#include "fuzz_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fuzz::load_and_check(data, size, q3d::sim::mesh_format::obj, "fuzz.obj");
}
