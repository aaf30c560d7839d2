// apps/q3d-sim/args.cpp - the q3d-sim argument parser (see args.hpp for the conventions).
#include "args.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>

namespace q3d::sim {

namespace {

std::string full_command(const std::string& command) {
    return command.empty() ? std::string("q3d-sim") : "q3d-sim " + command;
}

// Strict decimal integer: optional sign, digits only, no trailing junk, within long long.
bool parse_integer(const std::string& s, long long& v) {
    if (s.empty()) return false;
    std::size_t i = (s[0] == '-' || s[0] == '+') ? 1 : 0;
    if (i == s.size()) return false;
    for (std::size_t j = i; j < s.size(); ++j)
        if (s[j] < '0' || s[j] > '9') return false;
    errno = 0;
    char* end = nullptr;
    v = std::strtoll(s.c_str(), &end, 10);
    return errno == 0 && end && *end == '\0';
}

bool parse_unsigned32(const std::string& s, std::uint32_t& v) {
    if (s.empty() || s[0] == '-' || s[0] == '+' || s[0] == ' ') return false;
    const bool hex = s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X');
    for (std::size_t j = hex ? 2 : 0; j < s.size(); ++j) {
        const char c = s[j];
        const bool digit = (c >= '0' && c <= '9');
        const bool hexdigit = hex && ((c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'));
        if (!digit && !hexdigit) return false;
    }
    errno = 0;
    char* end = nullptr;
    const unsigned long long u = std::strtoull(s.c_str(), &end, hex ? 16 : 10);
    if (errno != 0 || !end || *end != '\0' || u > 0xFFFFFFFFull) return false;
    v = static_cast<std::uint32_t>(u);
    return true;
}

bool parse_number(const std::string& s, double& v) {
    if (s.empty() || s[0] == ' ') return false;
    errno = 0;
    char* end = nullptr;
    v = std::strtod(s.c_str(), &end);
    return errno == 0 && end && *end == '\0' && std::isfinite(v);
}

std::string format_number(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

std::string join(const std::vector<std::string>& words, const char* sep) {
    std::string r;
    for (std::size_t i = 0; i < words.size(); ++i) r += (i ? sep : "") + words[i];
    return r;
}

} // namespace

arg_parser::arg_parser(std::string command, std::string summary)
    : command_(std::move(command)), summary_(std::move(summary)) {}

arg_parser::spec& arg_parser::add(const char* name, const char* metavar, const char* help, kind k, void* out,
                                  char alias) {
    spec s;
    s.name = name;
    s.metavar = metavar ? metavar : "";
    s.help = help ? help : "";
    s.k = k;
    s.out = out;
    s.alias = alias;
    specs_.push_back(std::move(s));
    return specs_.back();
}

void arg_parser::string_option(const char* name, const char* metavar, const char* help, std::string* out,
                               char alias) {
    add(name, metavar, help, kind::text, out, alias).default_text = *out;
}

void arg_parser::int_option(const char* name, const char* metavar, const char* help, int* out, int lo, int hi,
                            char alias) {
    spec& s = add(name, metavar, help, kind::integer, out, alias);
    s.lo = lo;
    s.hi = hi;
    s.default_text = std::to_string(*out);
}

void arg_parser::uint_option(const char* name, const char* metavar, const char* help, std::uint32_t* out,
                             char alias) {
    add(name, metavar, help, kind::uinteger, out, alias).default_text = std::to_string(*out);
}

void arg_parser::double_option(const char* name, const char* metavar, const char* help, double* out, double lo,
                               double hi, char alias) {
    spec& s = add(name, metavar, help, kind::number, out, alias);
    s.lo = lo;
    s.hi = hi;
    s.default_text = format_number(*out);
}

void arg_parser::choice_option(const char* name, const std::vector<std::string>& choices, const char* help,
                               std::string* out, char alias) {
    const std::string metavar = join(choices, "|");
    spec& s = add(name, metavar.c_str(), help, kind::choice, out, alias);
    s.choices = choices;
    s.default_text = *out;
}

void arg_parser::size_option(const char* name, const char* help, int* width, int* height, int max_side,
                             char alias) {
    spec& s = add(name, "WxH", help, kind::size, width, alias);
    s.out2 = height;
    s.lo = 1;
    s.hi = max_side;
    s.default_text = std::to_string(*width) + "x" + std::to_string(*height);
}

void arg_parser::flag(const char* name, const char* help, bool* out, char alias) {
    add(name, nullptr, help, kind::flag, out, alias);
}

void arg_parser::positional(const char* metavar, const char* help, std::string* out, bool required) {
    positionals_.push_back({metavar, help ? help : "", out, required});
}

void arg_parser::epilog(std::string text) { epilog_ = std::move(text); }

bool arg_parser::given(const char* name) const {
    for (const spec& s : specs_)
        if (s.name == name) return s.seen;
    return false;
}

int arg_parser::usage_error(const std::string& what) const {
    const std::string cmd = full_command(command_);
    if (command_.empty())
        std::fprintf(stderr, "q3d-sim: %s (see 'q3d-sim --help')\n", what.c_str());
    else
        std::fprintf(stderr, "q3d-sim: %s: %s (see '%s --help')\n", command_.c_str(), what.c_str(), cmd.c_str());
    return 2;
}

arg_parser::spec* arg_parser::find_long(const std::string& name) {
    for (spec& s : specs_)
        if (s.name == name) return &s;
    return nullptr;
}

arg_parser::spec* arg_parser::find_short(char c) {
    for (spec& s : specs_)
        if (s.alias != 0 && s.alias == c) return &s;
    return nullptr;
}

bool arg_parser::store(spec& s, const std::string& value, const std::string& shown) {
    auto bad = [&](const std::string& expected) {
        usage_error(shown + ": expected " + expected + ", got '" + value + "'");
        return false;
    };
    switch (s.k) {
    case kind::text:
        if (value.empty()) return bad("a non-empty value");
        *static_cast<std::string*>(s.out) = value;
        return true;
    case kind::integer: {
        long long v = 0;
        const std::string range = "an integer in " + format_number(s.lo) + ".." + format_number(s.hi);
        if (!parse_integer(value, v) || double(v) < s.lo || double(v) > s.hi) return bad(range);
        *static_cast<int*>(s.out) = static_cast<int>(v);
        return true;
    }
    case kind::uinteger: {
        std::uint32_t v = 0;
        if (!parse_unsigned32(value, v)) return bad("an unsigned 32-bit integer");
        *static_cast<std::uint32_t*>(s.out) = v;
        return true;
    }
    case kind::number: {
        double v = 0;
        const std::string range = "a number in " + format_number(s.lo) + ".." + format_number(s.hi);
        if (!parse_number(value, v) || v < s.lo || v > s.hi) return bad(range);
        *static_cast<double*>(s.out) = v;
        return true;
    }
    case kind::choice:
        for (const std::string& c : s.choices)
            if (c == value) {
                *static_cast<std::string*>(s.out) = value;
                return true;
            }
        return bad("one of " + join(s.choices, ", "));
    case kind::size: {
        const std::size_t x = value.find_first_of("xX");
        long long w = 0, h = 0;
        const std::string expected = "WxH with sides in 1.." + format_number(s.hi);
        if (x == std::string::npos || !parse_integer(value.substr(0, x), w) ||
            !parse_integer(value.substr(x + 1), h) || w < 1 || h < 1 || double(w) > s.hi || double(h) > s.hi)
            return bad(expected);
        *static_cast<int*>(s.out) = static_cast<int>(w);
        *static_cast<int*>(s.out2) = static_cast<int>(h);
        return true;
    }
    case kind::flag:
        *static_cast<bool*>(s.out) = true;
        return true;
    }
    return false;
}

std::optional<int> arg_parser::parse(int argc, char** argv) {
    std::vector<std::string> words;
    bool options_ended = false;
    for (int i = 0; i < argc; ++i) {
        const std::string a = argv[i] ? argv[i] : "";
        if (options_ended || a.size() < 2 || a[0] != '-') {
            words.push_back(a);
            continue;
        }
        if (a == "--") {
            options_ended = true;
            continue;
        }
        if (a == "--help" || a == "-h") {
            std::fputs(help_text().c_str(), stdout);
            return 0;
        }
        if (a == "--quiet" || a == "-q") {
            quiet_ = true;
            continue;
        }
        spec* s = nullptr;
        std::string shown = a, inline_value;
        bool has_inline = false;
        if (a[1] == '-') {
            const std::size_t eq = a.find('=');
            shown = a.substr(0, eq);
            if (eq != std::string::npos) {
                inline_value = a.substr(eq + 1);
                has_inline = true;
            }
            s = find_long(shown);
        } else if (a.size() == 2) {
            s = find_short(a[1]);
        }
        if (!s) return usage_error("unknown option '" + shown + "'");
        if (s->seen && s->k != kind::flag) return usage_error(shown + " given twice");
        s->seen = true;
        if (s->k == kind::flag) {
            if (has_inline) return usage_error(shown + " takes no value");
            store(*s, "", shown);
            continue;
        }
        std::string value;
        if (has_inline) {
            value = inline_value;
        } else {
            if (i + 1 >= argc || !argv[i + 1]) return usage_error(shown + " needs a value (" + s->metavar + ")");
            value = argv[++i];
        }
        if (!store(*s, value, shown)) return 2;
    }
    std::size_t required = 0;
    for (const positional_spec& p : positionals_) required += p.required ? 1 : 0;
    if (words.size() > positionals_.size()) {
        const std::string& extra = words[positionals_.size()];
        return usage_error("unexpected argument '" + extra + "'");
    }
    if (words.size() < required) return usage_error("missing " + positionals_[words.size()].metavar);
    for (std::size_t i = 0; i < words.size(); ++i) {
        if (words[i].empty()) return usage_error(positionals_[i].metavar + " is empty");
        *positionals_[i].out = words[i];
    }
    return std::nullopt;
}

std::string arg_parser::help_text() const {
    std::string usage = "usage: " + full_command(command_) + " [options]";
    for (const positional_spec& p : positionals_) usage += p.required ? " " + p.metavar : " [" + p.metavar + "]";
    std::string t = usage + "\n\n" + summary_ + "\n";
    if (!positionals_.empty()) {
        t += "\narguments:\n";
        for (const positional_spec& p : positionals_) t += "  " + p.metavar + "\n      " + p.help + "\n";
    }
    t += "\noptions:\n";
    for (const spec& s : specs_) {
        std::string left = "  ";
        if (s.alias) left += std::string("-") + s.alias + ", ";
        left += s.name;
        if (s.k != kind::flag) left += " " + s.metavar;
        t += left + "\n      " + s.help;
        if (s.k != kind::flag && !s.default_text.empty()) t += " (default: " + s.default_text + ")";
        t += "\n";
    }
    t += "  -q, --quiet\n      print only warnings and errors\n";
    t += "  -h, --help\n      show this help and exit\n";
    if (!epilog_.empty()) t += "\n" + epilog_ + (epilog_.back() == '\n' ? "" : "\n");
    return t;
}

} // namespace q3d::sim
