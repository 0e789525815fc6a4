hins_add_test(sim_config_test
  SOURCES config_document_test.cpp config_errors_test.cpp config_overrides_test.cpp
  LIBS hins_sim_config hins_test_input_error)
