add_subdirectory(fixtures/probe_fmu)
add_subdirectory(fixtures/c_oscillator)
add_subdirectory(fixtures/c_fmi3)

# telecosim_add_test(<name> SOURCES <src>... [LINK_LIBRARIES <lib>...] [FMUS <fmu-target>...])
# One GoogleTest executable; each FMU named is built first and its .fmu path
# and unpacked directory are passed as TELECOSIM_<NAME>_FMU / _DIR definitions
# (and the FMI 3.0 build's path as TELECOSIM_<NAME>_FMI3_FMU).
function(telecosim_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINK_LIBRARIES;FMUS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest_main GTest::gmock ${ARG_LINK_LIBRARIES})
  telecosim_warnings(${name})
  foreach(fmu IN LISTS ARG_FMUS)
    string(TOUPPER ${fmu} upper)
    if(TARGET ${fmu}_fmu)
      add_dependencies(${name} ${fmu}_fmu)
      get_target_property(file ${fmu}_fmu FMU_FILE)
      get_target_property(dir ${fmu}_fmu FMU_DIRECTORY)
      target_compile_definitions(${name} PRIVATE TELECOSIM_${upper}_FMU="${file}"
                                                 TELECOSIM_${upper}_DIR="${dir}")
    endif()
    if(TARGET ${fmu}_fmi3_fmu)  # an FMI 3.0 build (of the same variable table, or FMI 3.0 only)
      add_dependencies(${name} ${fmu}_fmi3_fmu)
      get_target_property(file3 ${fmu}_fmi3_fmu FMU_FILE)
      target_compile_definitions(${name} PRIVATE TELECOSIM_${upper}_FMI3_FMU="${file3}")
    endif()
  endforeach()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

telecosim_add_test(fmu_api_test
  SOURCES
    fmu_api/variable_test.cpp
    fmu_api/model_info_test.cpp
    fmu_api/resource_uri_test.cpp
    fmu_api/model_description_test.cpp
    fmu_api/state_machine_test.cpp
    fmu_api/values_test.cpp
    fmu_api/fmu_state_test.cpp
    fmu_api/first_order_lag_test.cpp
    fmu_api/importer_test.cpp
    fmu_api/isolation_test.cpp
    fmu_api/fmi3_test.cpp
  LINK_LIBRARIES telecosim::fmu_import telecosim::fmu_framework libzip::zip
  FMUS probe first_order_lag c_oscillator c_oscillator_hostile c_oscillator_abort_when_loaded)
target_compile_definitions(fmu_api_test PRIVATE
  TELECOSIM_C_OSCILLATOR_NO_DO_STEP_SO="$<TARGET_FILE:c_oscillator_no_do_step>")
add_dependencies(fmu_api_test c_oscillator_no_do_step)

telecosim_add_test(controller_test
  SOURCES
    controller/fractional_weights_test.cpp
    controller/fractional_operator_test.cpp
    controller/pid_test.cpp
    controller/fopid_p_test.cpp
    controller/closed_loop_test.cpp
    controller/joint_follower_test.cpp
    controller/trajectory_test.cpp
    controller/controller_config_test.cpp
    controller/full_command_test.cpp
    controller/flow_sharing_test.cpp
  LINK_LIBRARIES telecosim::controller)

telecosim_add_test(controller_fmu_test
  SOURCES controller/controller_fmu_test.cpp
  LINK_LIBRARIES telecosim::fmu_import telecosim::controller
  FMUS joint_controller reference)

# Its own executable: it replaces the global operator new.
telecosim_add_test(controller_allocation_test
  SOURCES controller/allocation_test.cpp
  LINK_LIBRARIES telecosim::controller)

telecosim_add_test(master_test
  SOURCES master/config_test.cpp master/execution_test.cpp master/metrics_test.cpp
    master/frequency_response_test.cpp master/comparison_test.cpp master/statistics_test.cpp
    master/trial_engine_test.cpp master/fmi3_fixtures_test.cpp
  LINK_LIBRARIES telecosim::master
  FMUS first_order_lag joint_controller reference c_oscillator probe
       bouncing_ball dahlquist van_der_pol stair feedthrough)

telecosim_add_test(tuning_test
  SOURCES commissioning/tuning_test.cpp
  LINK_LIBRARIES telecosim::commissioning
  FMUS first_order_lag joint_controller reference)

telecosim_add_test(sampling_test
  SOURCES commissioning/sampling_test.cpp
  LINK_LIBRARIES telecosim::commissioning)

telecosim_add_test(optimiser_test
  SOURCES commissioning/optimiser_test.cpp
  LINK_LIBRARIES telecosim::commissioning)

telecosim_add_test(ssp_test
  SOURCES master/ssp_test.cpp
  LINK_LIBRARIES telecosim::master
  FMUS first_order_lag joint_controller reference telehandler_twin telehandler_can)
