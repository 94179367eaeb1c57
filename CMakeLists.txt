cmake_minimum_required(VERSION 3.25)
project(bpmwave VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# -O3 with native tuning: the step loop is memory-bound, so vector loads matter.
# No -ffast-math: results must be bit-reproducible and NaN checks must work.
# -fno-math-errno and -fno-trapping-math let the contact loop vectorize; they
# do not change any computed value (unlike -ffast-math, which is not used).
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -march=native -fno-math-errno -fno-trapping-math -DNDEBUG")
add_compile_options(-Wall -Wextra)

find_package(OpenMP REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
find_package(CLI11 CONFIG REQUIRED)

enable_testing()
add_subdirectory(kernels)
add_subdirectory(tests)
