# The machine's interface contract (DESIGN.md section 4), below both the twin
# (plant/) and the CAN component (hardware/) so that neither reaches into the
# other: the axis table both FMUs expose and the drive vector's quantisation.

# The drive vector (header only, C++17-compatible: the twin's Simbody
# translation units include it).
add_library(telecosim_contract_drive INTERFACE)
add_library(telecosim::contract_drive ALIAS telecosim_contract_drive)
target_include_directories(telecosim_contract_drive INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

# The axis contract: the one variable table of telehandler_twin.fmu and
# telehandler_can.fmu.
add_library(telecosim_axis_contract STATIC src/axis_contract.cpp)
add_library(telecosim::axis_contract ALIAS telecosim_axis_contract)
target_include_directories(telecosim_axis_contract PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(telecosim_axis_contract PUBLIC telecosim::fmu_framework)
set_target_properties(telecosim_axis_contract PROPERTIES POSITION_INDEPENDENT_CODE ON)
telecosim_warnings(telecosim_axis_contract)
