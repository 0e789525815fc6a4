# tests/support: helpers shared by the test suites.

# hins_test_allocation_counter: ScopedNoAlloc (scoped_no_alloc.hpp) over host_sim's allocation
# counter, the one way the project counts heap allocations.
add_library(hins_test_allocation_counter INTERFACE)
target_include_directories(hins_test_allocation_counter INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hins_test_allocation_counter INTERFACE hins_sim_allocation_counter GTest::gtest Eigen3::Eigen)

# hins_test_launcher: LauncherSampleSource and launcher_config (launcher_sample_source.hpp), the
# firmware app on a level launcher for the app's and the commands' tests.
add_library(hins_test_launcher INTERFACE)
target_include_directories(hins_test_launcher INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hins_test_launcher INTERFACE hins_app)

# hins_core_options brings EIGEN_RUNTIME_NO_MALLOC in Debug, so ScopedNoAlloc's Eigen guard is
# exercised in the sanitizer build.
hins_add_test(support_allocation_counter_test
  SOURCES allocation_counter_test.cpp
  LIBS hins_test_allocation_counter hins_core_options)

# hins_test_scratch: scratch_dir (scratch_dir.hpp), the one place a test writes files: a folder
# per test process, so tests that ctest runs side by side never share one. Every hins_add_test
# links it.
add_library(hins_test_scratch INTERFACE)
target_include_directories(hins_test_scratch INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hins_test_scratch INTERFACE GTest::gtest)

# hins_test_input_error: input_error (input_error_message.hpp), the one way a test reads the
# message of a refused input.
add_library(hins_test_input_error INTERFACE)
target_include_directories(hins_test_input_error INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hins_test_input_error INTERFACE hins_sim_config)
