# yard::transport: the Bus interface, the in-memory backend and the backend registry.
add_library(yard_transport STATIC
  src/batching.cpp
  src/bounds.cpp
  src/fault_bus.cpp
  src/inproc_bus.cpp
  src/joining.cpp
  src/lockstep.cpp
  src/registry.cpp
  src/security.cpp
  src/validation.cpp
  src/world_inbox.cpp
)
add_library(yard::transport ALIAS yard_transport)
target_include_directories(yard_transport PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(yard_transport PUBLIC yard::core Threads::Threads PRIVATE OpenSSL::Crypto yard_warnings)

# yard_transport_plugin(VENDOR SOURCE): yard::transport_VENDOR as the module
# yardmesh-transport-VENDOR.so, which yard::transports loads only in a process that chooses
# that vendor (yard/transport/plugin.hpp). The static libraries inside stay private to the
# module (--exclude-libs), so it never binds to another copy of them in the process that loads it.
function(yard_transport_plugin vendor source)
  set(target yard_transport_${vendor}_plugin)
  add_library(${target} MODULE ${source})
  target_link_libraries(${target} PRIVATE yard::transport_${vendor} yard_warnings)
  target_compile_definitions(${target} PRIVATE YARD_PLUGIN_BUILD_ID="${YARD_PLUGIN_BUILD_ID}")
  target_link_options(${target} PRIVATE -Wl,--exclude-libs,ALL $<$<NOT:$<BOOL:${YARD_FUZZ}>>:-Wl,--no-undefined>)
  set_target_properties(${target} PROPERTIES
    PREFIX "" OUTPUT_NAME yardmesh-transport-${vendor}
    LIBRARY_OUTPUT_DIRECTORY ${YARD_PLUGIN_BUILD_DIR}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  install(TARGETS ${target} LIBRARY DESTINATION ${YARD_PLUGIN_INSTALL_DIR})
endfunction()
