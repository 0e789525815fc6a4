# Tests of host_sim/design (hins-sim design): the closed forms, the command line, the plots and
# the Monte-Carlo over the firmware's estimators.
hins_add_test(design_abins_bounds_test SOURCES abins_error_bounds_test.cpp LIBS hins_sim_design)
hins_add_test(design_command_test SOURCES design_command_test.cpp LIBS hins_sim_design hins_test_input_error)
hins_add_test(design_monte_carlo_test SOURCES abins_monte_carlo_test.cpp LIBS hins_sim_design)
