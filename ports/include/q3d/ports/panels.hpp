// q3d/ports/panels.hpp - every built-in controller variant, and lookup by name and size.
#pragma once
#include <cstddef>

#include "q3d/ports/controllers/gc9a01.hpp"
#include "q3d/ports/controllers/ili9341.hpp"
#include "q3d/ports/controllers/ili9488.hpp"
#include "q3d/ports/controllers/st7735.hpp"
#include "q3d/ports/controllers/st7789.hpp"

namespace q3d::ports {

// The first variant of each controller is its default (what `--panel NAME` without `--size` gets).
inline constexpr const panel_config* builtin_panels[] = {
    &st7789::panel_240x240, &st7789::panel_135x240, &st7789::panel_240x280, &st7789::panel_240x320,
    &ili9341::panel_240x320,
    &st7735::panel_128x160, &st7735::panel_128x128, &st7735::panel_80x160,
    &gc9a01::panel_240x240,
    &ili9488::panel_320x480,
};
inline constexpr std::size_t builtin_panel_count = sizeof(builtin_panels) / sizeof(builtin_panels[0]);

namespace detail {
constexpr bool same_name(const char* a, const char* b) {
    for (; *a != '\0' && *b != '\0'; ++a, ++b) {
        const char ca = (*a >= 'A' && *a <= 'Z') ? static_cast<char>(*a - 'A' + 'a') : *a;
        const char cb = (*b >= 'A' && *b <= 'Z') ? static_cast<char>(*b - 'A' + 'a') : *b;
        if (ca != cb) return false;
    }
    return *a == *b;
}
} // namespace detail

// The variant of `controller` (case-insensitive) whose glass is width x height in either orientation
// (so "160x80" finds the 80x160 ST7735); width == 0 picks the default variant. Null when none matches.
[[nodiscard]] constexpr const panel_config* find_panel(const char* controller, int width = 0, int height = 0) {
    if (controller == nullptr) return nullptr;
    for (const panel_config* c : builtin_panels) {
        if (!detail::same_name(c->controller, controller)) continue;
        if (width == 0) return c;
        if ((c->width == width && c->height == height) || (c->width == height && c->height == width)) return c;
    }
    return nullptr;
}

} // namespace q3d::ports
