# libFuzzer targets (clang only: configure with -DCMAKE_CXX_COMPILER=clang++ -DYARD_FUZZ=ON).
# Each is also a ctest case that fuzzes for YARD_FUZZ_SECONDS from a copy of its seed corpus.
add_executable(fuzz-yard-file fuzz_yard_file.cpp)
target_link_libraries(fuzz-yard-file PRIVATE yard::config yard_warnings)
add_executable(fuzz-messages fuzz_messages.cpp)
target_link_libraries(fuzz-messages PRIVATE yard::transport yard::config yard_warnings)
target_compile_definitions(fuzz-messages PRIVATE YARD_FUZZ_YARD="${PROJECT_SOURCE_DIR}/deploy/yards/small.yaml")
set(YARD_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzz target runs as a ctest case")
foreach(target IN ITEMS fuzz-yard-file fuzz-messages)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  string(REPLACE "fuzz-" "" corpus ${target})
  add_test(NAME "fuzz: ${corpus}"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-fuzzer.sh $<TARGET_FILE:${target}>
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus} ${YARD_FUZZ_SECONDS})
  set_tests_properties("fuzz: ${corpus}" PROPERTIES LABELS fuzz TIMEOUT 600)
endforeach()
