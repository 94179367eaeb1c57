# The DEM kernel library and the thin executables over it.
add_library(bpm
  src/state.cpp src/params.cpp src/laws.cpp src/model.cpp src/neighbours.cpp
  src/boundary.cpp src/stepper.cpp src/io.cpp src/lattice.cpp src/progress.cpp
  src/wave.cpp src/signal.cpp)
target_include_directories(bpm PUBLIC include)
target_link_libraries(bpm PUBLIC nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX PkgConfig::FFTW3)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
foreach(app packing dynamic-inject extract-waves)
  string(REPLACE "-" "_" src ${app})
  add_executable(${app} apps/${src}.cpp)
  target_link_libraries(${app} PRIVATE bpm CLI11::CLI11)
endforeach()

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_step bench/bench_step.cpp)
  target_link_libraries(bench_step PRIVATE bpm benchmark::benchmark)
endif()
