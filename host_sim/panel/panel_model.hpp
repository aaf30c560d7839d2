// host_sim/panel/panel_model.hpp - the physics of each controller + glass variant, for the virtual panel.
//
// This is written from the datasheets' memory maps, independently of the driver's constants in
// ports/ (which are per-rotation offsets and MADCTL values): the end-to-end tests check that the driver's
// constants produce the right image on this model, so a wrong offset table cannot agree with itself.
//
// Memory is addressed as the controller does with MADCTL = 0: `mem_cols` x `mem_rows`. The glass shows
// the rectangle (glass_col, glass_row, glass_w, glass_h) of it. `mount_mx` / `mount_my`: the module is
// mounted so that its upright view is the memory mirrored in x / y (ST7735 modules: both, half a turn).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace q3d::sim {

struct command_arity {
    std::uint8_t cmd;
    std::uint8_t min_params, max_params;
};

struct panel_model {
    std::string controller, variant;
    int mem_cols = 0, mem_rows = 0;
    int glass_col = 0, glass_row = 0, glass_w = 0, glass_h = 0;
    bool mount_mx = false, mount_my = false;
    bool glass_bgr = false;       // the glass's subpixels are B,G,R: MADCTL BGR must be set
    bool glass_inverted = false;  // IPS glass that shows inverted colours unless INVON
    bool spi_16bpp = true;        // accepts COLMOD 16 bpp over SPI (ILI9488 does not)
    bool needs_unlock = false;    // vendor registers locked until 0xFE, 0xEF (GC9A01)
    std::vector<command_arity> vendor;  // vendor commands the model knows, with their parameter counts
};

// All models, in the order of ports' builtin_panels.
const std::vector<panel_model>& panel_models();
// The model of `controller` (case-insensitive) with glass w x h in either orientation; w == 0: the
// first variant. Null when none matches.
const panel_model* find_panel_model(const std::string& controller, int w = 0, int h = 0);

} // namespace q3d::sim
