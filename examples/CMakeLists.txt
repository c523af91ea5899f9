# Runnable examples. Until the master (telecosim run) exists, the main job is
# a small program that drives an FMU through the importer.
add_executable(first_order_lag_step first_order_lag_step.cpp)
target_link_libraries(first_order_lag_step PRIVATE telecosim::fmu_import)
telecosim_warnings(first_order_lag_step)
add_dependencies(first_order_lag_step first_order_lag_fmu)
get_target_property(lag_fmu first_order_lag_fmu FMU_FILE)
target_compile_definitions(first_order_lag_step PRIVATE TELECOSIM_FIRST_ORDER_LAG_FMU="${lag_fmu}")
