// The ADXL355/ADXL357 driver against its register-level model: start-up, scaling for both
// variants and every range, FIFO sets and their x markers, the watermark edge, temperature,
// self-test, the variant check, and every fault path.
#include "hins/drivers/adxl35x.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "hins/sim/adxl35x_model.hpp"

namespace {

using hins::drivers::AccelDrain;
using hins::drivers::AccelSample;
using hins::drivers::Adxl35x;
using hins::drivers::Adxl35xConfig;
using hins::drivers::Adxl35xError;
using hins::drivers::Adxl35xVariant;
namespace sim = hins::sim;

constexpr double kG = 9.80665;

struct Collect final : hins::drivers::AccelSampleSink {
  std::vector<AccelSample> s;
  void take(const AccelSample& x) override { s.push_back(x); }
};

sim::Adxl35xModelSpec quiet(bool adxl357 = false) {
  sim::Adxl35xModelSpec s;
  s.adxl357 = adxl357;
  s.noise = false;
  return s;
}

struct Rig {
  explicit Rig(Eigen::Vector3d f = {0.7, -2.1, -9.5}, sim::Adxl35xModelSpec spec = quiet())
      : f_chip(f),
        model(
            clock, [this](double t) { return Eigen::Vector3d(f_chip + ramp * t); }, spec),
        accel(model, clock) {}
  void run_ms(double ms) { clock.advance_to(clock.peek_us() + static_cast<hins::hal::TimeUs>(ms * 1000)); }
  Eigen::Vector3d f_chip;
  Eigen::Vector3d ramp = Eigen::Vector3d::Zero();
  sim::SimulatedClock clock;
  sim::Adxl35xModel model;
  Adxl35x accel;
};

TEST(Adxl35xDriver, InitIdentifiesConfiguresAndMeasures) {
  Rig r;
  const auto c = r.accel.init({});
  ASSERT_TRUE(c.ok()) << hins::drivers::to_string(c.error);
  EXPECT_EQ(r.model.reg(0x28), 0x02);  // high-pass off, ODR 1000 Hz (4000/2^2)
  EXPECT_EQ(r.model.reg(0x29), 15);    // watermark: 5 sets of 3 entries
  EXPECT_EQ(r.model.reg(0x2A), 0x02);  // watermark on INT1
  EXPECT_EQ(r.model.reg(0x2C), 0x43);  // INT1 active high, ±8 g
  EXPECT_EQ(r.model.reg(0x2D), 0x00);  // measurement mode
}

// The model's filter chain produces the delay the driver compensates.
TEST(Adxl35xDriver, ModelAndDriverAgreeOnTheGroupDelay) {
  Rig r;
  EXPECT_EQ(r.model.group_delay_samples(), Adxl35x::kGroupDelaySamples);
}

TEST(Adxl35xDriver, WrongPartIdIsNamedWithTheValueRead) {
  Rig r;
  r.model.set_id(2, 0xE9);  // an ADXL359 on the chip select
  const auto c = r.accel.init({});
  EXPECT_EQ(c.error, Adxl35xError::wrong_id);
  EXPECT_EQ(c.reg, 0x02);
  EXPECT_EQ(c.read, 0xE9);
  EXPECT_EQ(c.expected, 0xED);
  EXPECT_EQ(r.model.reg(0x2D), 0x01);  // left in standby
}

TEST(Adxl35xDriver, MissingChipReadsAllOnes) {
  Rig r;
  r.model.set_absent(true);
  const auto c = r.accel.init({});
  EXPECT_EQ(c.error, Adxl35xError::wrong_id);
  EXPECT_EQ(c.reg, 0x00);
  EXPECT_EQ(c.read, 0xFF);
}

TEST(Adxl35xDriver, SpiFailureAtStartIsReported) {
  Rig r;
  r.model.set_bus_broken(true);
  const auto c = r.accel.init({});
  EXPECT_EQ(c.error, Adxl35xError::spi);
  EXPECT_EQ(c.spi, hins::hal::Status::io_error);
}

// Constant input: every 20-bit sample equals it to half an LSB, for each variant and range.
TEST(Adxl35xDriver, ScalesToHalfAnLsbForEveryVariantAndRange) {
  for (const bool is357 : {false, true}) {
    for (std::uint8_t code = 1; code <= 3; ++code) {
      const Adxl35xVariant v = is357 ? Adxl35xVariant::adxl357 : Adxl35xVariant::adxl355;
      const hins::drivers::Adxl35xScale sc = hins::drivers::scale_of(v, code);
      Rig r(Eigen::Vector3d(0.31, -0.77, -0.95) * sc.full_scale_g * kG / 2.0, quiet(is357));
      ASSERT_TRUE(r.accel.init({v, code, 5}).ok());
      ASSERT_EQ(r.accel.flush_fifo(), hins::hal::Status::ok);
      r.run_ms(10.5);
      Collect out;
      const AccelDrain d = r.accel.drain_fifo(out);
      EXPECT_FALSE(d.invalid);
      ASSERT_GE(d.samples, 10);
      for (const AccelSample& s : out.s)
        for (int k = 0; k < 3; ++k)
          EXPECT_NEAR(s.mps2[k], r.f_chip[k], 0.5 / sc.lsb_per_g * kG) << "variant " << is357 << " code " << int(code);
    }
  }
}

// Sets come out oldest first, one per 1 ms of the chip's clock: on a ramp of 1 m/s² per ms the
// successive x samples step by ≈1 m/s² (its own clock, here 0.5 % fast).
TEST(Adxl35xDriver, FifoDeliversSetsOldestFirstAtTheChipsRate) {
  sim::Adxl35xModelSpec spec = quiet();
  spec.oscillator.offset = 0.005;
  Rig r({0, 0, -kG}, spec);
  r.ramp = {1000.0 * 0.01, 0, 0};  // 0.01 m/s² per ms: stays inside ±8 g
  ASSERT_TRUE(r.accel.init({}).ok());
  ASSERT_EQ(r.accel.flush_fifo(), hins::hal::Status::ok);
  r.run_ms(20);
  Collect out;
  ASSERT_GE(r.accel.drain_fifo(out).samples, 19);
  for (std::size_t i = 1; i < out.s.size(); ++i)
    EXPECT_NEAR(out.s[i].mps2[0] - out.s[i - 1].mps2[0], 0.01 / 1.005, 2.0 / 64000 * kG);
}

// INT1 is a level: high from the set that brings the FIFO to the watermark (5 sets = 15
// entries) until a drain takes it below.
TEST(Adxl35xDriver, WatermarkEdgeRisesAtTheWatermarkthSet) {
  Rig r({0, 0, -kG});
  ASSERT_TRUE(r.accel.init({}).ok());
  r.clock.advance_to(200400);
  hins::hal::EdgeEvent e{};
  while (r.model.int1().read_edge(e) != hins::hal::Status::not_ready) {
  }
  ASSERT_EQ(r.accel.flush_fifo(), hins::hal::Status::ok);
  const hins::hal::TimeUs flushed = r.clock.peek_us();
  ASSERT_EQ(r.model.int1().read_edge(e), hins::hal::Status::ok);  // the flush emptied a full FIFO
  EXPECT_EQ(e.edge, hins::hal::Edge::falling);
  r.clock.advance_to(flushed + 3990);
  EXPECT_EQ(r.model.int1().read_edge(e), hins::hal::Status::not_ready);  // 4 sets at most: below
  EXPECT_LE(r.model.fifo_entries(), 12);
  r.clock.advance_to(flushed + 5010);
  ASSERT_EQ(r.model.int1().read_edge(e), hins::hal::Status::ok);
  EXPECT_EQ(e.edge, hins::hal::Edge::rising);
  EXPECT_GT(e.time_us, flushed + 3990);
  EXPECT_EQ(r.model.fifo_entries(), 15);
  EXPECT_TRUE(r.model.int1().level());
  Collect out;
  r.accel.drain_fifo(out);
  EXPECT_FALSE(r.model.int1().level());
}

TEST(Adxl35xDriver, TemperatureRegister) {
  Rig r;
  r.model.set_temperature_c(63.0);
  ASSERT_TRUE(r.accel.init({}).ok());
  double c = 0;
  ASSERT_EQ(r.accel.read_temperature(c), hins::hal::Status::ok);
  EXPECT_NEAR(c, 63.0, 0.5 / 9.05);
}

TEST(Adxl35xDriver, SelfTestPassesAtRestForBothVariants) {
  for (const bool is357 : {false, true}) {
    Rig r({0.0, 0.0, -kG}, quiet(is357));
    const Adxl35xVariant v = is357 ? Adxl35xVariant::adxl357 : Adxl35xVariant::adxl355;
    ASSERT_TRUE(r.accel.init({v, 3, 5}).ok());
    const auto st = r.accel.self_test();
    ASSERT_TRUE(st.check.ok()) << hins::drivers::to_string(st.check.error);
    EXPECT_NEAR(st.rest_norm_g, 1.0, 1e-3);
    EXPECT_NEAR(st.response_g[0], 0.3, 2e-3);
    EXPECT_NEAR(st.response_g[2], 1.5, 2e-3);
  }
}

TEST(Adxl35xDriver, WeakSelfTestResponseFails) {
  Rig r({0.0, 0.0, -kG});
  ASSERT_TRUE(r.accel.init({}).ok());
  r.model.set_self_test_scale(0.2);
  EXPECT_EQ(r.accel.self_test().check.error, Adxl35xError::self_test_failed);
}

// The 355 and 357 share PARTID: only physics tells them apart. A 357 declared as a 355 reads
// gravity five times too small.
TEST(Adxl35xDriver, WrongVariantIsCaughtByTheOneGNormAtRest) {
  Rig fitted357({0.0, 0.0, -kG}, quiet(true));
  ASSERT_TRUE(fitted357.accel.init({Adxl35xVariant::adxl355, 3, 5}).ok());
  const auto a = fitted357.accel.self_test();
  EXPECT_EQ(a.check.error, Adxl35xError::variant_mismatch);
  EXPECT_NEAR(a.rest_norm_g, 0.2, 1e-3);
  Rig fitted355({0.0, 0.0, -kG}, quiet(false));
  ASSERT_TRUE(fitted355.accel.init({Adxl35xVariant::adxl357, 3, 5}).ok());
  const auto b = fitted355.accel.self_test();
  EXPECT_EQ(b.check.error, Adxl35xError::variant_mismatch);
  EXPECT_NEAR(b.rest_norm_g, 5.0, 1e-2);
}

TEST(Adxl35xDriver, SelfTestRefusesAMovingVehicle) {
  Rig r({0.0, 6.0, -kG});  // 1.17 g
  ASSERT_TRUE(r.accel.init({}).ok());
  EXPECT_EQ(r.accel.self_test().check.error, Adxl35xError::not_at_rest);
}

TEST(Adxl35xDriver, RangeIsFlaggedSaturated) {
  Rig r({9.0 * kG, 0.0, -kG});  // beyond ±8 g
  ASSERT_TRUE(r.accel.init({}).ok());
  ASSERT_EQ(r.accel.flush_fifo(), hins::hal::Status::ok);
  r.run_ms(5);
  Collect out;
  r.accel.drain_fifo(out);
  ASSERT_FALSE(out.s.empty());
  EXPECT_EQ(out.s.back().saturated_axes, 1u << 0);  // x only
  EXPECT_NEAR(out.s.back().mps2[0], 8.0 * kG, 1e-3);
  EXPECT_NEAR(out.s.back().mps2[2], -kG, 1e-3);
}

TEST(Adxl35xDriver, FifoOverflowIsReported) {
  Rig r;
  ASSERT_TRUE(r.accel.init({}).ok());
  ASSERT_EQ(r.accel.flush_fifo(), hins::hal::Status::ok);
  r.run_ms(40);  // 96 entries hold 32 ms
  Collect out;
  EXPECT_TRUE(r.accel.drain_fifo(out).overflow);
  ASSERT_EQ(r.accel.flush_fifo(), hins::hal::Status::ok);
  r.run_ms(10);
  const AccelDrain d = r.accel.drain_fifo(out);
  EXPECT_FALSE(d.overflow);
  EXPECT_GE(d.samples, 9);
}

TEST(Adxl35xDriver, ResetMidRunIsDetectedAndReconfigured) {
  Rig r;
  ASSERT_TRUE(r.accel.init({}).ok());
  bool was_reset = true;
  ASSERT_EQ(r.accel.check_reset(was_reset), hins::hal::Status::ok);
  EXPECT_FALSE(was_reset);
  r.model.power_glitch();
  ASSERT_EQ(r.accel.check_reset(was_reset), hins::hal::Status::ok);
  EXPECT_TRUE(was_reset);
  ASSERT_TRUE(r.accel.reconfigure().ok());
  ASSERT_EQ(r.accel.flush_fifo(), hins::hal::Status::ok);
  r.run_ms(10);
  Collect out;
  EXPECT_GE(r.accel.drain_fifo(out).samples, 9);
}

TEST(Adxl35xDriver, SpiFailureWhileDrainingIsReported) {
  Rig r;
  ASSERT_TRUE(r.accel.init({}).ok());
  r.run_ms(3);
  r.model.fail_transfers(1);
  Collect out;
  EXPECT_EQ(r.accel.drain_fifo(out).spi, hins::hal::Status::io_error);
}

// A burst that starts mid-set (someone else read one entry) shows no x marker where one belongs.
TEST(Adxl35xDriver, MisalignedFifoIsInvalid) {
  Rig r;
  ASSERT_TRUE(r.accel.init({}).ok());
  ASSERT_EQ(r.accel.flush_fifo(), hins::hal::Status::ok);
  r.run_ms(6);
  std::uint8_t one_entry[4] = {(0x11 << 1) | 1, 0, 0, 0};
  ASSERT_EQ(r.model.transfer(one_entry, one_entry, 4), hins::hal::Status::ok);
  Collect out;
  EXPECT_TRUE(r.accel.drain_fifo(out).invalid);
}

}  // namespace
