# yard::transport_cyclonedds: the Cyclone DDS backend, which processes load as the module of
# plugin/. The C types are generated from idl/yard.idl at build time by idlc (never committed)
# and compiled into this library only.
find_package(CycloneDDS REQUIRED)
idlc_generate(TARGET yard_idl_cyclonedds FILES ${PROJECT_SOURCE_DIR}/idl/yard.idl)

add_library(yard_transport_cyclonedds STATIC
  src/convert.cpp
  src/cyclonedds_bus.cpp
)
add_library(yard::transport_cyclonedds ALIAS yard_transport_cyclonedds)
target_include_directories(yard_transport_cyclonedds PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(yard_transport_cyclonedds PUBLIC yard::transport PRIVATE yard_idl_cyclonedds CycloneDDS::ddsc)
# Generated C compiles with this target's flags; keep the project's warnings off it only.
target_compile_options(yard_transport_cyclonedds PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow>)
if(YARD_WARNINGS_AS_ERRORS)
  target_compile_options(yard_transport_cyclonedds PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-Werror>)
endif()
add_subdirectory(plugin)
