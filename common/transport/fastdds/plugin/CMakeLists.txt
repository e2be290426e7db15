# yardmesh-transport-fastdds.so: the Fast DDS backend as a module loaded only when chosen.
yard_transport_plugin(fastdds plugin.cpp)
