// Placeholder until the panel work lands; replaced by the owner of that subcommand.
#include <cstdio>

#include "cli/commands.hpp"

namespace q3d::sim {
int cmd_panel(int, char**) {
    std::fprintf(stderr, "q3d-sim: panel is not built yet\n");
    return 1;
}
} // namespace q3d::sim
