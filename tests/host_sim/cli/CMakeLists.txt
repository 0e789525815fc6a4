# tests/host_sim/cli: the executables' command lines against the README.
hins_add_test(cli_readme_synopsis_test SOURCES readme_synopsis_test.cpp)
target_compile_definitions(cli_readme_synopsis_test PRIVATE
  HINS_SIM_EXE="$<TARGET_FILE:hins-sim>" HINS_TLM_EXE="$<TARGET_FILE:hins-tlm>")
add_dependencies(cli_readme_synopsis_test hins-sim hins-tlm)
hins_add_test(cli_progress_line_test SOURCES progress_line_test.cpp LIBS hins_sim_cli)
# The installed layout: hins-sim finds share/hins beside itself (DESTDIR install into the build
# tree). Host builds only: it runs the installed binary directly.
if(NOT CMAKE_CROSSCOMPILING)
  add_test(NAME InstalledHinsSim.FindsItsScenariosBesideItself
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/installed_data_dir_test.sh ${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/installed)
  set_tests_properties(InstalledHinsSim.FindsItsScenariosBesideItself PROPERTIES TIMEOUT 300)
endif()
