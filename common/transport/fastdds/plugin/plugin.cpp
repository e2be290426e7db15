// The Fast DDS backend as a plugin module (see yard/transport/plugin.hpp).
#include "yard/transport/plugin.hpp"
#include "yard/transport/fastdds_bus.hpp"

YARDMESH_TRANSPORT_PLUGIN(yard::transport::make_fastdds_bus)
