// Every ports header compiled alone-together under lib/'s rules (see CMakeLists.txt), plus the driver
// instantiated over each bus so template code is checked too.
#include "q3d/ports/async_bus.hpp"
#include "q3d/ports/band_sink.hpp"
#include "q3d/ports/bus.hpp"
#include "q3d/ports/dcs.hpp"
#include "q3d/ports/driver.hpp"
#include "q3d/ports/mcu/hal_bus.hpp"
#include "q3d/ports/mock/dma_bus.hpp"
#include "q3d/ports/mock/recording_bus.hpp"
#include "q3d/ports/panel_config.hpp"
#include "q3d/ports/panels.hpp"
#include "q3d/ports/partial.hpp"
#include "q3d/ports/test_pattern.hpp"
#include "q3d/ports/wire.hpp"

namespace q3d::ports {
template class panel_driver<recording_bus>;
template class panel_driver<hal_bus>;
template class panel_driver<bus_interface>;
template class panel_driver<mock_dma_bus>;
template class band_sink<mock_dma_bus, row_hash_diff<rgb565_be>>;
template class frame_diff<rgb565_be>;
template class row_hash_diff<rgb666>;

// Used by test_driver.cpp: proves the instantiations above link.
int header_check_panels() { return static_cast<int>(builtin_panel_count); }
} // namespace q3d::ports
