# Google Benchmark programs; figures and commands in docs/performance.md. Not run by ctest.
find_package(benchmark REQUIRED)

add_executable(bench_replan bench_replan.cpp)
target_link_libraries(bench_replan PRIVATE yard::core yard::config yard::sim yard::agent yard::station benchmark::benchmark yard_warnings)

add_executable(bench_run bench_run.cpp)
target_link_libraries(bench_run PRIVATE yard::sim yard::config benchmark::benchmark yard_warnings)

add_executable(bench_transport bench_transport.cpp)
target_link_libraries(bench_transport PRIVATE yard::thread_id_cache yard::transports yard::transport benchmark::benchmark yard_warnings)
target_compile_definitions(bench_transport PRIVATE YARD_DDS_PROFILE_DIR="${PROJECT_SOURCE_DIR}/deploy/dds")
