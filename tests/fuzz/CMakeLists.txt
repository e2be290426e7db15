# libFuzzer targets (clang only: configure with -DCMAKE_CXX_COMPILER=clang++ -DYARD_FUZZ=ON).
# Each is also a ctest case that fuzzes for YARD_FUZZ_SECONDS from a copy of its seed corpus.
add_executable(fuzz-yard-file fuzz_yard_file.cpp)
target_link_libraries(fuzz-yard-file PRIVATE yard::config yard_warnings)
add_executable(fuzz-messages fuzz_messages.cpp)
target_link_libraries(fuzz-messages PRIVATE yard::transport yard::config yard_warnings)
target_compile_definitions(fuzz-messages PRIVATE YARD_FUZZ_YARD="${PROJECT_SOURCE_DIR}/deploy/yards/small.yaml")
set(fuzz_targets fuzz-yard-file fuzz-messages)

# The vendors' own decoding of received bytes, and the backends' conversions, side by side.
if(YARD_WITH_CYCLONEDDS AND YARD_WITH_FASTDDS)
  find_package(CycloneDDS REQUIRED)
  find_package(fastcdr REQUIRED)
  find_package(fastrtps REQUIRED)
  add_executable(fuzz-wire fuzz_wire.cpp wire_cyclonedds.cpp wire_fastdds.cpp)
  # Both vendors generate a yard.h: each translation unit sees only its own, as a system
  # header (vendor code).
  set_source_files_properties(wire_cyclonedds.cpp PROPERTIES
    INCLUDE_DIRECTORIES "${PROJECT_SOURCE_DIR}/common/transport/cyclonedds/src"
    COMPILE_OPTIONS "-isystem;${PROJECT_BINARY_DIR}/common/transport/cyclonedds")
  set_source_files_properties(wire_fastdds.cpp PROPERTIES
    INCLUDE_DIRECTORIES "${PROJECT_SOURCE_DIR}/common/transport/fastdds/src"
    COMPILE_OPTIONS "-isystem;${PROJECT_BINARY_DIR}/common/transport/fastdds/generated")
  target_link_libraries(fuzz-wire PRIVATE yard_transport_cyclonedds yard_transport_fastdds CycloneDDS::ddsc fastrtps
                                          fastcdr yard::core yard_warnings)
  list(APPEND fuzz_targets fuzz-wire)
endif()

set(YARD_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzz target runs as a ctest case")
foreach(target IN LISTS fuzz_targets)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  string(REPLACE "fuzz-" "" corpus ${target})
  add_test(NAME "fuzz: ${corpus}"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-fuzzer.sh $<TARGET_FILE:${target}>
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus} ${YARD_FUZZ_SECONDS})
  set_tests_properties("fuzz: ${corpus}" PROPERTIES LABELS fuzz TIMEOUT 600)
endforeach()
