# yard::sim: the world (arrivals, completions, ground truth, trace), the in-process run and
# the experiment runner; yardsim is its thin executable.
add_library(yard_sim STATIC
  src/experiment.cpp
  src/experiment_files.cpp
  src/random.cpp
  src/run.cpp
  src/run_peers.cpp
  src/station_watch.cpp
  src/summary.cpp
  src/trace.cpp
  src/world.cpp
  src/world_metrics.cpp
  src/world_peers.cpp
)
add_library(yard::sim ALIAS yard_sim)
target_include_directories(yard_sim PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(yard_sim
  PUBLIC yard::core yard::transport nlohmann_json::nlohmann_json
  PRIVATE yard::agent yard::station yard::config yard::transports Threads::Threads yard_warnings)

add_executable(yardsim src/main.cpp src/sizing_commands.cpp)
target_link_libraries(yardsim PRIVATE yard::thread_id_cache yard::sim yard::planner yard::config yard::process yard::transport yard::transports CLI11::CLI11 yard_warnings)
install(TARGETS yardsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/deploy/yards/ DESTINATION ${CMAKE_INSTALL_DATADIR}/yardmesh/yards FILES_MATCHING PATTERN "*.yaml")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/deploy/dds/ DESTINATION ${CMAKE_INSTALL_DATADIR}/yardmesh/dds FILES_MATCHING PATTERN "*.xml")
