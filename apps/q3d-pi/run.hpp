// apps/q3d-pi/run.hpp - q3d-pi from parsed options to the exit code: open, init, the frame loop
// (double-buffered bands over a sending thread), --stats, and the clean stop on SIGINT / SIGTERM.
#pragma once
#include "options.hpp"

namespace q3d::pi {

int run(const options& o);

} // namespace q3d::pi
