// host_sim/mesh_io/text_check.hpp - is this text the loaders can read (ASCII, UTF-8 or any 8-bit names)?
#pragma once
#include <cstddef>
#include <string>
#include <string_view>

namespace q3d::sim {

// Checks `data` is 8-bit text (a UTF-8 byte-order mark is allowed and skipped: `body_offset` says where
// the text starts). UTF-16/32 byte-order marks and NUL bytes are refused with err = "NAME:LINE: reason".
// Other bytes pass: names and comments are bytes to the loaders (Latin-1 names from older exporters are
// common and never used), while number fields stay strict (their parsers refuse any stray byte).
bool check_text(std::string_view data, const std::string& name, std::size_t& body_offset, std::string& err);

} // namespace q3d::sim
