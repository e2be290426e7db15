# A vehicle's own program that embeds its yardmesh agent. Builds in-tree, or on its own
# against an installed yardmesh:
#   cmake -S deploy/examples/embed -B out/embed -DCMAKE_PREFIX_PATH=<install prefix>
cmake_minimum_required(VERSION 3.25)
project(yardmesh_embed_example LANGUAGES CXX)
if(NOT TARGET yardmesh::agent)
  find_package(yardmesh 0.1 REQUIRED)
endif()
add_executable(vehicle-main main.cpp)
target_link_libraries(vehicle-main PRIVATE yardmesh::agent)
