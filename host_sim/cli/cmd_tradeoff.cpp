// Placeholder until the tradeoff work lands; replaced by the owner of that subcommand.
#include <cstdio>

#include "cli/commands.hpp"

namespace q3d::sim {
int cmd_tradeoff(int, char**) {
    std::fprintf(stderr, "q3d-sim: tradeoff is not built yet\n");
    return 1;
}
} // namespace q3d::sim
