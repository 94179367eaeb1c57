# The DEM kernel library and the thin executables over it. Sources are
# globbed: a new src/*.cpp joins the library, a new apps/<name>.cpp becomes
# the executable <name> (underscores become dashes).
file(GLOB bpm_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(bpm ${bpm_sources})
target_include_directories(bpm PUBLIC include)
target_link_libraries(bpm PUBLIC nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX PkgConfig::FFTW3)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/*.cpp)
foreach(src ${app_sources})
  get_filename_component(stem ${src} NAME_WE)
  string(REPLACE "_" "-" app ${stem})
  add_executable(${app} ${src})
  target_link_libraries(${app} PRIVATE bpm CLI11::CLI11)
endforeach()

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_step bench/bench_step.cpp)
  target_link_libraries(bench_step PRIVATE bpm benchmark::benchmark)
endif()
