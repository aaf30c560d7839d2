// host_sim/mesh_io/text_check.hpp - is this text the loaders can read (ASCII / UTF-8)?
#pragma once
#include <cstddef>
#include <string>
#include <string_view>

namespace q3d::sim {

// Checks `data` is UTF-8 (a UTF-8 byte-order mark is allowed and skipped: `body_offset` says where the
// text starts). UTF-16/32 byte-order marks, NUL bytes and invalid UTF-8 sequences are refused with
// err = "NAME:LINE: reason".
bool check_text(std::string_view data, const std::string& name, std::size_t& body_offset, std::string& err);

} // namespace q3d::sim
