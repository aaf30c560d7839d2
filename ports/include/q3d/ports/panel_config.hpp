// q3d/ports/panel_config.hpp - what a controller + glass variant is: an init table and constants.
//
// Coordinates: the driver addresses the panel in *logical* pixels of the current rotation (x right,
// y down, (0,0) top-left as the user sees it). The controller addresses its memory through CASET/RASET
// after MADCTL has mirrored/exchanged the axes; the glass shows only part of that memory. `offsets[r]`
// is the logical address of the glass's top-left pixel in rotation r: the driver adds it to every window.
//
// Rotation r turns the image r quarter turns clockwise on the glass (rotation 0 = the module's natural
// orientation). Mirroring flips the logical x axis; the driver derives the mirrored MADCTL and offset
// from the constants below (mirror offset = memory extent along x - width - offset), so only the four
// unmirrored rotations are data.
//
// Init tables are byte strings: `cmd, n, p1 .. pn` repeated; when bit 7 of n is set, one more byte
// follows the parameters: a delay in ms. Parameter counts are < 128. The table carries only the vendor
// part (power, gamma, frame rate); the driver sends SWRESET, SLPOUT, COLMOD, MADCTL, INVON/INVOFF,
// NORON and DISPON itself from the constants, so they are never duplicated or contradicted by a table.
#pragma once
#include <cstddef>
#include <cstdint>

#include "q3d/ports/dcs.hpp"

namespace q3d::ports {

inline constexpr std::uint8_t init_delay_flag = 0x80;

struct xy_offset {
    std::uint16_t x = 0, y = 0;
};

struct panel_config {
    const char* controller = "";     // "st7789"
    const char* variant = "";        // "240x240", "greentab", ...
    std::uint16_t width = 0;         // glass size in rotation 0, pixels
    std::uint16_t height = 0;
    std::uint16_t mem_cols = 0;      // controller memory in MADCTL MV = 0 addressing
    std::uint16_t mem_rows = 0;
    std::uint8_t madctl[4] = {};     // per rotation, including the BGR bit: computed by madctl_table()
    xy_offset offsets[4] = {};       // logical address of the glass's top-left, per rotation
    bool invert = false;             // send INVON (IPS glass) instead of INVOFF
    std::uint8_t colmod = dcs::colmod_16bpp;
    const std::uint8_t* init = nullptr;  // vendor init table (format above), may be null
    std::size_t init_len = 0;
    std::uint16_t slpout_wait_ms = 120;
    std::uint16_t dispon_wait_ms = 20;

    [[nodiscard]] constexpr int bytes_per_pixel() const { return dcs::colmod_bytes_per_pixel(colmod); }
};

// Walks an init table. `next` returns false at the end or at a malformed entry (see `malformed`).
class init_table_reader {
public:
    constexpr init_table_reader(const std::uint8_t* table, std::size_t len) : t_(table), len_(len) {}

    struct entry {
        std::uint8_t cmd = 0;
        const std::uint8_t* params = nullptr;
        std::size_t n = 0;
        std::uint16_t delay_ms = 0;
    };

