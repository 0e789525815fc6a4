find_package(ZLIB REQUIRED)  # the tests write .gz files of their own
hins_add_test(sim_io_test
  SOURCES number_text_test.cpp csv_writer_test.cpp csv_reader_test.cpp atomic_output_dir_test.cpp
          summary_json_test.cpp
  LIBS hins_sim_io hins_test_input_error ZLIB::ZLIB)
