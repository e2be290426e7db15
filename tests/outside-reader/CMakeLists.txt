# A reader that knows yardmesh only by its wire contract: built from idl/yard.idl alone with
# each vendor's own generator, linked against nothing of this repository, as a depot's own
# monitoring tool would be. tests/transport/outside-reader.sh builds it into a scratch folder
# and runs it beside a live run. YARD_IDL names the IDL file.
cmake_minimum_required(VERSION 3.25)
project(yard_outside_reader LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT YARD_IDL)
  message(FATAL_ERROR "pass -DYARD_IDL=/path/to/idl/yard.idl")
endif()

find_package(CycloneDDS REQUIRED)
idlc_generate(TARGET yard_types_c FILES ${YARD_IDL})
add_executable(cyclonedds-reader cyclonedds_reader.c)
target_link_libraries(cyclonedds-reader PRIVATE yard_types_c CycloneDDS::ddsc)

find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)
set(generated ${CMAKE_CURRENT_BINARY_DIR}/fastdds)
add_custom_command(
  OUTPUT ${generated}/yard.cxx ${generated}/yardPubSubTypes.cxx
  COMMAND ${CMAKE_COMMAND} -E make_directory ${generated}
  COMMAND ${FASTDDSGEN} -replace -d ${generated} ${YARD_IDL}
  DEPENDS ${YARD_IDL}
  VERBATIM)
add_executable(fastdds-reader fastdds_reader.cpp ${generated}/yard.cxx ${generated}/yardPubSubTypes.cxx)
target_include_directories(fastdds-reader PRIVATE ${generated})
target_link_libraries(fastdds-reader PRIVATE fastrtps fastcdr)
