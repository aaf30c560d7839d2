// apps/q3d-sim/args.hpp - the one argument parser every q3d-sim subcommand uses.
//
// Conventions (the same for every subcommand, so users learn them once):
//   - A subcommand gets the arguments after its name: argv[0] is the first argument, not the program.
//   - Options are long (`--size 240x240` or `--size=240x240`) with an optional one-letter alias (`-o F`).
//     Flags take no value (`--reference`). `--` ends the options; later words are positionals.
//   - Every parser knows `--help`/`-h` (prints the usage to stdout, exit 0) and `--quiet`/`-q`.
//   - Unknown options, missing values, bad values and missing or extra positionals are usage errors:
//     one line `q3d-sim: <command>: <what> (see 'q3d-sim <command> --help')` on stderr, exit 2.
//   - Typed options check their value while parsing (range, choice list, WxH), so a command's body only
//     sees valid values. The targets keep their prior value when the option is absent (= the default,
//     which the help text shows).
//
// Use:
//   arg_parser p("render", "Render a scene to a PNG.");
//   int k = 3;  p.int_option("--k", "N", "segment length 2^N", &k, 0, 8);
//   std::string out = "out.png";  p.string_option("--output", "FILE.png", "where to write", &out, 'o');
//   if (auto stop = p.parse(argc, argv)) return *stop;   // help printed (0) or usage error (2)
//   if (!p.quiet()) ...
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace q3d::sim {

class arg_parser {
public:
    // `command` is the subcommand name as typed ("render"; "" for the bare q3d-sim); `summary` is one
    // line for the help text.
    arg_parser(std::string command, std::string summary);

    // A free-form text option. `alias` is an optional short form ('o' gives -o).
    void string_option(const char* name, const char* metavar, const char* help, std::string* out,
                       char alias = 0);
    // An integer in [lo, hi].
    void int_option(const char* name, const char* metavar, const char* help, int* out, int lo, int hi,
                    char alias = 0);
    // An unsigned 32-bit integer (decimal or 0x hex).
    void uint_option(const char* name, const char* metavar, const char* help, std::uint32_t* out,
                     char alias = 0);
    // A finite number in [lo, hi].
    void double_option(const char* name, const char* metavar, const char* help, double* out, double lo,
                       double hi, char alias = 0);
    // One of `choices`; *out receives the chosen word.
    void choice_option(const char* name, const std::vector<std::string>& choices, const char* help,
                       std::string* out, char alias = 0);
    // A size "WxH" with each side in [1, max_side].
    void size_option(const char* name, const char* help, int* width, int* height, int max_side,
                     char alias = 0);
    // A flag: *out becomes true when present.
    void flag(const char* name, const char* help, bool* out, char alias = 0);
    // A positional argument; required ones must come before optional ones.
    void positional(const char* metavar, const char* help, std::string* out, bool required = true);
    // Extra lines appended to --help (examples, notes).
    void epilog(std::string text);

    // Parse. Returns nothing when the command should go on, or the exit code to return now (0 after
    // --help, 2 after a usage error, both already printed).
    [[nodiscard]] std::optional<int> parse(int argc, char** argv);

    // Whether --quiet was given.
    [[nodiscard]] bool quiet() const { return quiet_; }
    // Whether the named option or flag appeared on the command line (for mutually exclusive options).
    [[nodiscard]] bool given(const char* name) const;

    // Print a usage error in the standard form and return 2, for checks the parser cannot make itself
    // (e.g. "--scene and --mesh exclude each other").
    int usage_error(const std::string& what) const;
    // The full help text.
    [[nodiscard]] std::string help_text() const;

private:
    enum class kind { text, integer, uinteger, number, choice, size, flag };
    struct spec {
        std::string name, metavar, help;
        char alias = 0;
        kind k = kind::text;
        void* out = nullptr;
        void* out2 = nullptr;  // size: the height
        double lo = 0, hi = 0;
        std::vector<std::string> choices;
        std::string default_text;
        bool seen = false;
    };
    struct positional_spec {
        std::string metavar, help;
        std::string* out = nullptr;
        bool required = true;
    };

    spec& add(const char* name, const char* metavar, const char* help, kind k, void* out, char alias);
    spec* find_long(const std::string& name);
    spec* find_short(char c);
    // Store `value` into `s`; on a bad value print a usage error and return false.
    bool store(spec& s, const std::string& value, const std::string& shown_name);

    std::string command_, summary_, epilog_;
    std::vector<spec> specs_;
    std::vector<positional_spec> positionals_;
    bool quiet_ = false;
    bool help_ = false;
};

// Message helpers (defined in report.cpp).
// "q3d-sim: what" on stderr; returns 1 (the failure exit code) so `return fail("...")` reads well.
int fail(const std::string& what);
// A warning line "q3d-sim: warning: what" on stderr (printed even with --quiet: warnings matter).
void warn(const std::string& what);

// A one-line progress display on stderr, drawn only when stderr is a terminal and not quiet.
class progress_line {
public:
    progress_line(std::string what, int total, bool quiet);
    ~progress_line();
    void step(int done);  // redraws "what: done/total"
    void finish();        // clears the line
private:
    std::string what_;
    int total_;
    bool active_;
};

} // namespace q3d::sim
