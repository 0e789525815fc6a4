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
      : bus_clock_(*bus.clock),
        sched_clock_(sched_clock),
        board_(bus, board),
        app_(cfg, FirmwarePorts{sched_clock, board_, gnss, altimeter, observer, can}) {}

  // Power-up: chip IDs, resets, self-tests, FIFO start; the result is the firmware's built-in
  // test (a chip that failed before its self-test failed its identity or start-up checks).
  // clocks_ok is computed: the platform's own verdict on its time sources (platform_clocks_ok:
  // on Linux the clock's resolution and the edge timestamps' clock), and both firmware clocks
  // seen running forwards across the chips' start-up, which waits on the sample clock for
  // milliseconds. calibration_ok is the firmware's (FirmwareApp::init()).
  const drivers::ReferenceBoardSampleSource::StartReport& start_sensors(bool run_self_tests,
                                                                        bool platform_clocks_ok = true) {
    const hal::TimeUs bus0 = bus_clock_.now_us();
    const hal::TimeUs sched0 = sched_clock_.now_us();
    const auto& report = board_.start(run_self_tests);
    const hal::TimeUs bus1 = bus_clock_.now_us();
    const hal::TimeUs sched1 = sched_clock_.now_us();
    modes::BuiltInTestResult bit = modes::all_tests_passed();
    bit.clocks_ok = platform_clocks_ok && bus1 > bus0 && sched1 >= sched0;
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
  const hal::MonotonicClock& bus_clock_;
  const hal::MonotonicClock& sched_clock_;
  drivers::ReferenceBoardSampleSource board_;
  FirmwareApp app_;
};

}  // namespace hins::app
