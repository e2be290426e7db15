# yard::config: YAML configuration files, validated with errors naming file, key and line.
add_library(yard_config STATIC
  src/policy_file.cpp
  src/yard_file.cpp
  src/yard_generator.cpp
  src/yard_writer.cpp
)
add_library(yard::config ALIAS yard_config)
target_include_directories(yard_config PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(yard_config PUBLIC yard::core PRIVATE yaml-cpp yard_warnings)
target_compile_definitions(yard_config PRIVATE
  YARD_SOURCE_PRESET_DIR="${PROJECT_SOURCE_DIR}/deploy/yards"
  YARD_INSTALL_PRESET_DIR="${CMAKE_INSTALL_FULL_DATADIR}/yardmesh/yards")
