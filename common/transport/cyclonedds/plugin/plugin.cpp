// The Cyclone DDS backend as a plugin module (see yard/transport/plugin.hpp).
#include "yard/transport/plugin.hpp"
#include "yard/transport/cyclonedds_bus.hpp"

YARDMESH_TRANSPORT_PLUGIN(yard::transport::make_cyclonedds_bus)
