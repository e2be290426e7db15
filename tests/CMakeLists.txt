find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(yard_test_support STATIC
  support/rogue.cpp
  support/trace_checker.cpp
)
target_include_directories(yard_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(yard_test_support PUBLIC nlohmann_json::nlohmann_json yard::config yard::transport PRIVATE yard_warnings)

# Catch2's implementation for every test executable; each brings its own main.
add_library(yard_catch STATIC support/catch_session.cpp)
target_include_directories(yard_catch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(yard_catch PUBLIC Catch2::Catch2 PRIVATE yard_warnings)

add_executable(yard_tests
  main.cpp
  config/test_policy_file.cpp
  config/test_yard_file.cpp
  config/test_yard_generator.cpp
  core/test_adaptive.cpp
  core/test_adaptive_plan.cpp
  core/test_bay_schedule.cpp
  core/test_assignment.cpp
  core/test_isolated.cpp
  core/test_motion.cpp
  core/test_orchestrated.cpp
  core/test_priority.cpp
  core/test_snapshot.cpp
  core/test_space_time_astar.cpp
  core/test_station_rules.cpp
  core/test_yard.cpp
  planner/test_plan.cpp
  planner/test_size.cpp
  sim/test_determinism.cpp
  sim/test_experiment.cpp
  sim/test_faults.cpp
  sim/test_invariants.cpp
  sim/test_outcomes.cpp
  sim/test_stale_peers.cpp
  sim/test_stale_stations.cpp
  sim/test_validation.cpp
  thread_id/test_thread_id_cache.cpp
  transport/test_lockstep.cpp
  transport/test_security.cpp
  view/test_live_feed.cpp
  view/test_timeline.cpp
)
target_link_libraries(yard_tests PRIVATE yard::thread_id_cache yard::core yard::config yard::planner yard::sim yard::agent yard::station yard::view yard_test_support yard_catch yard_warnings)
target_compile_definitions(yard_tests PRIVATE YARD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Labels (docs/testing.md): "unit" and "quick" make deploy/test.sh --quick; "slow" cases stay out of the
# sanitizer build; "full" cases run only with deploy/test.sh --full.
catch_discover_tests(yard_tests TEST_SPEC "~[slow]~[full]" TEST_PREFIX "unit: " PROPERTIES LABELS unit)
catch_discover_tests(yard_tests TEST_SPEC "[slow]~[full]" TEST_PREFIX "slow: " PROPERTIES LABELS slow)
catch_discover_tests(yard_tests TEST_SPEC "[full]" TEST_PREFIX "full: " PROPERTIES LABELS full)

if(YARD_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

add_executable(trace-check support/trace_check_main.cpp)
target_link_libraries(trace-check PRIVATE yard_test_support yard_warnings)

add_executable(yard-rogue support/rogue_main.cpp)
target_link_libraries(yard-rogue PRIVATE yard_test_support yard::process yard::config yard_warnings)

# Transport conformance: built once, registered once per backend, each run inside a private
# network namespace with its own DDS domain id.
add_executable(transport_conformance
  transport/main.cpp
  transport/conformance.cpp
  transport/test_conformance.cpp
  transport/test_waiting.cpp
)
target_link_libraries(transport_conformance PRIVATE yard::transports yard::transport yard_catch yard_warnings)
set(conformance_backends inproc)
if(YARD_WITH_CYCLONEDDS)
  list(APPEND conformance_backends cyclonedds)
endif()
if(YARD_WITH_FASTDDS)
  list(APPEND conformance_backends fastdds)
endif()
set(profiles
  "YARD_DDS_PROFILE_cyclonedds=${PROJECT_SOURCE_DIR}/deploy/dds/cyclonedds-loopback.xml"
  "YARD_DDS_PROFILE_fastdds=${PROJECT_SOURCE_DIR}/deploy/dds/fastdds-loopback.xml")
# Debian's libfastrtps 2.9 frees a statistics reader with the wrong sized delete; that one
# ASan check is off in processes that create Fast DDS entities, nothing else is.
# intercept_tls_get_addr=0: see deploy/test.sh (the vendors' modules are dlopen'ed, so their
# thread-locals are dynamic TLS, which GCC 12's leak checker can misread and crash on).
set(vendor_asan "")
if(YARD_SANITIZE)
  set(vendor_asan "ASAN_OPTIONS=new_delete_type_mismatch=0:detect_leaks=1:abort_on_error=1:intercept_tls_get_addr=0")
endif()
set(domain 11)
foreach(backend IN LISTS conformance_backends)
  add_test(NAME "transport: ${backend}"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/transport/netns-run.sh $<TARGET_FILE:transport_conformance> "~[mixed]")
  set_tests_properties("transport: ${backend}" PROPERTIES
    ENVIRONMENT "YARD_TRANSPORT=${backend};YARD_DDS_DOMAIN=${domain};${profiles};${vendor_asan}" TIMEOUT 300 LABELS transport)
  math(EXPR domain "${domain} + 1")
endforeach()
set_tests_properties("transport: inproc" PROPERTIES LABELS "transport;quick")

# Malformed bytes from a participant written with Fast DDS's own API, read by each DDS backend.
if(YARD_WITH_FASTDDS)
  add_executable(transport_malformed main.cpp transport/test_malformed.cpp transport/conformance.cpp)
  # The generated Fast DDS types and the backend's conversions, to make well-formed bytes.
  target_include_directories(transport_malformed PRIVATE ${PROJECT_SOURCE_DIR}/common/transport/fastdds/src)
  target_include_directories(transport_malformed SYSTEM PRIVATE ${PROJECT_BINARY_DIR}/common/transport/fastdds/generated)
  target_link_libraries(transport_malformed PRIVATE yard::transports yard_transport_fastdds fastrtps fastcdr
                                                    yard_catch yard_warnings)
  foreach(backend IN LISTS conformance_backends)
    if(NOT backend STREQUAL "inproc")
      add_test(NAME "transport: ${backend} drops malformed samples"
               COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/transport/netns-run.sh $<TARGET_FILE:transport_malformed>)
      set_tests_properties("transport: ${backend} drops malformed samples" PROPERTIES
        ENVIRONMENT "YARD_TRANSPORT=${backend};YARD_DDS_DOMAIN=${domain};${profiles};${vendor_asan}" TIMEOUT 120
        LABELS transport)
      math(EXPR domain "${domain} + 1")
    endif()
  endforeach()
endif()

# The Fast DDS backend's end of a process whose teardown would never return (teardown.hpp).
if(YARD_WITH_FASTDDS)
  add_executable(transport_fastdds_teardown main.cpp transport/test_teardown.cpp)
  target_include_directories(transport_fastdds_teardown PRIVATE ${PROJECT_SOURCE_DIR}/common/transport/fastdds/src)
  target_link_libraries(transport_fastdds_teardown PRIVATE yard_transport_fastdds fastrtps yard_catch yard_warnings)
  add_test(NAME "transport: fastdds teardown skipped at exit" COMMAND transport_fastdds_teardown)
  set_tests_properties("transport: fastdds teardown skipped at exit" PROPERTIES TIMEOUT 60 LABELS "transport;unit")
endif()

# DDS backends load as modules only when chosen (yard/transport/plugin.hpp). The foreign
# folder holds a module of "another build" named like Cyclone DDS's and a file that is no
# library named like Fast DDS's.
set(foreign_plugins ${CMAKE_CURRENT_BINARY_DIR}/foreign-plugins)
add_library(yard_foreign_transport_plugin MODULE support/foreign_plugin.cpp)
target_link_libraries(yard_foreign_transport_plugin PRIVATE yard::transport yard_warnings)
target_compile_definitions(yard_foreign_transport_plugin PRIVATE YARD_PLUGIN_BUILD_ID="another-build")
target_link_options(yard_foreign_transport_plugin PRIVATE -Wl,--exclude-libs,ALL)
set_target_properties(yard_foreign_transport_plugin PROPERTIES PREFIX "" OUTPUT_NAME yardmesh-transport-cyclonedds
  LIBRARY_OUTPUT_DIRECTORY ${foreign_plugins} CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
file(WRITE ${foreign_plugins}/yardmesh-transport-fastdds.so "not a shared library\n")
add_executable(transport_plugins main.cpp transport/test_plugins.cpp)
target_link_libraries(transport_plugins PRIVATE yard::transports yard_catch yard_warnings)
add_dependencies(transport_plugins yard_foreign_transport_plugin)
# Every DDS backend built (the conformance list without inproc), and the foreign folder.
set(plugin_cases ${conformance_backends})
list(REMOVE_ITEM plugin_cases inproc)
list(APPEND plugin_cases foreign)
foreach(case IN LISTS plugin_cases)
  add_test(NAME "transport: plugins, ${case}"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/transport/netns-run.sh $<TARGET_FILE:transport_plugins> "[${case}]")
  set_tests_properties("transport: plugins, ${case}" PROPERTIES
    ENVIRONMENT "YARD_DDS_DOMAIN=${domain};YARD_FOREIGN_PLUGIN_DIR=${foreign_plugins};${profiles};${vendor_asan}"
    TIMEOUT 120 LABELS transport)
  math(EXPR domain "${domain} + 1")
endforeach()

# A whole run over each DDS backend gives the in-process trace, byte for byte.
foreach(backend IN ITEMS cyclonedds fastdds)
  if((backend STREQUAL "cyclonedds" AND YARD_WITH_CYCLONEDDS) OR (backend STREQUAL "fastdds" AND YARD_WITH_FASTDDS))
    foreach(policy IN ITEMS isolated orchestrated adaptive)
      add_test(NAME "transport: ${backend} run equals in-process run, small ${policy}"
               COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/transport/netns-run.sh ${CMAKE_CURRENT_SOURCE_DIR}/transport/equivalence.sh
                       $<TARGET_FILE:yardsim> ${backend} ${PROJECT_SOURCE_DIR}/deploy/dds/${backend}-loopback.xml
                       small 60 ${policy} 7)
      # The adaptive run stays out of the sanitizer build ("slow"): the other two already take
      # every backend call under it, and the policy's own tests run there.
      set(equivalence_labels transport)
      if(policy STREQUAL "adaptive")
        set(equivalence_labels "transport;slow")
      endif()
      set_tests_properties("transport: ${backend} run equals in-process run, small ${policy}" PROPERTIES
        ENVIRONMENT "YARD_DDS_DOMAIN=${domain};${vendor_asan}" TIMEOUT 600 LABELS "${equivalence_labels}")
      math(EXPR domain "${domain} + 1")
    endforeach()
  endif()
endforeach()
if(YARD_WITH_CYCLONEDDS)
  set_tests_properties("transport: cyclonedds run equals in-process run, small orchestrated" PROPERTIES
    LABELS "transport;quick")
endif()
if(YARD_WITH_CYCLONEDDS AND YARD_WITH_FASTDDS)
  add_test(NAME "transport: mixed cyclonedds and fastdds"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/transport/netns-run.sh $<TARGET_FILE:transport_conformance> "[mixed]")
  set_tests_properties("transport: mixed cyclonedds and fastdds" PROPERTIES
    ENVIRONMENT "YARD_DDS_DOMAIN=${domain};${profiles};${vendor_asan}" TIMEOUT 300 LABELS transport)
endif()

# Separate processes through deploy/run-local.sh, each case in its own network namespace.
if(YARD_WITH_CYCLONEDDS AND YARD_WITH_FASTDDS)
  foreach(process_case IN ITEMS equal-cyclonedds equal-fastdds equal-mixed equal-paper lossy-cyclonedds killed mismatch rogue-mixed stalled-cyclonedds stalled-fastdds paced-late restarted restarted-two stations-restarted)
    add_test(NAME "processes: ${process_case}"
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/transport/netns-run.sh ${CMAKE_CURRENT_SOURCE_DIR}/transport/processes.sh
                     ${process_case} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
    set_tests_properties("processes: ${process_case}" PROPERTIES ENVIRONMENT "${vendor_asan}" TIMEOUT 600 LABELS "transport;processes")
  endforeach()
  # Paced at 500x, a tick is 4.5 ms of wall time: beside another run of processes on 2 cores,
  # every host turned late, not only the slowed one, and that run ended in gridlock (it
  # completes alone). So it runs alone, and over Cyclone DDS only: over mixed vendors it
  # gridlocked in CI even alone (tests/transport/processes.sh).
  set_tests_properties("processes: paced-late" PROPERTIES RUN_SERIAL TRUE)
  # Two hosts killed at once repeats what one killed host proves, with twice the processes:
  # in the full set, to keep CI short.
  set_tests_properties("processes: restarted-two" PROPERTIES LABELS "transport;processes;full")
  # One participant per vehicle: a test of the deployment, with as many processes as vehicles,
  # in the full set (about 30 s on 2 cores).
  add_test(NAME "processes: per-vehicle"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/transport/netns-run.sh ${CMAKE_CURRENT_SOURCE_DIR}/transport/processes.sh
                   per-vehicle ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties("processes: per-vehicle" PROPERTIES ENVIRONMENT "${vendor_asan}" TIMEOUT 600 LABELS "transport;processes")
  # Fast DDS repairs a lost datagram only after a heartbeat, so it takes minutes where Cyclone
  # takes seconds (deploy/dds/fastdds-lossy.xml): in the full set.
  add_test(NAME "processes: lossy-fastdds"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/transport/netns-run.sh ${CMAKE_CURRENT_SOURCE_DIR}/transport/processes.sh
                   lossy-fastdds ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties("processes: lossy-fastdds" PROPERTIES TIMEOUT 1200 COST 300 LABELS "transport;processes;full")
  # One test per vendor and preset, so that ctest spreads them over its slots, each with one
  # policy (processes.sh picks it so that every vendor and every preset runs both); the cost
  # makes a fresh build directory (no timings yet) start these long ones first. The CI set
  # keeps the large yard over Cyclone DDS; equal-fastdds and equal-mixed are its cells of the
  # other vendors (the small yard, both policies); the rest is in the full set.
  set(matrix_ci_cells "cyclonedds, large")
  foreach(vendor IN ITEMS cyclonedds fastdds mixed)
    foreach(yard IN ITEMS small medium large)
      set(matrix_set full)
      if("${vendor}, ${yard}" IN_LIST matrix_ci_cells)
        set(matrix_set slow)
      endif()
      add_test(NAME "processes: equivalence matrix over ${vendor}, ${yard}"
               COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/transport/netns-run.sh ${CMAKE_CURRENT_SOURCE_DIR}/transport/processes.sh
                       matrix-${vendor}-${yard} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
      set_tests_properties("processes: equivalence matrix over ${vendor}, ${yard}" PROPERTIES
        TIMEOUT 1200 COST 300 LABELS "transport;processes;${matrix_set}")
    endforeach()
  endforeach()
endif()

# DDS Security (deploy/security/make-pki.sh): secured runs of processes per vendor, intruders,
# a mixed secured yard refused, and secured under 10 % UDP loss (tests/transport/secure.sh).
if(YARD_WITH_CYCLONEDDS AND YARD_WITH_FASTDDS)
  foreach(secure_case IN ITEMS equal-cyclonedds equal-fastdds intruders-cyclonedds intruders-fastdds mixed lossy-cyclonedds
                               rejoin-fastdds world-rejoin-fastdds)
    add_test(NAME "secure: ${secure_case}"
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/transport/netns-run.sh ${CMAKE_CURRENT_SOURCE_DIR}/transport/secure.sh
                     ${secure_case} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
    set_tests_properties("secure: ${secure_case}" PROPERTIES ENVIRONMENT "${vendor_asan}" TIMEOUT 600
      LABELS "transport;processes;secure")
  endforeach()
  # Four secured yards and their intruders on 2 cores at once; in the full set to keep CI short
  # (secure: equal-fastdds and rejoin-fastdds start secured Fast DDS yards in CI).
  set_tests_properties("secure: intruders-fastdds" PROPERTIES LABELS "transport;processes;secure;full")
endif()

# A reader built from idl/yard.idl alone with each vendor's own generator decodes a live run.
if(YARD_WITH_CYCLONEDDS AND YARD_WITH_FASTDDS)
  add_test(NAME "processes: readers from outside the project decode a live run"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/transport/netns-run.sh ${CMAKE_CURRENT_SOURCE_DIR}/transport/outside-reader.sh
                   ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties("processes: readers from outside the project decode a live run" PROPERTIES
    TIMEOUT 600 LABELS "transport;processes")
endif()

# Across machines: four hosts made of network namespaces joined by veth, per vendor and profile.
# Each test makes namespaces of its own, so they run beside other tests; one at a time among
# themselves, since each starts five DDS processes.
foreach(vendor IN ITEMS cyclonedds fastdds)
  if((vendor STREQUAL "cyclonedds" AND YARD_WITH_CYCLONEDDS) OR (vendor STREQUAL "fastdds" AND YARD_WITH_FASTDDS))
    foreach(kind IN ITEMS lan unicast)
      add_test(NAME "hosts: ${vendor} ${kind} profile across namespace hosts"
               COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/transport/hosts.sh ${vendor} ${kind} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
      # Each vendor's LAN profile and Cyclone DDS's unicast one in CI; Fast DDS unicast (a
      # minute, run one at a time with the others) in the full set.
      set(hosts_labels "transport;hosts")
      if(vendor STREQUAL "fastdds" AND kind STREQUAL "unicast")
        set(hosts_labels "transport;hosts;full")
      endif()
      set_tests_properties("hosts: ${vendor} ${kind} profile across namespace hosts" PROPERTIES
        ENVIRONMENT "${vendor_asan}" TIMEOUT 600 LABELS "${hosts_labels}" RESOURCE_LOCK namespace_hosts)
    endforeach()
  endif()
endforeach()

# The embedding example builds against the installed package and drives vehicle 0 of a run.
if(YARD_WITH_CYCLONEDDS)
  add_test(NAME "embed: example built against the installed package drives a vehicle"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/transport/netns-run.sh ${CMAKE_CURRENT_SOURCE_DIR}/transport/embed.sh
                   ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties("embed: example built against the installed package drives a vehicle" PROPERTIES
    TIMEOUT 600 LABELS "transport;processes")
endif()

# yard-view (view/, tests/view/view.sh): replays and live runs held to the run's trace, the page
# drawn by headless Chromium, bad input refused. Each case in its own network namespace, so
# that its ports and DDS domain meet nobody else's. The live cases run processes.
set(view_cases replay errors)
if(YARD_WITH_CYCLONEDDS)
  list(APPEND view_cases live-cyclonedds live-failure live-secure)
endif()
if(YARD_WITH_FASTDDS)
  list(APPEND view_cases live-fastdds)
endif()
foreach(view_case IN LISTS view_cases)
  add_test(NAME "view: ${view_case}"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/transport/netns-run.sh ${CMAKE_CURRENT_SOURCE_DIR}/view/view.sh
                   ${view_case} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set(view_labels view)
  if(view_case MATCHES "^live-")
    set(view_labels "view;processes")
  endif()
  # A run of processes over Fast DDS takes about four times as long: in the full set.
  if(view_case STREQUAL "live-fastdds")
    set(view_labels "view;processes;full")
  endif()
  set_tests_properties("view: ${view_case}" PROPERTIES
    ENVIRONMENT "YARD_DDS_DOMAIN=${domain};${vendor_asan}" TIMEOUT 600 LABELS "${view_labels}")
  math(EXPR domain "${domain} + 1")
endforeach()

# A sharded sweep (deploy/sweep.sh, GNU parallel) with a shard killed and resumed merges into
# exactly the unsharded grid's files.
add_test(NAME "sweep: sharded, a shard killed and resumed, merged equals the whole grid"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sim/sweep.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties("sweep: sharded, a shard killed and resumed, merged equals the whole grid" PROPERTIES
  TIMEOUT 600 LABELS "sweep;processes")

# The bound on the fastest drain (tests/bench/drain_bound.py) over real runs, and a trace that
# beats it refused.
add_test(NAME "drain bound: above real runs, a doctored trace refused"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sim/drain-bound.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties("drain bound: above real runs, a doctored trace refused" PROPERTIES TIMEOUT 120 LABELS "quick")

# The capacity planner from the command line, and its forecast against simulated runs.
add_test(NAME "plan: forecasts, refusals and a cell against simulation"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sim/plan.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties("plan: forecasts, refusals and a cell against simulation" PROPERTIES TIMEOUT 300 LABELS "plan;slow")
