// The ICM-42688-P driver against its register-level model: start-up, scaling in both FIFO
// formats, the watermark edge, temperature, self-test and every fault path.
#include "hins/drivers/icm42688.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "hins/sim/icm42688_model.hpp"

namespace {

using hins::drivers::FifoDrain;
using hins::drivers::Icm42688;
using hins::drivers::Icm42688Error;
using hins::drivers::ImuSample;
namespace sim = hins::sim;

constexpr double kG = 9.80665;
constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;

struct Collect final : hins::drivers::ImuSampleSink {
  std::vector<ImuSample> s;
  void take(const ImuSample& x) override { s.push_back(x); }
};

struct Rig {
  explicit Rig(Eigen::Vector3d omega = {1.0, -0.5, 0.25}, Eigen::Vector3d f = {1.2, -3.4, -9.3},
               sim::Icm42688ModelSpec spec = quiet())
      : omega_chip(omega),
        f_chip(f),
        model(
            clock, [this](double, Eigen::Vector3d& w, Eigen::Vector3d& a) { w = omega_chip, a = f_chip; }, spec),
        imu(model, clock) {}
  static sim::Icm42688ModelSpec quiet() {
    sim::Icm42688ModelSpec s;
    s.noise = false;
    return s;
  }
  void run_ms(double ms) { clock.advance_to(clock.peek_us() + static_cast<hins::hal::TimeUs>(ms * 1000)); }
  Eigen::Vector3d omega_chip, f_chip;
  sim::SimulatedClock clock;
  sim::Icm42688Model model;
  Icm42688 imu;
};

TEST(Icm42688Driver, InitIdentifiesConfiguresAndSwitchesOn) {
  Rig r;
  const auto c = r.imu.init({});
  ASSERT_TRUE(c.ok()) << hins::drivers::to_string(c.error);
  EXPECT_EQ(r.model.reg(0, 0x4F), 0x06);      // ±2000 dps, 1 kHz
  EXPECT_EQ(r.model.reg(0, 0x50), 0x06);      // ±16 g, 1 kHz
  EXPECT_EQ(r.model.reg(0, 0x5F), 0x17);      // 20-bit FIFO with temperature, gyro, accel
  EXPECT_EQ(r.model.reg(0, 0x60), 5);         // watermark
  EXPECT_EQ(r.model.reg(0, 0x65), 0x04);      // FIFO threshold on INT1
  EXPECT_EQ(r.model.reg(0, 0x4E), 0x0F);      // gyro and accel low-noise
  EXPECT_EQ(r.model.reg(0, 0x51) & 0x0C, 0);  // 1st-order UI filters
  EXPECT_GT(r.clock.peek_us(), 50000);        // waited for the gyro start-up
}

// The model's filter chain produces the delay the driver compensates.
TEST(Icm42688Driver, ModelAndDriverAgreeOnTheGroupDelay) {
  Rig r;
  EXPECT_EQ(r.model.group_delay_samples(), Icm42688::kGroupDelaySamples);
}

TEST(Icm42688Driver, WrongWhoAmIIsNamedWithTheValueReadAndTheChipLeftAlone) {
  Rig r;
  r.model.set_who_am_i(0x42);
  const auto c = r.imu.init({});
  EXPECT_EQ(c.error, Icm42688Error::wrong_id);
  EXPECT_EQ(c.reg, 0x75);
  EXPECT_EQ(c.read, 0x42);
  EXPECT_EQ(c.expected, 0x47);
  EXPECT_EQ(r.model.reg(0, 0x4E), 0x00);  // never switched on
}

TEST(Icm42688Driver, MissingChipReadsAllOnes) {
  Rig r;
  r.model.set_absent(true);
  const auto c = r.imu.init({});
  EXPECT_EQ(c.error, Icm42688Error::wrong_id);
  EXPECT_EQ(c.read, 0xFF);
}

TEST(Icm42688Driver, SpiFailureAtStartIsReported) {
  Rig r;
  r.model.set_bus_broken(true);
  const auto c = r.imu.init({});
  EXPECT_EQ(c.error, Icm42688Error::spi);
  EXPECT_EQ(c.spi, hins::hal::Status::io_error);
}

// Constant inputs: every 20-bit sample is the input to within half an LSB (1/131.072 dps,
// 1/8192 g), and the temperature comes with it.
TEST(Icm42688Driver, HighResolutionFifoScalesToHalfAnLsb) {
  Rig r;
  r.model.set_temperature_c(41.3);
  ASSERT_TRUE(r.imu.init({}).ok());
  ASSERT_EQ(r.imu.flush_fifo(), hins::hal::Status::ok);
  r.run_ms(20.5);
  Collect out;
  const FifoDrain d = r.imu.drain_fifo(out);
  ASSERT_EQ(d.spi, hins::hal::Status::ok);
  EXPECT_FALSE(d.overflow);
  EXPECT_FALSE(d.invalid);
  EXPECT_GE(d.samples, 20);
  EXPECT_LE(d.samples, 21);
  for (const ImuSample& s : out.s) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(s.gyro_radps[k], r.omega_chip[k], 0.5 / 131.072 * kRadPerDeg);
      EXPECT_NEAR(s.accel_mps2[k], r.f_chip[k], 0.5 / 8192.0 * kG);
    }
    EXPECT_NEAR(s.temperature_c, 41.3, 0.5 / 132.48);
    EXPECT_EQ(s.saturated_axes, 0u);
  }
}

