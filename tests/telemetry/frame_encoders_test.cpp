#include "hins/telemetry/frame_encoders.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "telemetry_test_input.hpp"

namespace hins::telemetry {
namespace {

using testing::kRad;
using testing::sample_input;

UnpackedFrame roundtrip(MessageId id, const TelemetryInput& in, const LinkStatus& link = {}) {
  const UnpackedFrame u = unpack_frame(encode_frame(id, in, link, 0));
  EXPECT_EQ(u.error, FrameError::ok);
  return u;
}

TEST(TelemetryEncoders, PositionResolvesOneCentimetreAnywhereOnTheGlobe) {
  constexpr double kEarthRadius_m = 6378137.0;
  const double lat_step_m = message_spec(MessageId::lat_sel).signals[0].factor * kRad * kEarthRadius_m;
  const double lon_step_m = message_spec(MessageId::lon_sel).signals[0].factor * kRad * kEarthRadius_m;
  EXPECT_LE(lat_step_m, 0.01);
  EXPECT_LE(lon_step_m, 0.01);  // at the equator, less elsewhere
  EXPECT_LE(message_spec(MessageId::alt_sel).signals[0].factor, 0.01);

  TelemetryInput in = sample_input(0);
  double worst_north_m = 0, worst_east_m = 0;
  for (double lat = -90.0; lat <= 90.0; lat += 0.73) {
    for (double lon = -180.0; lon < 180.0; lon += 1.37) {
      ChannelTelemetry& c = in.channel(Channel::selected);
      c.lat_rad = (lat + 1.234567e-7) * kRad;
      c.lon_rad = (lon + 9.87654e-8) * kRad;
      const double lat_back = roundtrip(MessageId::lat_sel, in).values[0];
      const double lon_back = roundtrip(MessageId::lon_sel, in).values[0];
      worst_north_m = std::max(worst_north_m, std::abs(lat_back * kRad - c.lat_rad) * kEarthRadius_m);
      worst_east_m =
          std::max(worst_east_m, std::abs(lon_back * kRad - c.lon_rad) * kEarthRadius_m * std::cos(c.lat_rad));
    }
  }
  EXPECT_LT(worst_north_m, 0.003);  // half of the 0.56 cm step
  EXPECT_LT(worst_east_m, 0.003);
}

TEST(TelemetryEncoders, TheSelectedGroupSharesTheCycleTagAndNavCarriesTheTimeOfValidity) {
  TelemetryInput in = sample_input(37);
  in.tov_us = 123456789012;
  const UnpackedFrame nav = roundtrip(MessageId::nav, in);
  EXPECT_DOUBLE_EQ(nav.values[0], 123456.789012);
  EXPECT_EQ(nav.values[6], 37 % 16);
  for (MessageId id : {MessageId::att_sel, MessageId::rate_sel, MessageId::vel_sel, MessageId::lat_sel,
                       MessageId::lon_sel, MessageId::alt_sel, MessageId::att_aut, MessageId::alt_cor}) {
    const UnpackedFrame u = roundtrip(id, in);
    EXPECT_EQ(u.values[u.spec->signals.size() - 1], 37 % 16) << u.spec->name;
  }
}

TEST(TelemetryEncoders, NavStatesSourceAndValidityOfTheSelectedSolution) {
  TelemetryInput in = sample_input(3);
  in.selected_source = SolutionSource::autonomous;
  ChannelTelemetry& sel = in.channel(Channel::selected);
  sel.attitude_valid = true, sel.rates_valid = false, sel.velocity_valid = true, sel.position_valid = false;
  const UnpackedFrame nav = roundtrip(MessageId::nav, in);
  EXPECT_EQ(nav.values[1], 1);  // autonomous
  EXPECT_EQ(nav.values[2], 1);
  EXPECT_EQ(nav.values[3], 0);
  EXPECT_EQ(nav.values[4], 1);
  EXPECT_EQ(nav.values[5], 0);
}

TEST(TelemetryEncoders, EachChannelGroupCarriesItsOwnChannelInDegrees) {
  TelemetryInput in = sample_input(0);
  in.channel(Channel::autonomous).euler_rad = {0.1, -0.2, 3.0};
  in.channel(Channel::autonomous).omega_ib_b_radps = {2 * std::numbers::pi, 0.5, -0.25};
  in.channel(Channel::corrected).v_ned_mps = {-1.25, 2.5, 1000.0};
  in.channel(Channel::corrected).h_m = -105.376;
  const UnpackedFrame att = roundtrip(MessageId::att_aut, in);
  EXPECT_NEAR(att.values[0], 0.1 / kRad, 0.005);
  EXPECT_NEAR(att.values[1], -0.2 / kRad, 0.005);
  EXPECT_NEAR(att.values[2], 3.0 / kRad, 0.005);
  const UnpackedFrame rate = roundtrip(MessageId::rate_aut, in);
  EXPECT_NEAR(rate.values[0], 360.0, 0.05);
  EXPECT_NEAR(rate.values[1], 0.5 / kRad, 0.025);
  EXPECT_NEAR(rate.values[2], -0.25 / kRad, 0.025);
  const UnpackedFrame vel = roundtrip(MessageId::vel_cor, in);
  EXPECT_NEAR(vel.values[0], -1.25, 0.025);
  EXPECT_NEAR(vel.values[2], 1000.0, 0.025);
  EXPECT_NEAR(roundtrip(MessageId::alt_cor, in).values[0], -105.376, 0.005);
}

TEST(TelemetryEncoders, StatusFramesCarryModesCountersLoadAndIdentity) {
  const TelemetryInput in = sample_input(5);
  LinkStatus link;
  link.can.tx_errors = 17;
  link.can.rx_errors = 200;
  link.can.error_passive = true;
  link.dropped = 65537;
  const UnpackedFrame mode = roundtrip(MessageId::mode, in, link);
  EXPECT_EQ(mode.values[0], 4);   // flight
  EXPECT_EQ(mode.values[1], 2);   // corrected
  EXPECT_EQ(mode.values[2], 2);   // locked
  EXPECT_EQ(mode.values[3], 1);   // in flight
  EXPECT_EQ(mode.values[4], 3);   // autonomous: abins
  EXPECT_EQ(mode.values[8], 0);   // autonomous position invalid
  EXPECT_EQ(mode.values[9], 2);   // corrected: gyro
  EXPECT_EQ(mode.values[11], 0);  // corrected rates invalid
  const UnpackedFrame health = roundtrip(MessageId::health, in, link);
  EXPECT_EQ(health.values[0], 0x104);
  EXPECT_EQ(health.values[1], 1);
  EXPECT_EQ(health.values[2], 17);
  EXPECT_EQ(health.values[3], 200);
  EXPECT_EQ(health.values[4], 0);
  EXPECT_EQ(health.values[5], 1);
  const UnpackedFrame faults = roundtrip(MessageId::faults, in, link);
  EXPECT_EQ(faults.values[0], (70000 + 5) % 65536);
  EXPECT_EQ(faults.values[1], 3);
  EXPECT_EQ(faults.values[2], 1);  // 65537 modulo 65536
  const UnpackedFrame sched = roundtrip(MessageId::sched, in, link);
  EXPECT_NEAR(sched.values[0], 12.34, 0.05);
  EXPECT_NEAR(sched.values[1], 43.21, 0.05);
  EXPECT_EQ(sched.values[2], 2);
  EXPECT_EQ(sched.values[3], 5);
  EXPECT_EQ(sched.values[4], 1030 % 1024);
  TelemetryInput clipped = in;
  clipped.saturated_recent = (1u << 1) | (1u << 16);  // sensing::saturated_channel(1) | saturated_gyro(0)
  clipped.saturated_samples = 65538;
  const UnpackedFrame saturation = roundtrip(MessageId::saturation, clipped, link);
  EXPECT_EQ(saturation.values[0], (1u << 1) | (1u << 16));  // a2 and the x gyro
  EXPECT_EQ(saturation.values[1], 2);                       // 65538 modulo 65536
  const UnpackedFrame beat = roundtrip(MessageId::heartbeat, in, link);
  EXPECT_EQ(beat.values[0], 1);  // 1.0525 s of uptime, whole seconds
  EXPECT_EQ(beat.values[1], 1);
  EXPECT_EQ(beat.values[2], 4);
  EXPECT_EQ(beat.values[3], 27);
  const UnpackedFrame sums = roundtrip(MessageId::checksums, in, link);
  EXPECT_EQ(sums.values[0], 0xB2C3D4);
  EXPECT_EQ(sums.values[1], 0xC0FFEE);
}

TEST(TelemetryEncoders, LoadSaturatesInsteadOfWrapping) {
  TelemetryInput in = sample_input(0);
  in.scheduler.last_cycle_us = 50000;  // a 500 % cycle
  const UnpackedFrame sched = roundtrip(MessageId::sched, in);
  EXPECT_DOUBLE_EQ(sched.values[0], 204.7);
}

}  // namespace
}  // namespace hins::telemetry
