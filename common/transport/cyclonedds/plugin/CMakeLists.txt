# yardmesh-transport-cyclonedds.so: the Cyclone DDS backend as a module loaded only when chosen.
yard_transport_plugin(cyclonedds plugin.cpp)
