#pragma once
// The board file of `hins-fw --board FILE` (TOML, docs/board.md "Linux board"): which Linux
// device serves each of the reference board's chip selects, data-ready lines, the GNSS UART and
// PPS, the CAN interface, the watchdog, the recorder, and the board's accelerometer variant,
// arm length, calibration file and firmware configuration. Read strictly (hins_sim_config, like
// the scenarios): a wrong value or an unknown key is one InputError line naming the key.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "hins/drivers/reference_board.hpp"

namespace hins::platform {

struct LineRef {
  std::string chip;  // gpiochip name, path or label
  unsigned line = 0;
};

enum class WatchdogKind : std::uint8_t { none, device, systemd };

struct BoardFile {
  std::filesystem::path file;  // as given
  std::string name = "reference";
  drivers::Adxl35xVariant accel_variant = drivers::Adxl35xVariant::adxl355;
  double arm_length_m = 0.4;
  std::optional<std::filesystem::path> calibration;  // the module's calibration.toml
  bool calibration_required = false;
  std::filesystem::path firmware_scenario;  // the firmware keys (alignment, filter, modes, ...)

  std::array<std::string, drivers::reference_board::kSlots> spi{};  // spidev node per chip select
  std::uint32_t spi_speed_hz = 8'000'000;
  std::uint8_t spi_mode = 3;
  std::array<LineRef, drivers::reference_board::kSlots> irq{};  // data-ready line per index

  std::string gnss_serial;  // empty: no receiver
  std::uint32_t gnss_baud = 115200;
  std::optional<LineRef> pps;

  std::string can_interface;  // empty: telemetry not sent
  std::uint32_t can_restart_ms = 100;

  WatchdogKind watchdog = WatchdogKind::none;
  std::string watchdog_device = "/dev/watchdog";
  std::uint32_t watchdog_timeout_ms = 1000;
  std::uint32_t cycle_budget_us = 10000;  // a cycle longer than this (tick release to end) is not kicked

  int realtime_priority = 80;  // SCHED_FIFO; 0: normal scheduler

  std::filesystem::path recorder_dir;  // empty: no recording
  double recorder_segment_s = 600;
  double recorder_max_total_mb = 2048;
};

// Relative paths in the file are relative to the file's folder. Throws sim::InputError.
BoardFile read_board_file(const std::filesystem::path& file);

}  // namespace hins::platform
