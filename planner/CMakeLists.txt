# yard::planner: the capacity planner, a fluid model of a yard that predicts throughput,
# utilization and the risk of facility failure without simulating vehicles.
add_library(yard_planner STATIC
  src/fluid_parts.cpp
  src/free_order.cpp
  src/hold_bay.cpp
  src/plan.cpp
  src/size.cpp
)
add_library(yard::planner ALIAS yard_planner)
target_include_directories(yard_planner PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(yard_planner PUBLIC yard::core PRIVATE yard_warnings)
