# yard::station: station agents (admission and utilization), a library for yard-station.
add_library(yard_station STATIC
  src/station_host.cpp
)
add_library(yard::station ALIAS yard_station)
target_include_directories(yard_station PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(yard_station PUBLIC yard::core yard::transport PRIVATE yard_warnings)

add_executable(yard-station src/main.cpp)
target_link_libraries(yard-station PRIVATE yard::thread_id_cache yard::station yard::config yard::process yard_warnings)
install(TARGETS yard-station RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
