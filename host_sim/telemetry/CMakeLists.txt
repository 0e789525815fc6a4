# host_sim/telemetry: the host side of the CAN telemetry. candump logs (reader, writer), the
# recording CAN bus the simulation sends through, the link monitor and solution assembler
# hins-tlm is made of, the DBC text generated from the firmware's catalog, and hins-tlm.
add_library(hins_sim_telemetry STATIC
  src/candump.cpp
  src/recording_can_bus.cpp
  src/telemetry_monitor.cpp
  src/solution_assembler.cpp
  src/status_screen.cpp
  src/dbc_text.cpp
  src/socketcan_reader.cpp
  src/tlm_cli.cpp)
target_include_directories(hins_sim_telemetry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hins_sim_telemetry PUBLIC hins_sim_allocation_counter hins_telemetry hins_hal hins_sim_io hins_sim_config hins_sim_command_line)

add_executable(hins-tlm src/hins_tlm_main.cpp)
target_link_libraries(hins-tlm PRIVATE hins_sim_telemetry)
