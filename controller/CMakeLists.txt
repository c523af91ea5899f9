# Controller cores (no FMI inside) and their FMUs.
find_package(Eigen3 CONFIG REQUIRED)
find_package(yaml-cpp CONFIG REQUIRED)

add_library(telecosim_controller STATIC
  src/fractional_weights.cpp
  src/convolution_operator.cpp
  src/oustaloup_filter.cpp
  src/fractional_operator.cpp
  src/loop_settings.cpp
  src/pid.cpp
  src/full_command.cpp
  src/fopid_p.cpp
  src/trajectory.cpp
  src/reference_signal.cpp
  src/flow_sharing.cpp
  src/joint_follower.cpp
  src/controller_config.cpp)
add_library(telecosim::controller ALIAS telecosim_controller)
target_include_directories(telecosim_controller PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(telecosim_controller PUBLIC Eigen3::Eigen PRIVATE yaml-cpp)
telecosim_warnings(telecosim_controller)

# The FMUs: thin adapters over the cores.
telecosim_add_fmu(NAME joint_controller SOURCES fmu/joint_controller.cpp
                  LINK_LIBRARIES telecosim::controller)
telecosim_add_fmu(NAME reference SOURCES fmu/reference.cpp LINK_LIBRARIES telecosim::controller)