TEST(Icm42688Driver, SixteenBitFifoScalesToHalfAnLsb) {
  Rig r;
  r.model.set_temperature_c(30.0);
  ASSERT_TRUE(r.imu.init({false, 5}).ok());
  ASSERT_EQ(r.imu.flush_fifo(), hins::hal::Status::ok);
  r.run_ms(12);
  Collect out;
  const FifoDrain d = r.imu.drain_fifo(out);
  ASSERT_GE(d.samples, 11);
  for (const ImuSample& s : out.s) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(s.gyro_radps[k], r.omega_chip[k], 0.5 / 16.384 * kRadPerDeg);
      EXPECT_NEAR(s.accel_mps2[k], r.f_chip[k], 0.5 / 2048.0 * kG);
    }
    EXPECT_NEAR(s.temperature_c, 30.0, 0.5 / 2.07);  // 8-bit temperature in 16-byte packets
  }
  // The 20-bit words resolve 8× (gyro) and 4× (accel) finer: the 16-bit ones are really coarser.
  EXPECT_GT(std::abs(out.s[0].gyro_radps[2] - r.omega_chip[2]), 0.5 / 131.072 * kRadPerDeg);
}

TEST(Icm42688Driver, TemperatureRegister) {
  Rig r;
  r.model.set_temperature_c(-12.25);
  ASSERT_TRUE(r.imu.init({}).ok());
  double c = 0;
  ASSERT_EQ(r.imu.read_temperature(c), hins::hal::Status::ok);
  EXPECT_NEAR(c, -12.25, 0.5 / 132.48);
}

// INT1 pulses once, when the FIFO comes to hold the watermark: at the 5th sample after a flush.
TEST(Icm42688Driver, WatermarkEdgeRisesAtTheWatermarkthSample) {
  sim::Icm42688ModelSpec spec = Rig::quiet();
  spec.oscillator.phase_s = 0.0;  // samples exactly on the ms
  Rig r({0, 0, 0}, {0, 0, -kG}, spec);
  ASSERT_TRUE(r.imu.init({}).ok());
  r.clock.advance_to(100300);
  hins::hal::EdgeEvent e{};
  while (r.model.int1().read_edge(e) != hins::hal::Status::not_ready) {
  }
  ASSERT_EQ(r.imu.flush_fifo(), hins::hal::Status::ok);  // at ≈100.3 ms: the 5th sample is at 105 ms
  r.clock.advance_to(109900);
  std::vector<hins::hal::EdgeEvent> edges;
  while (r.model.int1().read_edge(e) == hins::hal::Status::ok) edges.push_back(e);
  ASSERT_EQ(edges.size(), 2u);  // one 100 µs pulse
  EXPECT_EQ(edges[0].edge, hins::hal::Edge::rising);
  EXPECT_EQ(edges[0].time_us, 105000);
  EXPECT_EQ(edges[1].edge, hins::hal::Edge::falling);
  EXPECT_EQ(edges[1].time_us, 105100);
}

TEST(Icm42688Driver, SelfTestPassesAtRest) {
  Rig r({0, 0, 0}, {0, 0, -kG});
  ASSERT_TRUE(r.imu.init({}).ok());
  const auto st = r.imu.self_test();
  ASSERT_TRUE(st.check.ok()) << hins::drivers::to_string(st.check.error);
  EXPECT_NEAR(st.accel_norm_g, 1.0, 1e-3);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(st.gyro_response_dps[k] / st.gyro_expected_dps[k], 1.0, 0.01);
    EXPECT_NEAR(st.accel_response_g[k] / st.accel_expected_g[k], 1.0, 0.01);
  }
}

