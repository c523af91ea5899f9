cmake_minimum_required(VERSION 3.25)
project(telecosim VERSION 0.1.0 DESCRIPTION "Co-simulation toolkit for commissioning heavy construction robots"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
# FMU binaries export only their fmi2 symbols: everything else is hidden.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TELECOSIM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(TELECOSIM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(TELECOSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TELECOSIM_FUZZ "Build the libFuzzer targets in fuzz/ (clang; implies TELECOSIM_SANITIZE)" OFF)
if(TELECOSIM_FUZZ)
  set(TELECOSIM_SANITIZE ON)
  # Coverage for libFuzzer in every library the targets link.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(TELECOSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Under ASan, Eigen switches to its hand-made aligned allocator, while the
  # libraries built without sanitizers (pagmo's CMA-ES, Ceres) allocate and
  # free Eigen objects with plain malloc. Eigen's inline allocation functions
  # are one definition for the whole program, so every translation unit must
  # agree: plain malloc, which glibc (and ASan) align to 16 bytes on x86-64,
  # what Eigen needs.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(TelecosimWarnings)
include(TelecosimFmu)

# Third-party packages come from Debian (scripts/install-deps.sh); imported
# targets are SYSTEM includes, so -Werror applies to our code only.
find_package(pugixml CONFIG REQUIRED)
find_package(libzip CONFIG REQUIRED)

enable_testing()

add_subdirectory(fmu_api)
add_subdirectory(controller)
add_subdirectory(contract)
add_subdirectory(hardware)
add_subdirectory(plant)
add_subdirectory(master)
add_subdirectory(commissioning)
add_subdirectory(web)
add_subdirectory(examples)

if(TELECOSIM_BUILD_TESTS)
  find_package(GTest CONFIG REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(TELECOSIM_FUZZ)
  add_subdirectory(fuzz)
endif()

if(TELECOSIM_BUILD_BENCHMARKS)
  find_package(benchmark CONFIG REQUIRED)
  add_subdirectory(bench)
endif()
