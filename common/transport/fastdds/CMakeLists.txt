# yard::transport_fastdds: the Fast DDS backend, which processes load as the module of plugin/.
# Types are generated from idl/yard.idl at build time by fastddsgen (needs a Java runtime;
# never committed) into the build tree.
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(generated_files ${generated}/yard.cxx ${generated}/yard.h ${generated}/yardPubSubTypes.cxx ${generated}/yardPubSubTypes.h)
# -replace: without it fastddsgen silently keeps stale files. No -typeobject, no -typeros2:
# both break interoperation with Cyclone DDS.
add_custom_command(
  OUTPUT ${generated_files}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${generated}
  COMMAND ${FASTDDSGEN} -replace -cs -d ${generated} ${PROJECT_SOURCE_DIR}/idl/yard.idl
  DEPENDS ${PROJECT_SOURCE_DIR}/idl/yard.idl
  COMMENT "fastddsgen idl/yard.idl"
  VERBATIM)

# The generated code is vendor code: compiled without the project's warning flags, and its
# headers are system headers to whoever includes them.
add_library(yard_idl_fastdds OBJECT ${generated}/yard.cxx ${generated}/yardPubSubTypes.cxx)
target_include_directories(yard_idl_fastdds SYSTEM PUBLIC ${generated})
target_link_libraries(yard_idl_fastdds PUBLIC fastrtps fastcdr)
set_target_properties(yard_idl_fastdds PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(yard_transport_fastdds STATIC
  src/convert.cpp
  src/endpoint_qos.cpp
  src/fastdds_bus.cpp
  src/teardown.cpp
  src/participant_setup.cpp
)
add_library(yard::transport_fastdds ALIAS yard_transport_fastdds)
target_include_directories(yard_transport_fastdds PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(yard_transport_fastdds PUBLIC yard::transport PRIVATE yard_idl_fastdds fastrtps fastcdr Boost::headers Threads::Threads yard_warnings)
add_subdirectory(plugin)
