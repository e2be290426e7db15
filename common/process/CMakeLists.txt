# yard::process: what the yard-agent and yard-station executables share: transport options on
# the command line, opening the process's one participant, joining the run, driving ticks.
add_library(yard_process STATIC
  src/participant.cpp
)
add_library(yard::process ALIAS yard_process)
target_include_directories(yard_process PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(yard_process PUBLIC yard::transport yard::config CLI11::CLI11 spdlog::spdlog
                      PRIVATE yard::transports yard_warnings)
