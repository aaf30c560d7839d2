// tests/panel/fake_gpiod.hpp - the world a recording double of libgpiod sees: which chips /dev has,
// which lines other consumers hold, which calls fail; and what q3d asked for, as a trace that reads
// the same for both API versions (fake_gpiod_v1.cpp: 1.6 signatures; fake_gpiod_v2.cpp: 2.x; the
// recording they share: fake_gpiod.cpp).
#pragma once
#include <map>
#include <string>
#include <vector>

namespace q3d::test {

struct fake_chip_spec {
    std::string path;   // "/dev/gpiochip0"
    std::string label;  // "pinctrl-bcm2711"
    int lines = 58;
};

struct fake_gpiod_world {
    std::vector<fake_chip_spec> chips;
    int open_errno = 0;                 // every chip open fails with it (EACCES: not in the gpio group)
    std::map<int, std::string> held;    // line offset -> consumer already holding it (EBUSY)
    int set_errno = 0;                  // every value change fails with it
    std::vector<std::string> trace;     // "open /dev/gpiochip1", "request 25 out 1 q3d", "set 25 0", ...
    int chips_open = 0, lines_held = 0; // what q3d holds right now (0 after close: nothing half-open)
    std::string api;                    // "1.6" or "2.x": which double is linked

    void reset() { *this = fake_gpiod_world{}; }
    std::string joined() const {
        std::string s;
        for (const std::string& t : trace) s += t + "\n";
        return s;
    }
};

fake_gpiod_world& fake_gpiod();
extern const char* const fake_gpiod_api;  // each double's API version ("1.6", "2.x")

// The recording part both doubles share (fake_gpiod.cpp): each checks the world, sets errno and
// returns false or null on failure, and appends to the trace on success. The doubles only adapt the
// calls of their API to these.
const fake_chip_spec* fake_open_chip(const char* path);  // ENOENT, or the world's open_errno
void fake_close_chip(const fake_chip_spec& chip);
bool fake_request_output(unsigned int offset, int value, const std::string& consumer);  // EBUSY if held
bool fake_set_value(unsigned int offset, int value);                                    // set_errno
void fake_release(unsigned int offset);
const char* fake_other_consumer(unsigned int offset);  // who else holds the line, or null

} // namespace q3d::test
