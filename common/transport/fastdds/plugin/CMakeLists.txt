# yardmesh-transport-fastdds.so: the Fast DDS backend as a module that yard::transports loads only
# in a process that chooses it. The static libraries inside stay private to the module
# (--exclude-libs), so it never binds to another copy of them in the process that loads it.
add_library(yard_transport_fastdds_plugin MODULE plugin.cpp)
target_link_libraries(yard_transport_fastdds_plugin PRIVATE yard::transport_fastdds yard_warnings)
target_compile_definitions(yard_transport_fastdds_plugin PRIVATE YARD_PLUGIN_BUILD_ID="${YARD_PLUGIN_BUILD_ID}")
target_link_options(yard_transport_fastdds_plugin PRIVATE -Wl,--exclude-libs,ALL
                    $<$<NOT:$<BOOL:${YARD_FUZZ}>>:-Wl,--no-undefined>)
set_target_properties(yard_transport_fastdds_plugin PROPERTIES
  PREFIX "" OUTPUT_NAME yardmesh-transport-fastdds
  LIBRARY_OUTPUT_DIRECTORY ${YARD_PLUGIN_BUILD_DIR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
install(TARGETS yard_transport_fastdds_plugin LIBRARY DESTINATION ${YARD_PLUGIN_INSTALL_DIR})
