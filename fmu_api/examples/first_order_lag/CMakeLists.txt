telecosim_add_fmu(NAME first_order_lag SOURCES first_order_lag.cpp)
