# yard::core: the pure model and planning core. Standard library only: no DDS, no logging,
# no files.
add_library(yard_core STATIC
  src/adaptive.cpp
  src/assignment.cpp
  src/bay_handovers.cpp
  src/bay_schedule.cpp
  src/charging_order.cpp
  src/circles_of_waits.cpp
  src/isolated.cpp
  src/motion.cpp
  src/orchestrated.cpp
  src/path_query.cpp
  src/place_ledger.cpp
  src/priority.cpp
  src/snapshot.cpp
  src/space_time_astar.cpp
  src/station_rules.cpp
  src/task_order.cpp
  src/yard.cpp
)
add_library(yard::core ALIAS yard_core)
target_include_directories(yard_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(yard_core PRIVATE yard_warnings)
