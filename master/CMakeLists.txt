# The co-simulation master: library (config, system, stepping, recording,
# metrics) and the `telecosim` CLI.
find_package(CLI11 CONFIG REQUIRED)
find_package(yaml-cpp CONFIG REQUIRED)
find_package(Boost 1.74 REQUIRED)  # Boost.Math: Student t and normal quantiles
# Open MPI spreads trials over the ranks of `mpirun`; without it the master
# runs trials on threads of one process.
find_package(MPI COMPONENTS C)
option(TELECOSIM_WITH_MPI "spread trials over MPI ranks" ${MPI_C_FOUND})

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
  src/single_fmu.cpp
  src/statistics.cpp
  src/cluster.cpp
  src/trial_engine.cpp
  src/ssp_xml.cpp
  src/ssp_read.cpp
  src/ssp_write.cpp)
add_library(telecosim::master ALIAS telecosim_master)
target_include_directories(telecosim_master PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(telecosim_master PUBLIC telecosim::fmu_import PRIVATE yaml-cpp Boost::headers
                                                                         pugixml::static)
if(TELECOSIM_WITH_MPI)
  target_link_libraries(telecosim_master PRIVATE MPI::MPI_C)
  # The C API only: Open MPI's C++ bindings would need libmpi_cxx.
  set_property(SOURCE src/cluster.cpp APPEND PROPERTY COMPILE_DEFINITIONS TELECOSIM_WITH_MPI
                                                      OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
endif()
telecosim_warnings(telecosim_master)

add_executable(telecosim cli/main.cpp cli/tune_command.cpp cli/identify_command.cpp)
target_link_libraries(telecosim PRIVATE telecosim::master telecosim::commissioning
                                        telecosim::virtual_ecu CLI11::CLI11)
target_compile_definitions(telecosim
                           PRIVATE TELECOSIM_PLANT_RESOURCES="${PROJECT_SOURCE_DIR}/plant/resources"
                                   TELECOSIM_FMU_DIR="${TELECOSIM_FMU_DIR}")
telecosim_warnings(telecosim)
