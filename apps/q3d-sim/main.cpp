// apps/q3d-sim/main.cpp - q3d-sim: dispatch to the subcommand named by the first argument.
//
// No arguments (or only options) runs the demo: the teapot to q3d-demo.png. Each subcommand receives the
// arguments after its name (see args.hpp for the shared conventions).
#include <cstdio>
#include <cstring>

#include "commands.hpp"
#include "q3d/version.hpp"

namespace {

struct subcommand {
    const char* name;
    int (*run)(int, char**);
    const char* summary;
};

constexpr subcommand subcommands[] = {
    {"render", q3d::sim::cmd_render, "render a built-in scene or a mesh file to a PNG"},
    {"diff", q3d::sim::cmd_diff, "compare two PNGs: PSNR, max/mean error per channel, heat map"},
    {"tradeoff", q3d::sim::cmd_tradeoff, "speed against error of the shading modes"},
    {"animate", q3d::sim::cmd_animate, "a turntable of N frames as numbered PNGs plus a contact sheet"},
    {"meshc", q3d::sim::cmd_meshc, "compile a mesh into a C++ header of const arrays for firmware"},
    {"panel", q3d::sim::cmd_panel, "drive the virtual panel or a real one"},
};

void print_help() {
    std::printf("usage: q3d-sim [COMMAND] [options]\n\n"
                "The q3d host simulator. Without a command it renders the teapot to q3d-demo.png.\n\n"
                "commands:\n");
    for (const subcommand& c : subcommands) std::printf("  %-9s %s\n", c.name, c.summary);
    std::printf("\n'q3d-sim COMMAND --help' describes each command; 'q3d-sim --help-demo' the default run.\n");
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 2) return q3d::sim::cmd_demo(0, argv + 1);
    const char* first = argv[1];
    if (std::strcmp(first, "--help") == 0 || std::strcmp(first, "-h") == 0 || std::strcmp(first, "help") == 0) {
        print_help();
        return 0;
    }
    if (std::strcmp(first, "--version") == 0) {
        std::printf("q3d-sim %s\n", q3d::version_string());
        return 0;
    }
    if (std::strcmp(first, "--help-demo") == 0) {
        char help[] = "--help";
        char* args[] = {help, nullptr};
        return q3d::sim::cmd_demo(1, args);
    }
    // Options without a command belong to the demo (e.g. `q3d-sim --quiet`).
    if (first[0] == '-') return q3d::sim::cmd_demo(argc - 1, argv + 1);
    for (const subcommand& c : subcommands)
        if (std::strcmp(first, c.name) == 0) return c.run(argc - 2, argv + 2);
    std::fprintf(stderr, "q3d-sim: unknown command '%s' (see 'q3d-sim --help')\n", first);
    return 2;
}
