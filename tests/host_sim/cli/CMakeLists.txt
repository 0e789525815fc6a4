# tests/host_sim/cli: the executables' command lines against the README.
hins_add_test(cli_readme_synopsis_test SOURCES readme_synopsis_test.cpp)
target_compile_definitions(cli_readme_synopsis_test PRIVATE
  HINS_SIM_EXE="$<TARGET_FILE:hins-sim>" HINS_TLM_EXE="$<TARGET_FILE:hins-tlm>")
add_dependencies(cli_readme_synopsis_test hins-sim hins-tlm)
hins_add_test(cli_progress_line_test SOURCES progress_line_test.cpp LIBS hins_sim_cli)
