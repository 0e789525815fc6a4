#pragma once
// Setups for the turntable tests: a built-in program with --set overrides, and the switch that
// makes every sensor of the rig error-free except the errors being calibrated.
#include <filesystem>
#include <string>
#include <vector>

#include "hins/sim/turntable_setup.hpp"

namespace hins::sim::test {

inline TurntableSetup program_setup(const std::string& program, std::vector<std::string> sets) {
  return load_turntable_setup(program, sets);
}

// No noise, no bias instability, no quantisation anywhere; the drawn geometry, biases, scale
// factors and misalignments stay.
inline void without_noise(TurntableSetup& s) {
  s.module.block.channel.noise_density = 0;
  for (TriadErrors* t : {static_cast<TriadErrors*>(&s.imu.gyro), static_cast<TriadErrors*>(&s.imu.accel)}) {
    t->noise_density = 0;
    t->instability_std = 0;
    t->bits = 0;
  }
}

}  // namespace hins::sim::test
