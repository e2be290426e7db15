# yard::transport_cyclonedds: the Cyclone DDS backend, which processes load as the module of
# plugin/. The C types are generated from idl/yard.idl at build time by idlc (never committed)
# and compiled into this library only.
find_package(CycloneDDS REQUIRED)
idlc_generate(TARGET yard_idl_cyclonedds FILES ${PROJECT_SOURCE_DIR}/idl/yard.idl)
# The generated C is vendor code: compiled on its own without the project's warning flags,
# its header a system header to whoever includes it. (idlc_generate's target carries the
# sources as interface sources, which would compile them inside every consumer.)
add_library(yard_idl_cyclonedds_c OBJECT)
target_link_libraries(yard_idl_cyclonedds_c PRIVATE yard_idl_cyclonedds PUBLIC CycloneDDS::ddsc)
target_include_directories(yard_idl_cyclonedds_c SYSTEM INTERFACE ${CMAKE_CURRENT_BINARY_DIR})

add_library(yard_transport_cyclonedds STATIC
  src/convert.cpp
  src/cyclonedds_bus.cpp
)
add_library(yard::transport_cyclonedds ALIAS yard_transport_cyclonedds)
target_include_directories(yard_transport_cyclonedds PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(yard_transport_cyclonedds PUBLIC yard::transport PRIVATE yard_idl_cyclonedds_c yard_warnings)
add_subdirectory(plugin)
