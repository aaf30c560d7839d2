// host_sim/panel/virtual_panel.hpp - a model of a DCS controller that decodes the exact bytes a driver
// sends and shows what its glass would: state machine, memory, MADCTL addressing, window wrap-around.
//
// Feed it byte by byte as the wire carries them: command() for a byte with DC low, data() for bytes
// with DC high, reset_line() for the RESET pin, elapse_ms() for time passing (the driver's delays), then
// end_of_stream() so the last command's parameter count is checked. glass() is the upright image the
// user sees; errors() lists every protocol violation with the byte index where it happened.
//
// Model: memory cells hold the colour as the pixel format decodes it (pixel.hpp's exact expansions), so
// a frame sent as rgb565_be reads back equal to the rgb565_be framebuffer's to_rgb8(). Logical address
// (column c, row r) maps to memory as the controllers do: MV exchanges (c, r), then MX mirrors memory
// columns and MY memory rows. The glass applies BGR (MADCTL bit XOR the glass's order) and inversion
// (INVON XOR an IPS glass's own inversion) when shown; it is black while asleep, off or unlit.
// Power-up memory is deterministic noise so unwritten areas are visible.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "image/image.hpp"
#include "panel/panel_model.hpp"

namespace q3d::sim {

enum class panel_fault {
    pixel_before_window,      // RAMWR data before both CASET and RASET since reset
    write_before_sleep_out,   // RAMWR data while the controller sleeps
    write_while_display_off,  // RAMWR data before DISPON (or after DISPOFF)
    bad_param_count,          // a command got fewer or more parameter bytes than it takes
    bad_pixel_length,         // a RAMWR's data length is not a multiple of the pixel size
    unknown_command,          // a command byte the controller does not know
    too_soon,                 // a command inside a reset / sleep-out settle time
    window_out_of_range,      // a window beyond the addressable memory, or start after end
    unsupported_colmod,       // a pixel format the controller cannot take over SPI
    locked_register,          // a vendor register before its unlock sequence (GC9A01: 0xFE, 0xEF)
    bytes_during_reset,       // bytes while RESET is held low
    data_without_command,     // data bytes before any command
};

[[nodiscard]] const char* to_string(panel_fault f);

struct panel_error {
    panel_fault kind;
    std::size_t at_byte;  // index of the offending byte among all bytes received (commands and data)
    std::string what;
};

class virtual_panel {
public:
    explicit virtual_panel(const panel_model& model);

    void command(std::uint8_t cmd);
    void data(const std::uint8_t* bytes, std::size_t n);
    void data(std::uint8_t byte) { data(&byte, 1); }
    void reset_line(bool asserted);
    void elapse_ms(std::uint32_t ms);
    void backlight(std::uint8_t level) { backlight_ = level; }
    void end_of_stream();

    [[nodiscard]] image_rgb glass() const;     // upright, glass size, as the user sees it
    [[nodiscard]] image_rgb memory() const;    // the whole controller memory, MADCTL = 0 layout
    [[nodiscard]] const std::vector<panel_error>& errors() const { return errors_; }
    [[nodiscard]] bool has_error(panel_fault f) const;
    void clear_errors() { errors_.clear(); }
    [[nodiscard]] std::string error_report() const;  // one line per error

    [[nodiscard]] const panel_model& model() const { return model_; }
    [[nodiscard]] bool sleeping() const { return sleeping_; }
    [[nodiscard]] bool display_on() const { return display_on_; }
    [[nodiscard]] bool inversion_on() const { return inversion_; }
    [[nodiscard]] std::uint8_t madctl() const { return madctl_; }
    [[nodiscard]] int bytes_per_pixel() const { return bpp_; }
    [[nodiscard]] std::size_t bytes_received() const { return byte_index_; }
    [[nodiscard]] std::size_t pixels_written() const { return pixels_written_; }

private:
    void finish_command();
    void begin_command(std::uint8_t cmd);
    void apply_params();
    void pixel_byte(std::uint8_t b);
    void start_pixels();
    void store_pixel();
    void soft_reset();
    void check_settled(std::uint8_t cmd);
    void fail(panel_fault f, std::string what);
    const command_arity* arity(std::uint8_t cmd) const;
    [[nodiscard]] int logical_cols() const;
    [[nodiscard]] int logical_rows() const;

    panel_model model_;
    std::vector<rgb8> mem_;
    // controller state
    bool sleeping_ = true, display_on_ = false, inversion_ = false, in_reset_ = false;
    bool caset_seen_ = false, raset_seen_ = false, unlock1_ = false, unlock2_ = false;
    std::uint8_t madctl_ = 0, backlight_ = 255;
    int bpp_ = 3;  // power-up COLMOD is 18 bpp on these controllers
    int xs_ = 0, xe_ = 0, ys_ = 0, ye_ = 0;  // window, inclusive, logical addresses
    // the command being received
    bool have_cmd_ = false;
    std::uint8_t cmd_ = 0;
    std::vector<std::uint8_t> params_;
    std::size_t cmd_at_ = 0;
    // RAMWR progress
    bool ramwr_started_ = false, window_ok_ = false;
    std::size_t ramwr_bytes_ = 0;
    int cx_ = 0, cy_ = 0;
    std::uint8_t px_[3] = {};
    int px_fill_ = 0;
    // timing: ms of delay since the events that need settling
    std::uint64_t since_reset_release_ = 1u << 30, since_swreset_ = 1u << 30, since_slpout_ = 1u << 30;
    std::uint64_t since_slpin_ = 1u << 30;
    std::size_t byte_index_ = 0, pixels_written_ = 0;
    std::vector<panel_error> errors_;
};

} // namespace q3d::sim
