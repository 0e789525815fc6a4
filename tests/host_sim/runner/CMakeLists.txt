find_package(ZLIB REQUIRED)  # the gzip round trip of record_replay_test
hins_add_test(sim_record_replay_test SOURCES record_replay_test.cpp LIBS hins_sim_cli ZLIB::ZLIB)
hins_add_test(sim_bad_input_test SOURCES bad_input_test.cpp LIBS hins_sim_cli hins_test_input_error)
hins_add_test(sim_scheduler_budget_test SOURCES scheduler_budget_test.cpp LIBS hins_sim_cli)
hins_add_test(sim_roll_correction_keys_test SOURCES roll_correction_keys_test.cpp LIBS hins_sim_cli hins_test_input_error)
hins_add_test(sim_alignment_survey_test SOURCES alignment_survey_test.cpp LIBS hins_sim_cli)
hins_add_test(sim_output_folder_test SOURCES output_folder_test.cpp LIBS hins_sim_cli)
target_compile_definitions(sim_output_folder_test PRIVATE HINS_SIM_EXE="$<TARGET_FILE:hins-sim>")
add_dependencies(sim_output_folder_test hins-sim)
