// Bad trajectory specs are refused up front with a message naming the field.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include "hins/sim/trajectory_spec.hpp"
#include "hins/sim/truth_generator.hpp"

namespace hins::sim {
namespace {

TrajectorySpec good_spec() {
  TrajectorySpec spec;
  spec.start.lat_deg = 48.5;
  spec.start.lon_deg = 35.0;
  spec.start.h_m = 500.0;
  spec.segments = {{.name = "rest", .duration_s = 0.5},
                   {.name = "boost", .duration_s = 0.3, .accel_body_mps2 = {20, 0, 0}, .euler_accel_dps2 = {36, 0, 0}},
                   {.name = "cruise", .duration_s = 1e9, .hold_height = true}};
  spec.duration_s = 1.0;
  return spec;
}

void expect_rejected(const std::function<void(TrajectorySpec&)>& spoil, const std::string& mentions) {
  TrajectorySpec spec = good_spec();
  spoil(spec);
  try {
    TruthGenerator generator(spec);
    ADD_FAILURE() << "accepted a spec that should mention '" << mentions << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(mentions), std::string::npos) << e.what();
  }
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(TrajectorySpecValidation, AcceptsTheSeedLikeSpecAndCountsCycles) {
  EXPECT_NO_THROW(validate(good_spec()));
  EXPECT_EQ(cycle_count(930.0, 0.01, "x"), 93000);
  EXPECT_EQ(cycle_count(1e9, 0.01, "x"), 100000000000);
}

TEST(TrajectorySpecValidation, RejectsDurationsThatAreNotWholeCycles) {
  expect_rejected([](TrajectorySpec& s) { s.segments[1].duration_s = 0.015; }, "segments[1] ('boost').duration_s");
  expect_rejected([](TrajectorySpec& s) { s.segments[0].duration_s = 0; }, "segments[0] ('rest').duration_s");
  expect_rejected([](TrajectorySpec& s) { s.segments[0].duration_s = -0.5; }, "positive multiple");
  expect_rejected([](TrajectorySpec& s) { s.duration_s = 0.995; }, "duration_s");
  expect_rejected([](TrajectorySpec& s) { s.duration_s = kNaN; }, "duration_s");
  expect_rejected([](TrajectorySpec& s) { s.cycle_s = 0; }, "cycle_s");
}

TEST(TrajectorySpecValidation, RejectsSegmentsShorterThanTheFlight) {
  expect_rejected([](TrajectorySpec& s) { s.segments.pop_back(); }, "less than duration_s");
  expect_rejected([](TrajectorySpec& s) { s.segments.clear(); }, "segments");
}

TEST(TrajectorySpecValidation, RejectsNonFiniteValuesAndPolesWithTheFieldName) {
  expect_rejected([](TrajectorySpec& s) { s.start.lat_deg = 90.5; }, "start.lat_deg");
  expect_rejected([](TrajectorySpec& s) { s.start.lat_deg = -90.0; }, "start.lat_deg");
  expect_rejected([](TrajectorySpec& s) { s.start.lon_deg = kNaN; }, "start.lon_deg");
  expect_rejected([](TrajectorySpec& s) { s.start.h_m = 2e7; }, "start.h_m");
  expect_rejected([](TrajectorySpec& s) { s.start.roll_deg = INFINITY; }, "start.roll_deg");
  expect_rejected([](TrajectorySpec& s) { s.start.v_ned_mps.y() = kNaN; }, "start.v_ned_mps");
  expect_rejected([](TrajectorySpec& s) { s.segments[1].accel_body_mps2.x() = kNaN; }, "accel_body_mps2");
  expect_rejected([](TrajectorySpec& s) { s.segments[1].euler_accel_dps2.z() = kNaN; }, "euler_accel_dps2");
  expect_rejected([](TrajectorySpec& s) { s.segments[1].accel_ned_mps2.y() = INFINITY; }, "accel_ned_mps2");
  expect_rejected([](TrajectorySpec& s) { s.segments[2].euler_rate_dps = Eigen::Vector3d(kNaN, 0, 0); },
                  "euler_rate_dps");
  expect_rejected([](TrajectorySpec& s) { s.steps_per_cycle = 0; }, "steps_per_cycle");
  expect_rejected([](TrajectorySpec& s) { s.average_subintervals = 0; }, "average_subintervals");
}

TEST(TrajectorySpecValidation, RejectsHoldingHeightWhileClimbing) {
  expect_rejected(
      [](TrajectorySpec& s) {
        s.segments[0].hold_height = true;
        s.start.v_ned_mps.z() = -3;
      },
      "hold_height");
  // A hold keeps a_down = 0: a down part of the NED acceleration would never act.
  expect_rejected([](TrajectorySpec& s) { s.segments[2].accel_ned_mps2 = {0, 3, -1}; }, "accel_ned_mps2");
  // Entering a hold after a climb is a velocity jump: refused when the generator gets there.
  TrajectorySpec spec = good_spec();
  spec.segments[1].accel_body_mps2 = {0, 0, -1};  // level attitude: climbs
  TruthGenerator generator(spec);
  EXPECT_THROW(
      while (!generator.done()) generator.next_interval(), std::invalid_argument);
}

}  // namespace
}  // namespace hins::sim
