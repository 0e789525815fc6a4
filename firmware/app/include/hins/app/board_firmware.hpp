#pragma once
// The firmware of the reference board: the board's driver chain (drivers/board) feeding the
// FirmwareApp through the sensor-source seam. This is what a board build (platform/) and the
// device-model simulation instantiate once, statically; both hand it the hal handles only.
#include <string_view>

#include "hins/app/firmware_app.hpp"
#include "hins/drivers/reference_board_sample_source.hpp"

namespace hins::app {

class BoardFirmware {
 public:
  using Bus = drivers::ReferenceBoardSampleSource::Bus;

  // sched_clock judges the task budgets (the real clock on a board, simulated time in lockstep);
  // the drivers time-tag samples on bus.clock.
  BoardFirmware(const FirmwareConfig& cfg, const Bus& bus, const drivers::reference_board::Config& board,
                const hal::MonotonicClock& sched_clock, sensing::GnssFixSource* gnss,
                sensing::AltSource* altimeter, sched::TaskObserver* observer, hal::CanBus* can)
      : board_(bus, board), app_(cfg, FirmwarePorts{sched_clock, board_, gnss, altimeter, observer, can}) {}

  // Power-up: chip IDs, resets, self-tests, FIFO start; the result is the firmware's built-in
  // test (a chip that failed before its self-test failed its identity or start-up checks).
  const drivers::ReferenceBoardSampleSource::StartReport& start_sensors(bool run_self_tests) {
    const auto& report = board_.start(run_self_tests);
    modes::BuiltInTestResult bit = modes::all_tests_passed();
    for (const auto& c : report.chips) {
      if (c.ok) continue;
      const bool imu = std::string_view(c.part) == "ICM-42688-P";  // else an ADXL355/357
      bool& flag = c.self_tested ? (imu ? bit.imu_self_test_ok : bit.accel_self_test_ok)
                                 : (imu ? bit.imu_id_ok : bit.accel_ids_ok);
      flag = false;
    }
    app_.report_built_in_test(bit);
    return report;
  }
  FirmwareApp& app() { return app_; }
  const drivers::ReferenceBoardSampleSource& board() const { return board_; }

 private:
  drivers::ReferenceBoardSampleSource board_;
  FirmwareApp app_;
};

}  // namespace hins::app
