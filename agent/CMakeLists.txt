# yard::agent: vehicle agents, a library that vehicles can embed and that yard-agent runs.
add_library(yard_agent STATIC
  src/vehicle_host.cpp
)
add_library(yard::agent ALIAS yard_agent)
target_include_directories(yard_agent PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(yard_agent PUBLIC yard::core yard::transport PRIVATE yard_warnings)

add_executable(yard-agent src/main.cpp)
target_link_libraries(yard-agent PRIVATE yard::agent yard::config yard::transports CLI11::CLI11 spdlog::spdlog yard_warnings)
install(TARGETS yard-agent RUNTIME DESTINATION bin)
