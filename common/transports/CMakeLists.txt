# yard::transports: every backend built into this binary, behind one registration call.
add_library(yard_transports STATIC
  src/builtin.cpp
)
add_library(yard::transports ALIAS yard_transports)
target_include_directories(yard_transports PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(yard_transports PUBLIC yard::transport PRIVATE yard_warnings)
if(YARD_WITH_CYCLONEDDS)
  target_link_libraries(yard_transports PRIVATE yard::transport_cyclonedds)
  target_compile_definitions(yard_transports PRIVATE YARD_WITH_CYCLONEDDS)
endif()
if(YARD_WITH_FASTDDS)
  target_link_libraries(yard_transports PRIVATE yard::transport_fastdds)
  target_compile_definitions(yard_transports PRIVATE YARD_WITH_FASTDDS)
endif()
