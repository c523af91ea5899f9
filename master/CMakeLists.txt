# The co-simulation master: library (config, system, stepping, recording,
# metrics) and the `telecosim` CLI.
find_package(CLI11 CONFIG REQUIRED)
find_package(yaml-cpp CONFIG REQUIRED)

add_library(telecosim_master STATIC
  src/config.cpp
  src/names.cpp
  src/system.cpp
  src/event_schedule.cpp
  src/csv_recorder.cpp
  src/csv_table.cpp
  src/execution.cpp
  src/metrics.cpp
  src/frequency_response.cpp
  src/comparison.cpp
  src/single_fmu.cpp)
add_library(telecosim::master ALIAS telecosim_master)
target_include_directories(telecosim_master PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(telecosim_master PUBLIC telecosim::fmu_import PRIVATE yaml-cpp)
telecosim_warnings(telecosim_master)

add_executable(telecosim cli/main.cpp)
target_link_libraries(telecosim PRIVATE telecosim::master telecosim::virtual_ecu CLI11::CLI11)
target_compile_definitions(telecosim
                           PRIVATE TELECOSIM_PLANT_RESOURCES="${PROJECT_SOURCE_DIR}/plant/resources")
telecosim_warnings(telecosim)