target_compile_definitions(ssp_test PRIVATE
  TELECOSIM_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

telecosim_add_test(cli_test
  SOURCES master/cli_test.cpp
  LINK_LIBRARIES telecosim::master
  FMUS first_order_lag joint_controller reference c_oscillator_hostile c_oscillator_abort_when_loaded)
target_include_directories(cli_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/commissioning)
add_dependencies(cli_test telecosim)
target_compile_definitions(cli_test PRIVATE TELECOSIM_EXECUTABLE="$<TARGET_FILE:telecosim>")

telecosim_add_test(plant_test
  SOURCES plant/multibody_model_test.cpp plant/joint_laws_test.cpp plant/hydraulics_test.cpp
    plant/twin_test.cpp plant/twin_hydraulics_test.cpp plant/twin_payload_test.cpp
    plant/tree_dynamics_test.cpp
  LINK_LIBRARIES telecosim::plant)
telecosim_uses_simbody(plant_test)
target_compile_definitions(plant_test PRIVATE
  TELECOSIM_TELEHANDLER_URDF="${PROJECT_SOURCE_DIR}/plant/resources/telehandler.urdf"
  TELECOSIM_TELEHANDLER_PARAMETERS="${PROJECT_SOURCE_DIR}/plant/resources/telehandler.yaml")

telecosim_add_test(twin_fmu_test
  SOURCES plant/twin_fmu_test.cpp
  LINK_LIBRARIES telecosim::fmu_import
  FMUS telehandler_twin)
target_compile_definitions(twin_fmu_test PRIVATE
  TELECOSIM_TELEHANDLER_PARAMETERS="${PROJECT_SOURCE_DIR}/plant/resources/telehandler.yaml")

telecosim_add_test(experiments_test
  SOURCES experiments/experiments_test.cpp
  LINK_LIBRARIES telecosim::master yaml-cpp
  FMUS telehandler_twin joint_controller reference)
target_compile_definitions(experiments_test PRIVATE TELECOSIM_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  TELECOSIM_TELEHANDLER_PARAMETERS="${PROJECT_SOURCE_DIR}/plant/resources/telehandler.yaml")

telecosim_add_test(hardware_test
  SOURCES hardware/protocol_test.cpp hardware/can_channel_test.cpp
    hardware/canopen_encoder_test.cpp hardware/gateway_client_test.cpp
    hardware/virtual_bus_test.cpp hardware/socketcand_test.cpp hardware/ls_bus_can_test.cpp
  LINK_LIBRARIES telecosim::hardware)

telecosim_add_test(virtual_ecu_test
  SOURCES hardware/virtual_ecu_test.cpp
  LINK_LIBRARIES telecosim::virtual_ecu)
target_compile_definitions(virtual_ecu_test PRIVATE
  TELECOSIM_TELEHANDLER_URDF="${PROJECT_SOURCE_DIR}/plant/resources/telehandler.urdf"
  TELECOSIM_TELEHANDLER_PARAMETERS="${PROJECT_SOURCE_DIR}/plant/resources/telehandler.yaml")

telecosim_add_test(conformance_test
  SOURCES hardware/conformance_test.cpp
  LINK_LIBRARIES telecosim::fmu_import
  FMUS telehandler_can)

telecosim_add_test(ls_bus_fmu_test
  SOURCES hardware/ls_bus_fmu_test.cpp
  LINK_LIBRARIES telecosim::master telecosim::hardware
  FMUS telehandler_can telehandler_ecu first_order_lag)

telecosim_add_test(hil_test
  SOURCES hardware/hil_test.cpp
  LINK_LIBRARIES telecosim::master telecosim::hardware telecosim::commissioning
  FMUS telehandler_can telehandler_ecu telehandler_twin joint_controller reference
    first_order_lag)
add_dependencies(hil_test telecosim)
target_compile_definitions(hil_test PRIVATE TELECOSIM_EXECUTABLE="$<TARGET_FILE:telecosim>"
  TELECOSIM_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  TELECOSIM_TELEHANDLER_PARAMETERS="${PROJECT_SOURCE_DIR}/plant/resources/telehandler.yaml"
  TELECOSIM_SOCKETCAND_PEER="${CMAKE_CURRENT_SOURCE_DIR}/hardware/socketcand_peer.py")

telecosim_add_test(identification_test
  SOURCES commissioning/identification_test.cpp
  LINK_LIBRARIES telecosim::commissioning
  FMUS telehandler_twin joint_controller reference)
target_compile_definitions(identification_test PRIVATE TELECOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

telecosim_add_test(viewer_test
  SOURCES web/viewer_test.cpp
  LINK_LIBRARIES telecosim::view telecosim::master telecosim::plant yaml-cpp PkgConfig::HTTPLIB
  FMUS telehandler_twin joint_controller reference first_order_lag)
add_dependencies(viewer_test telecosim)
target_compile_definitions(viewer_test PRIVATE
  TELECOSIM_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  TELECOSIM_TELEHANDLER_URDF="${PROJECT_SOURCE_DIR}/plant/resources/telehandler.urdf"
  TELECOSIM_TELEHANDLER_PARAMETERS="${PROJECT_SOURCE_DIR}/plant/resources/telehandler.yaml"
  TELECOSIM_NODE="${TELECOSIM_NODE}" TELECOSIM_EXECUTABLE="$<TARGET_FILE:telecosim>"
  TELECOSIM_CHECK_PAGE="${PROJECT_SOURCE_DIR}/web/test/check_page.mjs")
