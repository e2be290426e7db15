# yard::thread_id_cache: a per-thread cache of syscall(SYS_gettid) for the yardmesh
# executables (src/thread_id_cache.cpp says why). An object library, so that its definition
# is always linked in, and exported from the executable, so that libraries loaded later (the
# DDS backend modules and what they load) bind to it ahead of the C library's.
add_library(yard_thread_id_cache OBJECT src/thread_id_cache.cpp)
add_library(yard::thread_id_cache ALIAS yard_thread_id_cache)
target_link_libraries(yard_thread_id_cache PRIVATE yard_warnings INTERFACE ${CMAKE_DL_LIBS} Threads::Threads)
target_link_options(yard_thread_id_cache INTERFACE "LINKER:--export-dynamic-symbol=syscall")
