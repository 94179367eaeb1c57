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
