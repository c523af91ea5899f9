# The telehandler twin: URDF (urdfdom) -> Simbody, joint non-linearities.
find_package(Simbody CONFIG REQUIRED)
find_package(urdfdom CONFIG REQUIRED PATHS /usr/lib/x86_64-linux-gnu/urdfdom/cmake)
find_package(Eigen3 CONFIG REQUIRED)

# Debian's Simbody is built without NDEBUG and its State changes layout with
# it: every translation unit that includes Simbody headers must not define it.
# Simbody 3.7's index types compare ambiguously under C++20's rewritten
# operators, so those translation units are C++17.
function(telecosim_uses_simbody target)
  target_compile_options(${target} PRIVATE -UNDEBUG)
  set_target_properties(${target} PROPERTIES CXX_STANDARD 17)
  target_link_libraries(${target} PUBLIC SimTKsimbody SimTKmath SimTKcommon)
  target_include_directories(${target} SYSTEM PUBLIC ${Simbody_INCLUDE_DIR})
endfunction()

add_library(telecosim_plant STATIC
  src/joint_laws.cpp
  src/hydraulics.cpp
  src/robot_description.cpp
  src/multibody_model.cpp
  src/tree_dynamics.cpp
  src/twin_parameters.cpp
  src/twin.cpp)
add_library(telecosim::plant ALIAS telecosim_plant)
target_include_directories(telecosim_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(telecosim_plant SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
find_package(yaml-cpp CONFIG REQUIRED)
target_link_libraries(telecosim_plant PUBLIC Eigen3::Eigen telecosim::contract_drive PRIVATE ${urdfdom_LIBRARIES} yaml-cpp)
telecosim_uses_simbody(telecosim_plant)
# -UNDEBUG (for Simbody) would turn Eigen's run-time checks on in the hot
# path; outside Debug builds they stay off in every translation unit that
# sees the plant's Eigen types.
target_compile_definitions(telecosim_plant PUBLIC $<$<NOT:$<CONFIG:Debug>>:EIGEN_NO_DEBUG>)
telecosim_warnings(telecosim_plant)
# The twin's hot path: no errno from libm (lets sqrt inline), full optimisation.
target_compile_options(telecosim_plant PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3 -fno-math-errno>)

telecosim_add_fmu(NAME telehandler_twin SOURCES fmu/telehandler_twin.cpp
                  LINK_LIBRARIES telecosim::plant telecosim::axis_contract RESOURCES resources)
