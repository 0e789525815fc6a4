# Tests of host_sim/devices: what the chip models' timing rests on (the stimulus is asked only
# about the present, each chip's delay at a pure sinusoid, a truth known one cycle at a time).
hins_add_test(sim_devices_chip_timing_test SOURCES chip_timing_test.cpp LIBS hins_drv_board hins_sim_devices)
