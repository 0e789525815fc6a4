# host_sim/cli: the hins-sim executable.
add_library(hins_sim_cli STATIC src/commands.cpp src/progress_line.cpp)
target_include_directories(hins_sim_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hins_sim_cli PUBLIC hins_sim_runner hins_sim_command_line)

add_executable(hins-sim src/hins_sim_main.cpp)
target_link_libraries(hins-sim PRIVATE hins_sim_cli hins_sim_design hins_sim_turntable)

# Installed: bin/hins-sim, with the data it finds beside itself (hins/sim/data_dir.hpp).
install(TARGETS hins-sim RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/host_sim/scenarios/ DESTINATION share/hins/scenarios FILES_MATCHING PATTERN "*.toml")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/host_sim/turntable/programs/ DESTINATION share/hins/turntable-programs
        FILES_MATCHING PATTERN "*.toml")
