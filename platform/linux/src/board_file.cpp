#include "hins/platform/board_file.hpp"

#include "hins/sim/config_document.hpp"

namespace hins::platform {
namespace {

using sim::ConfigTable;

std::filesystem::path relative_to(const std::filesystem::path& file, const std::string& p) {
  const std::filesystem::path path(p);
  if (path.is_absolute() || p.empty()) return path;
  return file.parent_path() / path;
}

std::string required_string(ConfigTable& t, const std::string& key) {
  const std::string v = t.string(key, "");
  if (v.empty())
    throw sim::InputError(t.file() + ": key '" + (t.path().empty() ? "" : t.path() + ".") + key +
                          "' is missing: it must name " + (key.rfind("cs", 0) == 0 ? "a spidev device" : "a value"));
  return v;
}

LineRef line_ref(ConfigTable& t, const std::string& chip_key, const std::string& line_key, const std::string& def_chip) {
  LineRef r;
  r.chip = t.string(chip_key, def_chip);
  if (r.chip.empty())
    throw sim::InputError(t.file() + ": key '" + t.path() + "." + chip_key + "' is missing: it must name a gpiochip");
  if (!t.has(line_key))
    throw sim::InputError(t.file() + ": key '" + t.path() + "." + line_key + "' is missing: it must be a line offset");
  r.line = static_cast<unsigned>(t.integer(line_key, 0, 0, 1023));
  return r;
}

}  // namespace

BoardFile read_board_file(const std::filesystem::path& file) {
  BoardFile b;
  b.file = file;
  sim::ConfigDocument doc = sim::ConfigDocument::load(file, {});
  ConfigTable root = doc.root();

  ConfigTable board = root.table("board");
  b.name = board.string("name", b.name);
  b.accel_variant = board.string("accel_variant", "ADXL355", {"ADXL355", "ADXL357"}) == "ADXL357"
                        ? drivers::Adxl35xVariant::adxl357
                        : drivers::Adxl35xVariant::adxl355;
  b.arm_length_m = board.number("arm_length_m", b.arm_length_m, {0.01, 5.0});
  if (board.has("calibration")) b.calibration = relative_to(file, board.string("calibration", ""));
  b.calibration_required = board.boolean("calibration_required", false);

  ConfigTable fw = root.table("firmware");
  b.firmware_scenario = relative_to(file, required_string(fw, "scenario"));

  ConfigTable spi = root.table("spi");
  b.spi_speed_hz = static_cast<std::uint32_t>(spi.integer("speed_hz", b.spi_speed_hz, 100'000, 24'000'000));
  b.spi_mode = static_cast<std::uint8_t>(spi.integer("mode", b.spi_mode, 0, 3));
  for (int cs = 0; cs < drivers::reference_board::kSlots; ++cs)
    b.spi[static_cast<std::size_t>(cs)] = required_string(spi, "cs" + std::to_string(cs));

  ConfigTable irq = root.table("irq");
  const std::string irq_chip = irq.string("chip", "gpiochip0");
  for (int i = 0; i < drivers::reference_board::kSlots; ++i) {
    const std::string key = "line" + std::to_string(i);
    b.irq[static_cast<std::size_t>(i)] = line_ref(irq, "chip", key, irq_chip);
  }

  ConfigTable gnss = root.table("gnss");
  b.gnss_serial = gnss.string("serial", "");
  b.gnss_baud = static_cast<std::uint32_t>(gnss.integer("baud", b.gnss_baud, 9600, 921600));
  if (gnss.has("pps_line")) b.pps = line_ref(gnss, "pps_chip", "pps_line", irq_chip);
  else (void)gnss.string("pps_chip", "");

  ConfigTable can = root.table("can");
  b.can_interface = can.string("interface", "");
  b.can_restart_ms = static_cast<std::uint32_t>(can.integer("restart_ms", b.can_restart_ms, 10, 60'000));

  ConfigTable wd = root.table("watchdog");
  const std::string kind = wd.string("kind", "none", {"none", "device", "systemd"});
  b.watchdog = kind == "device" ? WatchdogKind::device : kind == "systemd" ? WatchdogKind::systemd : WatchdogKind::none;
  b.watchdog_device = wd.string("device", b.watchdog_device);
  b.watchdog_timeout_ms = static_cast<std::uint32_t>(wd.integer("timeout_ms", b.watchdog_timeout_ms, 20, 600'000));
  b.cycle_budget_us = static_cast<std::uint32_t>(wd.integer("cycle_budget_us", b.cycle_budget_us, 100, 1'000'000));

  ConfigTable rt = root.table("realtime");
  b.realtime_priority = static_cast<int>(rt.integer("priority", b.realtime_priority, 0, 99));

  ConfigTable rec = root.table("recorder");
  const std::string dir = rec.string("dir", "");
  if (!dir.empty()) b.recorder_dir = relative_to(file, dir);
  b.recorder_segment_s = rec.number("segment_s", b.recorder_segment_s, {1, 86400});
  b.recorder_max_total_mb = rec.number("max_total_mb", b.recorder_max_total_mb, {1, 1e7});

  doc.finish();
  return b;
}

}  // namespace hins::platform
