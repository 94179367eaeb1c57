find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(unit_tests ${unit_sources})
target_link_libraries(unit_tests PRIVATE bpm GTest::gtest_main)
# a few kernel tests reach the step loop's internal headers
target_include_directories(unit_tests PRIVATE ${BPM_PRIVATE_INCLUDE_DIRS})
target_compile_definitions(unit_tests PRIVATE
  BPM_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  BPM_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The readers' fuzz harness, 500 inputs without sanitizers as a smoke test;
# tests/fuzz/run_fuzz.sh builds it with ASan and UBSan and runs 10,000.
add_executable(fuzz_readers ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_readers.cpp)
target_link_libraries(fuzz_readers PRIVATE bpm)
add_test(NAME fuzz_readers_smoke COMMAND fuzz_readers 500 7)

# No allocation in the step loop: its own executable, because it replaces
# the global operator new to count the calls.
add_executable(alloc_tests ${CMAKE_CURRENT_SOURCE_DIR}/alloc/test_step_allocations.cpp)
target_link_libraries(alloc_tests PRIVATE bpm GTest::gtest_main)
gtest_discover_tests(alloc_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
