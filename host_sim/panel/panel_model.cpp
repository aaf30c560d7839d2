// host_sim/panel/panel_model.cpp - the models' data (see panel_model.hpp).
#include "panel/panel_model.hpp"

#include <cctype>

namespace q3d::sim {
namespace {

std::vector<command_arity> arities(std::initializer_list<std::pair<std::uint8_t, std::uint8_t>> list) {
    std::vector<command_arity> v;
    for (const auto& p : list) v.push_back({p.first, p.second, p.second});
    return v;
}

std::vector<command_arity> st7789_vendor() {
    return arities({{0xB2, 5}, {0xB7, 1}, {0xBB, 1}, {0xC0, 1}, {0xC2, 1}, {0xC3, 1}, {0xC4, 1}, {0xC6, 1},
                    {0xD0, 2}, {0xE0, 14}, {0xE1, 14}});
}
std::vector<command_arity> ili9341_vendor() {
    return arities({{0xCF, 3}, {0xED, 4}, {0xE8, 3}, {0xCB, 5}, {0xF7, 1}, {0xEA, 2}, {0xC0, 1}, {0xC1, 1},
                    {0xC5, 2}, {0xC7, 1}, {0xB1, 2}, {0xB6, 3}, {0xF2, 1}, {0xE0, 15}, {0xE1, 15}});
}
std::vector<command_arity> st7735_vendor() {
    return arities({{0xB1, 3}, {0xB2, 3}, {0xB3, 6}, {0xB4, 1}, {0xC0, 3}, {0xC1, 1}, {0xC2, 2}, {0xC3, 2},
                    {0xC4, 2}, {0xC5, 1}, {0xE0, 16}, {0xE1, 16}});
}
std::vector<command_arity> gc9a01_vendor() {
    auto v = arities({{0xFE, 0}, {0xEF, 0}, {0xEB, 1}, {0x84, 1}, {0x85, 1}, {0x86, 1}, {0x87, 1}, {0x88, 1},
                      {0x89, 1}, {0x8A, 1}, {0x8B, 1}, {0x8C, 1}, {0x8D, 1}, {0x8E, 1}, {0x8F, 1}, {0xB6, 2},
                      {0x90, 4}, {0xBD, 1}, {0xBC, 1}, {0xFF, 3}, {0xC3, 1}, {0xC4, 1}, {0xC9, 1}, {0xBE, 1},
                      {0xE1, 2}, {0xDF, 3}, {0xF0, 6}, {0xF1, 6}, {0xF2, 6}, {0xF3, 6}, {0xED, 2}, {0xAE, 1},
                      {0xCD, 1}, {0x70, 9}, {0xE8, 1}, {0x62, 12}, {0x63, 12}, {0x64, 7}, {0x66, 10}, {0x67, 10},
                      {0x74, 7}, {0x98, 2}});
    return v;
}
std::vector<command_arity> ili9488_vendor() {
    auto v = arities({{0xE0, 15}, {0xE1, 15}, {0xC0, 2}, {0xC1, 1}, {0xC5, 3}, {0xB0, 1}, {0xB1, 1}, {0xB4, 1},
                      {0xE9, 1}, {0xF7, 4}});
    v.push_back({0xB6, 2, 3});  // display function control: the third parameter is optional
    return v;
}

// The fields every model sets: which controller, its memory, and where the glass sits in it.
panel_model glass_in_memory(std::string controller, std::string variant, int mem_cols, int mem_rows, int col,
                            int row, int w, int h, std::vector<command_arity> vendor) {
    panel_model m;
    m.controller = std::move(controller);
    m.variant = std::move(variant);
    m.mem_cols = mem_cols;
    m.mem_rows = mem_rows;
    m.glass_col = col;
    m.glass_row = row;
    m.glass_w = w;
    m.glass_h = h;
    m.vendor = std::move(vendor);
    return m;
}

panel_model st7789(const char* variant, int col, int row, int w, int h) {
    panel_model m = glass_in_memory("st7789", variant, 240, 320, col, row, w, h, st7789_vendor());
    m.glass_inverted = true;
    return m;
}

panel_model st7735(const char* variant, int col, int row, int w, int h) {
    panel_model m = glass_in_memory("st7735", variant, 132, 162, col, row, w, h, st7735_vendor());
    m.mount_mx = m.mount_my = true;
    m.glass_bgr = true;
    return m;
}

panel_model ilitek(const char* name, int w, int h, bool spi16, std::vector<command_arity> vendor) {
    panel_model m = glass_in_memory(name, std::to_string(w) + "x" + std::to_string(h), w, h, 0, 0, w, h,
                                    std::move(vendor));
    m.mount_mx = true;
    m.glass_bgr = true;
    m.spi_16bpp = spi16;
    return m;
}

panel_model gc9a01() {
    panel_model m = glass_in_memory("gc9a01", "240x240", 240, 240, 0, 0, 240, 240, gc9a01_vendor());
    m.glass_bgr = true;
    m.glass_inverted = true;
    m.needs_unlock = true;
    return m;
}

std::vector<panel_model> build() {
    std::vector<panel_model> v;
    v.push_back(st7789("240x240", 0, 0, 240, 240));
    v.push_back(st7789("135x240", 52, 40, 135, 240));
    v.push_back(st7789("240x280", 0, 20, 240, 280));
    v.push_back(st7789("240x320", 0, 0, 240, 320));
    v.push_back(ilitek("ili9341", 240, 320, true, ili9341_vendor()));
    v.push_back(st7735("128x160", 2, 1, 128, 160));
    v.push_back(st7735("128x128", 2, 31, 128, 128));
    v.push_back(st7735("80x160", 28, 2, 80, 160));
    v.push_back(gc9a01());
    v.push_back(ilitek("ili9488", 320, 480, false, ili9488_vendor()));
    return v;
}

bool same_name(const std::string& a, const std::string& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
    return true;
}

} // namespace

const std::vector<panel_model>& panel_models() {
    static const std::vector<panel_model> models = build();
    return models;
}

const panel_model* find_panel_model(const std::string& controller, int w, int h) {
    for (const panel_model& m : panel_models()) {
        if (!same_name(m.controller, controller)) continue;
        if (w == 0) return &m;
        if ((m.glass_w == w && m.glass_h == h) || (m.glass_w == h && m.glass_h == w)) return &m;
    }
    return nullptr;
}

} // namespace q3d::sim
