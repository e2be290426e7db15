# yard::view: a run's timeline from a trace or a live run, its JSON API, the HTTP server, the
# page and the terminal drawing; yard-view is its thin executable (docs/view.md).
set(view_page_files ${CMAKE_CURRENT_SOURCE_DIR}/page/index.html ${CMAKE_CURRENT_SOURCE_DIR}/page/view.js)
# A list in a custom command's arguments splits it; the script splits commas back.
string(REPLACE ";" "," view_page_arg "${view_page_files}")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/page_files.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/page_files.cpp -DFILES=${view_page_arg}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed-page.cmake
  DEPENDS ${view_page_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed-page.cmake
  COMMENT "Embedding the yard-view page")

add_library(yard_view STATIC
  src/api.cpp
  src/http_server.cpp
  src/live_feed.cpp
  src/terminal.cpp
  src/timeline.cpp
  src/trace_reader.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/page_files.cpp
)
add_library(yard::view ALIAS yard_view)
target_include_directories(yard_view PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_include_directories(yard_view PRIVATE ${CURSES_INCLUDE_DIRS})
target_link_libraries(yard_view
  PUBLIC yard::core yard::transport Boost::headers nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE yard::sim ${CURSES_LIBRARIES} yard_warnings)

add_executable(yard-view src/main.cpp)
target_link_libraries(yard-view PRIVATE yard::thread_id_cache yard::view yard::sim yard::config yard::process yard::transport CLI11::CLI11
                      spdlog::spdlog yard_warnings)
install(TARGETS yard-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
