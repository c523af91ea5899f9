# The CAN hardware component: transport seam, J1939 and CANopen codecs, the
# host's protocol stack, the virtual bus and socketcand.
add_library(telecosim_hardware STATIC
  src/crc8.cpp
  src/j1939_id.cpp
  src/telehandler_protocol.cpp
  src/can_channel.cpp
  src/canopen_encoder.cpp
  src/machine_fault.cpp
  src/gateway_client.cpp
  src/telehandler_host.cpp
  src/virtual_bus.cpp
  src/socketcand.cpp
  src/socketcand_channel.cpp
  src/ls_bus_can.cpp)
add_library(telecosim::hardware ALIAS telecosim_hardware)
target_include_directories(telecosim_hardware PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(telecosim_hardware PUBLIC telecosim::contract_drive)
telecosim_warnings(telecosim_hardware)

# The virtual telehandler ECU: the twin behind the protocol.
add_library(telecosim_virtual_ecu STATIC src/virtual_ecu.cpp)
add_library(telecosim::virtual_ecu ALIAS telecosim_virtual_ecu)
target_link_libraries(telecosim_virtual_ecu PUBLIC telecosim::hardware telecosim::plant)
telecosim_warnings(telecosim_virtual_ecu)

telecosim_add_fmu(NAME telehandler_can SOURCES fmu/telehandler_can.cpp
                  LINK_LIBRARIES telecosim::hardware telecosim::axis_contract LS_BUS)

# The virtual ECU as an FMU on an FMI-LS-BUS terminal (FMI 3.0 only: Binary
# and clocks), the twin's model files as its resources.
telecosim_add_fmu(NAME telehandler_ecu SOURCES fmu/telehandler_ecu.cpp
                  LINK_LIBRARIES telecosim::virtual_ecu telecosim::axis_contract
                  RESOURCES ${PROJECT_SOURCE_DIR}/plant/resources FMI3_ONLY LS_BUS)
