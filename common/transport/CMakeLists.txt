# yard::transport: the Bus interface, the in-memory backend and the backend registry.
add_library(yard_transport STATIC
  src/bounds.cpp
  src/fault_bus.cpp
  src/inproc_bus.cpp
  src/lockstep.cpp
  src/registry.cpp
  src/validation.cpp
)
add_library(yard::transport ALIAS yard_transport)
target_include_directories(yard_transport PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(yard_transport PUBLIC yard::core Threads::Threads PRIVATE yard_warnings)
