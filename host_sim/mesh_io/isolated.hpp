// host_sim/mesh_io/isolated.hpp - run a parser in a child process, so a file that crashes it or makes
// it loop becomes an error message instead of a crash or a hang of q3d-sim.
//
// Why: assimp 5.2 (Debian's) loops forever on some broken PLY headers and dereferences a COLLADA
// float_array without its count (SimFormats.AFileAssimpCrashesOrLoopsOnIsAnErrorNotACrash); the
// seeded sweep of SimRandomInputs.MutatedFilesThroughAssimp meets 5 such files in 180 mutated OFF, PLY
// and COLLADA files and prints the count. The child (fork) parses and sends the raw_mesh back through a pipe;
// the parent waits at most `seconds`, then kills it. Where fork is not available the work runs in the
// process itself.
#pragma once
#include <functional>
#include <string>

#include "mesh_io/raw_mesh.hpp"

namespace q3d::sim {

// The time a parser gets for `bytes` of input: 10 s plus 1 s per MiB (a 76 MB OBJ parses in about 5 s).
double parse_time_limit(std::size_t bytes);

// `work` in a child process within `seconds`: its result, or false + err = "NAME: REASON" when it did
// not finish ("the parser did not finish within N s ...", "the parser crashed on it (signal N, ...)" or,
// where a sanitizer's handler caught the signal, "(exit status N without a result)").
bool run_isolated(const std::function<bool(raw_mesh&, std::string&)>& work, const std::string& name, double seconds,
                  raw_mesh& out, std::string& err);

} // namespace q3d::sim
