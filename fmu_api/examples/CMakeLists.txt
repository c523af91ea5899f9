# Example components written with the framework.
add_subdirectory(first_order_lag)
