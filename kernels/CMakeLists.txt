# The DEM kernel library and the thin executables over it. Sources are
# globbed: a new src/<layer>/*.cpp joins the library, a new apps/<name>.cpp
# becomes the executable <name> (underscores become dashes). The layers:
#   core       state, laws, neighbours, stepper, boundaries, io, parameters
#   sweep      the step's fast paths (band layout, eight-lane groups)
#   build      lattices, genesis, the joint cut and its profiles
#   scenarios  wave tests, compression, uniaxial test, relaxation
#   analysis   signals, wave extraction, the DDT fit
# The public headers follow the same layers, include/bpm/<layer>/<name>.hpp
# (the sweep has none: it is internal), and the contact laws are one header
# each in include/bpm/laws/. A layer's internal headers (src/<layer>/*.hpp)
# are found by name from every layer.
set(BPM_LAYERS core sweep build scenarios analysis)
set(bpm_sources "")
set(BPM_PRIVATE_INCLUDE_DIRS "")
foreach(layer ${BPM_LAYERS})
  file(GLOB layer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${layer}/*.cpp)
  list(APPEND bpm_sources ${layer_sources})
  list(APPEND BPM_PRIVATE_INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/src/${layer})
endforeach()
# a source left at the top of src/ (not in a layer) still builds
file(GLOB loose_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(APPEND bpm_sources ${loose_sources})
list(APPEND BPM_PRIVATE_INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/src)
set(BPM_PRIVATE_INCLUDE_DIRS ${BPM_PRIVATE_INCLUDE_DIRS} PARENT_SCOPE)
add_library(bpm ${bpm_sources})
# A unity build: the sources are compiled in batches of up to 12 files, so the
# template code they share (nlohmann-json, Eigen, the laws' variant) is
# generated once per batch instead of once per file; the library's build
# takes about half the CPU time. Batching lets the compiler inline across
# files, and a multiply-add fused across two files rounds differently: the
# analysis layer's results changed in their last bits, so its files stay
# units of their own, and every output keeps its bits (docs/build.md).
set_target_properties(bpm PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 12)
file(GLOB analysis_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/analysis/*.cpp)
set_source_files_properties(${analysis_sources} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# CLI11 is most of this file's compile time: on its own it builds beside a batch
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/core/command_line.cpp
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(bpm PUBLIC include PRIVATE ${BPM_PRIVATE_INCLUDE_DIRS})
target_link_libraries(bpm PUBLIC nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX PkgConfig::FFTW3
                      PRIVATE CLI11::CLI11)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/*.cpp)
foreach(src ${app_sources})
  get_filename_component(stem ${src} NAME_WE)
  string(REPLACE "_" "-" app ${stem})
  add_executable(${app} ${src})
  target_link_libraries(${app} PRIVATE bpm)
endforeach()

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_step bench/bench_step.cpp)
  target_link_libraries(bench_step PRIVATE bpm benchmark::benchmark)
endif()
