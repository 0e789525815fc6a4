# Tests of firmware/nav.
find_package(ZLIB REQUIRED)

hins_add_test(nav_reference_flight_test SOURCES reference_flight_test.cpp LIBS hins_nav ZLIB::ZLIB)
hins_add_test(nav_attitude_test SOURCES attitude_test.cpp LIBS hins_nav)
hins_add_test(nav_earth_model_test SOURCES earth_model_test.cpp LIBS hins_nav)
hins_add_test(nav_increment_compensation_test SOURCES increment_compensation_test.cpp LIBS hins_nav)
hins_add_test(nav_strapdown_test SOURCES strapdown_test.cpp LIBS hins_nav)
hins_add_test(nav_static_alignment_test SOURCES static_alignment_test.cpp LIBS hins_nav)
hins_add_test(nav_spinning_cruise_test SOURCES spinning_cruise_test.cpp LIBS hins_nav)
hins_add_test(nav_altitude_aiding_loop_test SOURCES altitude_aiding_loop_test.cpp LIBS hins_nav)

hins_add_benchmark(nav_bench SOURCES nav_bench.cpp LIBS hins_nav)
