# yard::transports: registers every backend built with this tree. The DDS ones are plugin
# modules loaded on first use (yard/transport/plugin.hpp), so that a process maps only the
# chosen vendor's libraries.
add_library(yard_transports STATIC
  src/builtin.cpp
)
add_library(yard::transports ALIAS yard_transports)
target_include_directories(yard_transports PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(yard_transports PUBLIC yard::transport PRIVATE ${CMAKE_DL_LIBS} yard_warnings)
target_compile_definitions(yard_transports PRIVATE
  YARD_PLUGIN_BUILD_ID="${YARD_PLUGIN_BUILD_ID}"
  YARD_PLUGIN_BUILD_DIR="${YARD_PLUGIN_BUILD_DIR}"
  YARD_PLUGIN_INSTALL_DIR="${CMAKE_INSTALL_PREFIX}/${YARD_PLUGIN_INSTALL_DIR}"
  YARD_PLUGIN_RELATIVE_DIR="${YARD_PLUGIN_INSTALL_DIR}")
foreach(vendor IN ITEMS cyclonedds fastdds)
  string(TOUPPER ${vendor} upper)
  if(YARD_WITH_${upper})
    # Whatever links the registry gets the modules built too.
    add_dependencies(yard_transports yard_transport_${vendor}_plugin)
    target_compile_definitions(yard_transports PRIVATE YARD_WITH_${upper})
  endif()
endforeach()