TEST(Icm42688Driver, WeakSelfTestResponseFails) {
  Rig r({0, 0, 0}, {0, 0, -kG});
  ASSERT_TRUE(r.imu.init({}).ok());
  r.model.set_self_test_scale(0.3);
  EXPECT_EQ(r.imu.self_test().check.error, Icm42688Error::self_test_failed);
}

TEST(Icm42688Driver, SelfTestRefusesAMovingVehicle) {
  Rig r({0, 0, 0}, {0, 0, -1.5 * kG});
  ASSERT_TRUE(r.imu.init({}).ok());
  const auto st = r.imu.self_test();
  EXPECT_EQ(st.check.error, Icm42688Error::not_at_rest);
  EXPECT_NEAR(st.accel_norm_g, 1.5, 1e-3);
}

TEST(Icm42688Driver, FullScaleIsFlaggedSaturated) {
  Rig r({2100.0 * kRadPerDeg, 0, 0}, {0, 0, -kG});
  ASSERT_TRUE(r.imu.init({}).ok());
  ASSERT_EQ(r.imu.flush_fifo(), hins::hal::Status::ok);
  r.run_ms(5);
  Collect out;
  r.imu.drain_fifo(out);
  ASSERT_FALSE(out.s.empty());
  EXPECT_EQ(out.s.back().saturated_axes, 1u << 0);  // the x gyro only
  EXPECT_NEAR(out.s.back().gyro_radps[0], 2000.0 * kRadPerDeg, 0.01 * kRadPerDeg);
}

TEST(Icm42688Driver, FifoOverflowIsReportedFromLostPackets) {
  Rig r;
  ASSERT_TRUE(r.imu.init({}).ok());
  ASSERT_EQ(r.imu.flush_fifo(), hins::hal::Status::ok);
  r.run_ms(150);  // 2 kB hold 102 packets of 20 bytes
  Collect out;
  EXPECT_TRUE(r.imu.drain_fifo(out).overflow);
  ASSERT_EQ(r.imu.flush_fifo(), hins::hal::Status::ok);
  r.run_ms(10);
  const FifoDrain d = r.imu.drain_fifo(out);
  EXPECT_FALSE(d.overflow);
  EXPECT_GE(d.samples, 9);
}

TEST(Icm42688Driver, ResetMidRunIsDetectedAndReconfigured) {
  Rig r;
  ASSERT_TRUE(r.imu.init({}).ok());
  bool was_reset = true;
  ASSERT_EQ(r.imu.check_reset(was_reset), hins::hal::Status::ok);
  EXPECT_FALSE(was_reset);
  r.run_ms(3);
  r.model.power_glitch();
  ASSERT_EQ(r.imu.check_reset(was_reset), hins::hal::Status::ok);
  EXPECT_TRUE(was_reset);
  EXPECT_EQ(r.model.reg(0, 0x4E), 0x00);  // sensors off after the reset
  ASSERT_TRUE(r.imu.reconfigure().ok());
  ASSERT_EQ(r.imu.flush_fifo(), hins::hal::Status::ok);
  r.run_ms(10);
  Collect out;
  EXPECT_GE(r.imu.drain_fifo(out).samples, 9);
}

TEST(Icm42688Driver, UnexpectedPacketFormatIsInvalid) {
  Rig r;
  ASSERT_TRUE(r.imu.init({}).ok());
  const std::uint8_t to_16bit[2] = {0x5F, 0x07};  // FIFO_CONFIG1 without HIRES behind the driver's back
  std::uint8_t rx[2];
  ASSERT_EQ(r.model.transfer(to_16bit, rx, 2), hins::hal::Status::ok);
  ASSERT_EQ(r.imu.flush_fifo(), hins::hal::Status::ok);
  r.run_ms(3);
  Collect out;
  const FifoDrain d = r.imu.drain_fifo(out);
  EXPECT_TRUE(d.invalid);
  EXPECT_EQ(d.samples, 0);
}

TEST(Icm42688Driver, SpiFailureWhileDrainingIsReported) {
  Rig r;
  ASSERT_TRUE(r.imu.init({}).ok());
  r.run_ms(3);
  r.model.fail_transfers(1);
  Collect out;
  EXPECT_EQ(r.imu.drain_fifo(out).spi, hins::hal::Status::io_error);
}

}  // namespace
