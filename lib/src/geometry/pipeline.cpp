// The non-template part of the draw loop (see q3d/geometry/pipeline.hpp).
#include "q3d/geometry/pipeline.hpp"

#include <cstddef>

namespace q3d {

status validate_indices(const mesh& m) {
    if (m.vertex_count > 65536u) return status::bad_argument;
    if (m.triangle_count == 0) return status::ok;
    if (m.indices == nullptr) return status::bad_argument;
    const std::size_t n = 3 * std::size_t(m.triangle_count);
    for (std::size_t i = 0; i < n; ++i)
        if (m.indices[i] >= m.vertex_count) return status::bad_argument;
    return status::ok;
}

} // namespace q3d
