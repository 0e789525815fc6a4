#pragma once
// The one random-number type of the sensor models. std::mt19937_64 is specified bit for bit by
// the standard; the normals come from our own Box-Muller, because std::normal_distribution's
// algorithm is implementation-defined. A seed therefore repeats bit-exactly on this machine
// (and with any standard library on the same libm).
#include <cstdint>
#include <random>

namespace hins::sim {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  double uniform();  // in (0, 1]: never 0, so log(uniform()) is finite
  double normal();   // N(0, 1), Box-Muller; the second value of each pair is kept for the next call

 private:
  std::mt19937_64 engine_;
  double spare_ = 0;
  bool has_spare_ = false;
};

// Every model draws from its own stream, so adding a model, or changing how many numbers one
// model draws, does not shift any other model's noise. Ids are fixed forever; append new ones.
enum class SensorStream : std::uint64_t {
  kGyro = 1,
  kAccel = 2,
  kRedundantGeometry = 3,  // placement/axis errors: independent of the channels' noise settings
  kRedundantChannels = 4,
  kAltimeter = 5,
  kGnss = 6,
  kAlignmentSurvey = 7,  // the launcher's surveyed position and heading (alignment_survey.hpp)
  // The turntable rig (host_sim/turntable): draws of the module's scale factors, temperature
  // coefficients and the IMU triads' errors; the encoders' noise; the logged temperature's noise.
  kTurntableModule = 101,
  kTurntableEncoders = 102,
  kTurntableTemperature = 103,
};

// The stream's engine is seeded with splitmix64(seed, id): neighbouring seeds and ids give
// unrelated engine states.
Rng substream(std::uint64_t seed, SensorStream stream);

}  // namespace hins::sim
