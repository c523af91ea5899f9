# FMI 2.0 declarations (C), the slave framework and the importer.

add_library(telecosim_fmi2_headers INTERFACE)
add_library(telecosim::fmi2_headers ALIAS telecosim_fmi2_headers)
target_include_directories(telecosim_fmi2_headers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

# Framework: variable tables, modelDescription.xml writer, Slave base class.
add_library(telecosim_fmu_framework STATIC
  src/fmi2/variable.cpp
  src/fmu/model_info.cpp
  src/fmu/model_description_writer.cpp
  src/fmu/resource_uri.cpp
  src/fmu/slave.cpp)
add_library(telecosim::fmu_framework ALIAS telecosim_fmu_framework)
target_link_libraries(telecosim_fmu_framework PUBLIC telecosim::fmi2_headers PRIVATE pugixml::static)
telecosim_warnings(telecosim_fmu_framework)

# The fmi2* C API, compiled into every framework FMU.
add_library(telecosim_fmi2_abi OBJECT src/fmu/fmi2_functions.cpp)
target_link_libraries(telecosim_fmi2_abi PUBLIC telecosim::fmu_framework)
telecosim_warnings(telecosim_fmi2_abi)

add_library(telecosim_describe_main OBJECT src/fmu/describe_main.cpp)
target_link_libraries(telecosim_describe_main PUBLIC telecosim::fmu_framework)
telecosim_warnings(telecosim_describe_main)

# Importer: loads any FMI 2.0 Co-Simulation FMU.
add_library(telecosim_fmu_import STATIC
  src/fmu_import/error.cpp
  src/fmu_import/model_description.cpp
  src/fmu_import/archive.cpp
  src/fmu_import/fmu.cpp
  src/fmu_import/instance.cpp)
add_library(telecosim::fmu_import ALIAS telecosim_fmu_import)
target_link_libraries(telecosim_fmu_import
  PUBLIC telecosim::fmi2_headers telecosim::fmu_framework
  PRIVATE pugixml::static libzip::zip ${CMAKE_DL_LIBS})
telecosim_warnings(telecosim_fmu_import)

add_subdirectory(examples)
