# Commissioning on the twin: `telecosim tune` (robust gain tuning) on the
# master's trial engine, with library optimisers (pagmo2, NLopt).
find_package(Pagmo CONFIG REQUIRED)
find_package(NLopt CONFIG REQUIRED)
find_package(yaml-cpp CONFIG REQUIRED)

add_library(telecosim_commissioning STATIC
  src/tuning_config.cpp
  src/optimiser.cpp
  src/tuning.cpp
  src/tuning_report.cpp)
add_library(telecosim::commissioning ALIAS telecosim_commissioning)
target_include_directories(telecosim_commissioning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(telecosim_commissioning PUBLIC telecosim::master yaml-cpp
                      PRIVATE Pagmo::pagmo NLopt::nlopt)
telecosim_warnings(telecosim_commissioning)