    // A null table must come with len 0 (the driver checks that at run time: comparing a table's
    // address with null is not a constant expression under GCC's sanitizers).
    constexpr bool next(entry& e) {
        if (pos_ >= len_) return false;
        if (pos_ + 2 > len_) return fail();
        e.cmd = t_[pos_];
        const std::uint8_t count = t_[pos_ + 1];
        e.n = count & 0x7Fu;
        const bool has_delay = (count & init_delay_flag) != 0;
        const std::size_t need = 2 + e.n + (has_delay ? 1u : 0u);
        if (pos_ + need > len_) return fail();
        e.params = t_ + pos_ + 2;
        e.delay_ms = has_delay ? t_[pos_ + 2 + e.n] : std::uint16_t{0};
        pos_ += need;
        return true;
    }
    [[nodiscard]] constexpr bool malformed() const { return bad_; }

private:
    constexpr bool fail() {
        bad_ = true;
        return false;
    }
    const std::uint8_t* t_;
    std::size_t len_;
    std::size_t pos_ = 0;
    bool bad_ = false;
};

// True when every entry of the table is complete (checked at compile time for the built-in panels).
[[nodiscard]] constexpr bool init_table_valid(const std::uint8_t* table, std::size_t len) {
    init_table_reader r(table, len);
    init_table_reader::entry e;
    while (r.next(e)) {
    }
    return !r.malformed();
}

// A rotation 0..3 plus a horizontal mirror of the logical image.
struct orientation {
    std::uint8_t rotation = 0;
    bool mirror_x = false;
};

// Logical size in an orientation.
[[nodiscard]] constexpr int logical_width(const panel_config& c, orientation o) {
    return (o.rotation & 1u) ? c.height : c.width;
}
[[nodiscard]] constexpr int logical_height(const panel_config& c, orientation o) {
    return (o.rotation & 1u) ? c.width : c.height;
}

// How a module's glass sits on its controller's memory, from which every rotation's MADCTL follows:
// the memory mirrors (MX, MY) that show rotation 0 upright, and the colour order the glass expects.
struct madctl_basis {
    bool mx = false;
    bool my = false;
    bool bgr = false;
};

// MADCTL of rotation r (0..3, each a quarter turn clockwise). Turning the image a quarter turn clockwise
// exchanges the axes (MV) and mirrors the new x (MX): the unmirrored sequence is none, MX|MV, MX|MY,
// MY|MV; the basis's mirrors compose with it by exclusive or (a mirror applied twice cancels).
[[nodiscard]] constexpr std::uint8_t madctl_of_rotation(madctl_basis b, std::uint8_t r) {
    constexpr std::uint8_t turns[4] = {0, dcs::madctl_mx | dcs::madctl_mv, dcs::madctl_mx | dcs::madctl_my,
                                       dcs::madctl_my | dcs::madctl_mv};
    const std::uint8_t flips = static_cast<std::uint8_t>((b.mx ? dcs::madctl_mx : 0u) | (b.my ? dcs::madctl_my : 0u));
    return static_cast<std::uint8_t>((turns[r & 3u] ^ flips) | (b.bgr ? dcs::madctl_bgr : 0u));
}

// Fills c.madctl for every rotation from the basis (what each controller's make() calls).
constexpr void set_madctl(panel_config& c, madctl_basis b) {
    for (std::uint8_t r = 0; r < 4; ++r) c.madctl[r] = madctl_of_rotation(b, r);
}

// The same panel with the other colour order (for modules whose glass is wired the other way round).
[[nodiscard]] constexpr panel_config with_other_colour_order(panel_config c) {
    for (std::uint8_t& m : c.madctl) m = static_cast<std::uint8_t>(m ^ dcs::madctl_bgr);
    return c;
}

// MADCTL for an orientation: mirroring x flips MX when the axes are not exchanged, else MY (with MV the
// logical x axis runs along memory rows).
[[nodiscard]] constexpr std::uint8_t madctl_for(const panel_config& c, orientation o) {
    const std::uint8_t m = c.madctl[o.rotation & 3u];
    if (!o.mirror_x) return m;
    const std::uint8_t flip = (m & dcs::madctl_mv) ? dcs::madctl_my : dcs::madctl_mx;
    return static_cast<std::uint8_t>(m ^ flip);
}

// The glass's top-left logical address for an orientation.
[[nodiscard]] constexpr xy_offset offset_for(const panel_config& c, orientation o) {
    xy_offset off = c.offsets[o.rotation & 3u];
    if (o.mirror_x) {
        const int extent = (c.madctl[o.rotation & 3u] & dcs::madctl_mv) ? c.mem_rows : c.mem_cols;
        off.x = static_cast<std::uint16_t>(extent - logical_width(c, o) - off.x);
    }
    return off;
}

// Sanity of the constants: the glass fits in memory in every rotation. (Used in static_asserts.)
[[nodiscard]] constexpr bool panel_config_valid(const panel_config& c) {
    if (c.width == 0 || c.height == 0 || c.bytes_per_pixel() == 0) return false;
    for (std::uint8_t r = 0; r < 4; ++r) {
        const bool mv = (c.madctl[r] & dcs::madctl_mv) != 0;
        const int ext_x = mv ? c.mem_rows : c.mem_cols;
        const int ext_y = mv ? c.mem_cols : c.mem_rows;
        const orientation o{r, false};
        if (c.offsets[r].x + logical_width(c, o) > ext_x) return false;
        if (c.offsets[r].y + logical_height(c, o) > ext_y) return false;
    }
    return init_table_valid(c.init, c.init_len);
}

} // namespace q3d::ports
