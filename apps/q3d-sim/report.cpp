// apps/q3d-sim/report.cpp - the shared message helpers of args.hpp: fail, warn, the progress line.
#include <unistd.h>

#include <cstdio>
#include <utility>

#include "args.hpp"

namespace q3d::sim {

int fail(const std::string& what) {
    std::fprintf(stderr, "q3d-sim: %s\n", what.c_str());
    return 1;
}

void warn(const std::string& what) { std::fprintf(stderr, "q3d-sim: warning: %s\n", what.c_str()); }

progress_line::progress_line(std::string what, int total, bool quiet)
    : what_(std::move(what)), total_(total), active_(!quiet && isatty(STDERR_FILENO) != 0) {}

progress_line::~progress_line() { finish(); }

void progress_line::step(int done) {
    if (!active_) return;
    std::fprintf(stderr, "\r%s: %d/%d", what_.c_str(), done, total_);
    std::fflush(stderr);
}

void progress_line::finish() {
    if (!active_) return;
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
    active_ = false;
}

} // namespace q3d::sim
