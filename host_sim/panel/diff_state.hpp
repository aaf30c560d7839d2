// host_sim/panel/diff_state.hpp - the partial-update state of a panel on the host: which diff
// (ports/partial.hpp) and the memory it keeps between frames, in vectors, since the diffs own none.
// q3d-sim panel (panel_session) and q3d-pi both use it; it is a Diff for ports::band_sink.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "q3d/ports/driver.hpp"
#include "q3d/ports/partial.hpp"

namespace q3d::sim {

enum class diff_mode { full, previous_frame, row_hashes, band_hashes };

// The command-line word of a partial update: "prev", "rows" or "bands" (--diff of both programs).
inline diff_mode diff_mode_named(const std::string& word) {
    if (word == "rows") return diff_mode::row_hashes;
    if (word == "bands") return diff_mode::band_hashes;
    return diff_mode::previous_frame;
}

template <class F>
class diff_state {
public:
    // For a width x height panel; band_hashes hashes band_lines rows together.
    diff_state(diff_mode mode, int width, int height, int band_lines) {
        if (mode == diff_mode::previous_frame) {
            prev_.resize(std::size_t(width) * std::size_t(height));
            frame_ = std::make_unique<ports::frame_diff<F>>(prev_.data(), width, height);
        } else if (mode != diff_mode::full) {
            const int group = mode == diff_mode::band_hashes ? band_lines : 1;
            hashes_.resize(std::size_t(ports::row_hash_diff<F>::groups_for(height, group)));
            rows_ = std::make_unique<ports::row_hash_diff<F>>(hashes_.data(), width, height, group);
        }
    }

    // One finished band: what changed (or all of it, for full updates) to the glass.
    template <class Bus>
    [[nodiscard]] status send_band(ports::panel_driver<Bus>& drv, const framebuffer<F>& band) {
        if (frame_) return frame_->send_band(drv, band);
        if (rows_) return rows_->send_band(drv, band);
        return drv.write_band(band);
    }

    // Bytes of RAM kept between frames (0 for full updates).
    [[nodiscard]] std::size_t ram_bytes() const {
        return prev_.size() * sizeof(F) + hashes_.size() * sizeof(std::uint32_t);
    }

private:
    std::vector<F> prev_;
    std::vector<std::uint32_t> hashes_;
    std::unique_ptr<ports::frame_diff<F>> frame_;
    std::unique_ptr<ports::row_hash_diff<F>> rows_;
};

} // namespace q3d::sim
