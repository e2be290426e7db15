# yard::agent: vehicle agents, a library that vehicles can embed and that yard-agent runs.
add_library(yard_agent STATIC
  src/vehicle_host.cpp
)
add_library(yard::agent ALIAS yard_agent)
target_include_directories(yard_agent PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(yard_agent PUBLIC yard::core yard::transport PRIVATE yard_warnings)

add_executable(yard-agent src/main.cpp)
target_link_libraries(yard-agent PRIVATE yard::thread_id_cache yard::agent yard::config yard::process yard_warnings)
install(TARGETS yard-agent RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# yardmesh::agent: what a vehicle's own software links to embed its agent. One shared library
# with the planner and the DDS backends inside; only the public headers show.
add_library(yardmesh_agent SHARED src/embedded_vehicle.cpp)
add_library(yardmesh::agent ALIAS yardmesh_agent)
target_link_libraries(yardmesh_agent PRIVATE yard::agent yard::config yard::process yard_warnings)
target_include_directories(yardmesh_agent PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/common/core/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(yardmesh_agent PUBLIC cxx_std_20)
set_target_properties(yardmesh_agent PROPERTIES OUTPUT_NAME yardmesh-agent EXPORT_NAME agent
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
install(TARGETS yardmesh_agent EXPORT yardmesh-targets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES include/yard/agent/embedded_vehicle.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/yard/agent)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/common/core/include/yard/core DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/yard)
