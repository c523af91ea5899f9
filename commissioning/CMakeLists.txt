# Commissioning on the twin: `telecosim tune` (robust gain tuning) and
# `telecosim identify` (the twin's parameters from machine logs) on the
# master's trial engine, with library optimisers (pagmo2, NLopt, Ceres).
find_package(Pagmo CONFIG REQUIRED)
find_package(NLopt CONFIG REQUIRED)
find_package(yaml-cpp CONFIG REQUIRED)
find_package(Ceres CONFIG REQUIRED)

add_library(telecosim_commissioning STATIC
  src/tuning_config.cpp
  src/optimiser.cpp
  src/sampling.cpp
  src/tuning.cpp
  src/tuning_report.cpp
  src/machine_log.cpp
  src/twin_parameter_file.cpp
  src/identification.cpp
  src/identification_report.cpp)
add_library(telecosim::commissioning ALIAS telecosim_commissioning)
target_include_directories(telecosim_commissioning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(telecosim_commissioning PUBLIC telecosim::master telecosim::controller yaml-cpp
                      PRIVATE Pagmo::pagmo NLopt::nlopt Ceres::ceres telecosim::plant
                              telecosim::axis_contract)
telecosim_warnings(telecosim_commissioning)
