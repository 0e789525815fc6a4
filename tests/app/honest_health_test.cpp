// Honest health (issue 15 part 7): the built-in test's calibration_ok and clocks_ok are computed,
// a calibration that fails its check flies the nominal values with calibration_rejected in
// HINS_HEALTH, and HINS_HEARTBEAT / HINS_CHECKSUMS carry the build's version and the loaded
// files' checksums.
#include <gtest/gtest.h>

#include "hins/app/board_firmware.hpp"
#include "hins/app/firmware_app.hpp"
#include "hins/calib/module_calibration.hpp"
#include "hins/sim/analytic_motion.hpp"
#include "hins/sim/sim_clock.hpp"
#include "hins/sim/simulated_board.hpp"
#include "hins/test/launcher_sample_source.hpp"
#include "../telemetry/test_can_bus.hpp"

namespace {

using namespace hins;

constexpr std::uint32_t kHealth = 0x111, kHeartbeat = 0x1F0, kChecksums = 0x1F1;

struct Flown {
  bool rejected = false, calibration_ok = false;
  std::uint32_t calib_checksum = 0;
  bool health_seen = false, health_bit = false;
  bool heartbeat_seen = false, checksums_seen = false;
  std::array<std::uint8_t, 8> heartbeat{}, checksums{};
  modes::FlightMode mode = modes::FlightMode::bit;
  modes::TransitionReason reason = modes::TransitionReason::none;
};

Flown fly(const app::FirmwareConfig& cfg, const app::LoadedFiles& files, int cycles = 120) {
  sim::SimClock clock;
  test::LauncherSampleSource source;
  telemetry::testing::FixedCanBus can;
  app::FirmwareApp fw(cfg, {clock, source, nullptr, nullptr, nullptr, &can});
  fw.report_built_in_test(modes::all_tests_passed());
  fw.report_loaded_files(files);
  EXPECT_TRUE(fw.init().ok);
  Flown f;
  f.rejected = fw.calibration_rejected();
  f.calibration_ok = fw.calibration_ok();
  f.calib_checksum = fw.calib_checksum();
  for (int k = 1; k <= cycles; ++k) {
    can.clear();
    clock.advance_to(k * 10000);
    fw.run_cycle({clock.now_us(), 0});
    for (std::size_t i = 0; i < can.sent_count; ++i) {
      const hal::CanFrame& c = can.sent[i];
      if (c.id == kHealth) {
        f.health_seen = true;
        f.health_bit = (c.data[6] >> 3) & 1;  // bit 51: byte 6, bit 3
      }
      if (c.id == kHeartbeat) f.heartbeat_seen = true, f.heartbeat = c.data;
      if (c.id == kChecksums) f.checksums_seen = true, f.checksums = c.data;
    }
  }
  f.mode = fw.flight_modes().mode();
  f.reason = fw.flight_modes().last_transition().reason;
  return f;
}

calib::ModuleCalibration sealed_zero_calibration() {
  calib::ModuleCalibration c;
  calib::seal(c);
  return c;
}

TEST(HonestHealth, ACalibrationFailingItsCrcFliesNominalWithTheHealthBit) {
  app::FirmwareConfig cfg = test::launcher_config();
  cfg.abins.has_module_calibration = true;
  cfg.abins.module_calibration = sealed_zero_calibration();
  cfg.abins.module_calibration.crc ^= 1u;  // damaged in storage
  const Flown f = fly(cfg, {});
  EXPECT_TRUE(f.rejected);
  EXPECT_TRUE(f.calibration_ok) << "not required: the nominal values fly";
  EXPECT_EQ(f.calib_checksum, 0u) << "no calibration flies";
  ASSERT_TRUE(f.health_seen);
  EXPECT_TRUE(f.health_bit);
  EXPECT_NE(f.mode, modes::FlightMode::fault);
}

TEST(HonestHealth, AnAcceptedCalibrationReportsItsChecksumAndNoHealthBit) {
  app::FirmwareConfig cfg = test::launcher_config();
  cfg.abins.has_module_calibration = true;
  cfg.abins.module_calibration = sealed_zero_calibration();
  const Flown f = fly(cfg, {0xA1B2C3D4u, false});
  EXPECT_FALSE(f.rejected);
  EXPECT_EQ(f.calib_checksum, cfg.abins.module_calibration.crc);
  EXPECT_FALSE(f.health_bit);
  ASSERT_TRUE(f.checksums_seen);
  // config_checksum 0|24, calib_checksum 24|24, little-endian: the low 24 bits of each.
  const std::uint32_t config = f.checksums[0] | (f.checksums[1] << 8) | (f.checksums[2] << 16);
  const std::uint32_t cal = f.checksums[3] | (f.checksums[4] << 8) | (f.checksums[5] << 16);
  EXPECT_EQ(config, 0xB2C3D4u);
  EXPECT_EQ(cal, cfg.abins.module_calibration.crc & 0xFFFFFFu);
  ASSERT_TRUE(f.heartbeat_seen);
  EXPECT_EQ(f.heartbeat[3], HINS_VERSION_MAJOR);
  EXPECT_EQ(f.heartbeat[4], HINS_VERSION_MINOR);
  EXPECT_EQ(f.heartbeat[5], HINS_VERSION_PATCH);
}

TEST(HonestHealth, AFileThePlatformRejectedRaisesTheBitToo) {
  const Flown f = fly(test::launcher_config(), {0, true});
  EXPECT_TRUE(f.rejected);
  EXPECT_TRUE(f.health_bit);
}

TEST(HonestHealth, ARequiredCalibrationThatIsMissingFailsTheBuiltInTest) {
  app::FirmwareConfig cfg = test::launcher_config();
  cfg.require_calibration = true;
  const Flown f = fly(cfg, {}, 5);
  EXPECT_FALSE(f.calibration_ok);
  EXPECT_EQ(f.mode, modes::FlightMode::fault);
  EXPECT_EQ(f.reason, modes::TransitionReason::bit_calibration);
  cfg.abins.has_module_calibration = true;
  cfg.abins.module_calibration = sealed_zero_calibration();
  const Flown ok = fly(cfg, {}, 5);
  EXPECT_TRUE(ok.calibration_ok);
  EXPECT_NE(ok.mode, modes::FlightMode::fault);
}

// The clocks check of the reference board: the platform's verdict and the clocks seen running.
modes::TransitionReason board_bit(bool platform_clocks_ok) {
  const sim::ConstantMotion rest(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, -9.81));
  sim::SimulatedBoard board(rest);
  sim::SimClock sched;
  app::BoardFirmware fw(test::launcher_config(), board.bus(), {}, sched, nullptr, nullptr, nullptr, nullptr);
  EXPECT_TRUE(fw.start_sensors(false, platform_clocks_ok).ok());
  EXPECT_TRUE(fw.app().init().ok);
  sched.advance_to(10000);
  board.advance_to(10000);
  fw.app().run_cycle({10000, 0});
  return fw.app().flight_modes().last_transition().reason;
}

TEST(HonestHealth, ClocksOkIsComputedOnTheBoard) {
  EXPECT_EQ(board_bit(true), modes::TransitionReason::bit_passed);
  EXPECT_EQ(board_bit(false), modes::TransitionReason::bit_clock);
}

}  // namespace
