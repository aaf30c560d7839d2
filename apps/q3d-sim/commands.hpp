// apps/q3d-sim/commands.hpp - the q3d-sim subcommands. Each takes the arguments after its name and
// returns the process exit code: 0 success, 1 failure (a message "q3d-sim: FILE:LINE: reason" or
// "q3d-sim: reason" on stderr), 2 usage error (naming the option).
#pragma once

namespace q3d::sim {
int cmd_demo(int argc, char** argv);      // no subcommand: the default scene to q3d-demo.png
int cmd_render(int argc, char** argv);
int cmd_diff(int argc, char** argv);
int cmd_tradeoff(int argc, char** argv);  // apps/q3d-sim/cmd_tradeoff.cpp (shading)
int cmd_animate(int argc, char** argv);
int cmd_meshc(int argc, char** argv);
int cmd_panel(int argc, char** argv);     // apps/q3d-sim/cmd_panel.cpp (panels)
} // namespace q3d::sim
