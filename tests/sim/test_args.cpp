// tests/sim/test_args.cpp - the shared argument parser: values, flags, --help, usage errors (exit 2,
// naming the option), --quiet, positionals.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "q3d-sim/args.hpp"

namespace {

using q3d::sim::arg_parser;

// argv from words (the parser gets the arguments after the subcommand name).
struct argv_of {
    std::vector<std::string> words;
    std::vector<char*> ptrs;
    explicit argv_of(std::vector<std::string> w) : words(std::move(w)) {
        for (auto& s : words) ptrs.push_back(s.data());
        ptrs.push_back(nullptr);
    }
    int argc() const { return static_cast<int>(words.size()); }
    char** argv() { return ptrs.data(); }
};

struct options {
    std::string text, choice = "b", pos1, pos2;
    int n = 3, w = 240, h = 240;
    std::uint32_t seed = 1;
    double budget = 1.0;
    bool flag = false;
};

arg_parser make(options& o) {
    arg_parser p("test", "A test command.");
    p.string_option("--output", "FILE", "output file", &o.text, 'o');
    p.choice_option("--mode", {"a", "b", "c"}, "mode", &o.choice);
    p.int_option("--k", "N", "k", &o.n, 0, 8);
    p.size_option("--size", "size", &o.w, &o.h, 4096);
    p.uint_option("--seed", "N", "seed", &o.seed);
    p.double_option("--budget", "LSB", "budget", &o.budget, 0.0, 255.0);
    p.flag("--reference", "reference", &o.flag);
    p.positional("IN", "input", &o.pos1, false);
    return p;
}

// Parse and capture stderr; returns the exit code (-1 when parsing says go on).
int run(std::vector<std::string> words, options& o, std::string* err_out = nullptr, bool* quiet = nullptr) {
    arg_parser p = make(o);
    argv_of a(std::move(words));
    testing::internal::CaptureStderr();
    testing::internal::CaptureStdout();
    const auto stop = p.parse(a.argc(), a.argv());
    const std::string err = testing::internal::GetCapturedStderr();
    testing::internal::GetCapturedStdout();
    if (err_out) *err_out = err;
    if (quiet) *quiet = p.quiet();
    return stop ? *stop : -1;
}

TEST(SimArgs, ParsesEveryKindOfOption) {
    options o;
    EXPECT_EQ(run({"--output", "x.png", "--mode=c", "--k", "0", "--size", "320x200", "--seed", "0x10",
                   "--budget", "0.5", "--reference", "in.obj"},
                  o),
              -1);
    EXPECT_EQ(o.text, "x.png");
    EXPECT_EQ(o.choice, "c");
    EXPECT_EQ(o.n, 0);
    EXPECT_EQ(o.w, 320);
    EXPECT_EQ(o.h, 200);
    EXPECT_EQ(o.seed, 16u);
    EXPECT_DOUBLE_EQ(o.budget, 0.5);
    EXPECT_TRUE(o.flag);
    EXPECT_EQ(o.pos1, "in.obj");
}

TEST(SimArgs, DefaultsStayWhenAbsent) {
    options o;
    EXPECT_EQ(run({}, o), -1);
    EXPECT_EQ(o.choice, "b");
    EXPECT_EQ(o.n, 3);
    EXPECT_FALSE(o.flag);
}

TEST(SimArgs, ShortAliasAndQuiet) {
    options o;
    bool quiet = false;
    EXPECT_EQ(run({"-o", "y.png", "-q"}, o, nullptr, &quiet), -1);
    EXPECT_EQ(o.text, "y.png");
    EXPECT_TRUE(quiet);
    EXPECT_EQ(run({"--quiet"}, o, nullptr, &quiet), -1);
    EXPECT_TRUE(quiet);
}

TEST(SimArgs, HelpExitsZeroAndListsEveryOption) {
    options o;
    arg_parser p = make(o);
    const std::string help = p.help_text();
    for (const char* opt : {"--output", "-o", "--mode a|b|c", "--k N", "--size WxH", "--seed", "--budget",
                            "--reference", "--quiet", "--help", "(default: 3)", "IN"})
        EXPECT_NE(help.find(opt), std::string::npos) << opt;
    EXPECT_EQ(run({"--help"}, o), 0);
    EXPECT_EQ(run({"-h"}, o), 0);
}

struct bad_case {
    std::vector<std::string> words;
    const char* must_mention;
};

TEST(SimArgs, UsageErrorsExitTwoAndNameTheOption) {
    const bad_case cases[] = {
        {{"--bogus"}, "'--bogus'"},
        {{"-x"}, "'-x'"},
        {{"--k", "9"}, "--k"},
        {{"--k", "-1"}, "--k"},
        {{"--k", "two"}, "--k"},
        {{"--k", "3x"}, "--k"},
        {{"--k"}, "--k needs a value"},
        {{"--mode", "d"}, "--mode"},
        {{"--size", "320"}, "--size"},
        {{"--size", "0x10"}, "--size"},
        {{"--size", "5000x10"}, "--size"},
        {{"--seed", "-1"}, "--seed"},
        {{"--seed", "4294967296"}, "--seed"},
        {{"--budget", "nan"}, "--budget"},
        {{"--budget", "300"}, "--budget"},
        {{"--reference=yes"}, "--reference takes no value"},
        {{"--k", "1", "--k", "2"}, "--k given twice"},
        {{"a", "b"}, "unexpected argument 'b'"},
        {{"--output="}, "--output"},
    };
    for (const bad_case& c : cases) {
        options o;
        std::string err;
        EXPECT_EQ(run(c.words, o, &err), 2) << c.must_mention;
        EXPECT_NE(err.find(c.must_mention), std::string::npos) << err;
        EXPECT_EQ(err.rfind("q3d-sim: test: ", 0), 0u) << err;
        EXPECT_NE(err.find("see 'q3d-sim test --help'"), std::string::npos) << err;
    }
}

TEST(SimArgs, MissingRequiredPositional) {
    std::string a, b;
    arg_parser p("diff", "Compare.");
    p.positional("A.png", "first", &a);
    p.positional("B.png", "second", &b);
    argv_of args({"one.png"});
    testing::internal::CaptureStderr();
    const auto stop = p.parse(args.argc(), args.argv());
    const std::string err = testing::internal::GetCapturedStderr();
    ASSERT_TRUE(stop.has_value());
    EXPECT_EQ(*stop, 2);
    EXPECT_NE(err.find("missing B.png"), std::string::npos) << err;
}

TEST(SimArgs, DoubleDashEndsOptions) {
    options o;
    EXPECT_EQ(run({"--", "--weird-file-name"}, o), -1);
    EXPECT_EQ(o.pos1, "--weird-file-name");
}

TEST(SimArgs, GivenTellsWhatAppeared) {
    options o;
    arg_parser p = make(o);
    argv_of a({"--mode", "a"});
    ASSERT_FALSE(p.parse(a.argc(), a.argv()).has_value());
    EXPECT_TRUE(p.given("--mode"));
    EXPECT_FALSE(p.given("--k"));
}

} // namespace
