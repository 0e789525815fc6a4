#pragma once
// The device path of the sensor-source seam: the reference board's seven chips, drained once
// per cycle, time-tagged from their watermark edges on the one firmware clock, compensated for
// their filter delays and integrated into one CycleSample (the sensors.csv row).
#include <array>
#include <cstdint>

#include "hins/drivers/adxl35x.hpp"
#include "hins/drivers/chip_status.hpp"
#include "hins/drivers/icm42688.hpp"
#include "hins/drivers/reference_board.hpp"
#include "hins/hal/clock.hpp"
#include "hins/hal/gpio.hpp"
#include "hins/hal/spi.hpp"
#include "hins/sensing/chip_front_end.hpp"
#include "hins/sensing/cycle_sample.hpp"

namespace hins::drivers {

class ReferenceBoardSampleSource final : public sensing::CycleSampleSource {
 public:
  static constexpr int kSlots = reference_board::kSlots;
  using StartReport = BoardStartReport<kSlots>;

  struct Bus {
    std::array<hal::SpiDevice*, kSlots> spi{};  // by chip-select index (board file)
    std::array<hal::GpioInput*, kSlots> irq{};  // by data-ready line index (board file)
    const hal::MonotonicClock* clock = nullptr;
  };

  ReferenceBoardSampleSource(const Bus& bus, const reference_board::Config& cfg);

  // Brings every chip up (reset, identify, configure) and, for the built-in test at rest, runs
  // the self-tests; then starts all FIFOs together. A chip that fails is named in the report
  // and left out (its channels are flagged missing every cycle).
  const StartReport& start(bool run_self_tests);
  bool read(std::int64_t cycle_end_us, sensing::CycleSample& out) override;

  const ChipStatus& status(int slot) const { return slots_[slot].status; }
  const StartReport& start_report() const { return report_; }

 private:
  enum class State : std::uint8_t { off, warming, running };
  struct Slot;
  class FrontEndSink final : public ImuSampleSink, public AccelSampleSink {
   public:
    explicit FrontEndSink(Slot& s) : slot_(s) {}
    void take(const ImuSample& s) override;
    void take(const AccelSample& s) override;

   private:
    Slot& slot_;
  };
  struct Slot {
    sensing::ChipFrontEnd front;
    ChipStatus status;
    State state = State::off;
    bool needs_restart = false;
    std::int64_t warm_until_us = 0;
    std::uint32_t counted_missing_edges = 0;
    std::uint32_t counted_timeline_restarts = 0;
  };

  void service(int slot, std::int64_t now_us);
  bool drain(int slot);
  void take_edges(int slot);
  void restart_stream(int slot);
  bool window(int slot, std::int64_t from_us, std::int64_t to_us, double* out, std::uint8_t& saturated_axes);
  hal::GpioInput& irq(int slot) const { return *bus_.irq[reference_board::kChips[slot].irq_line]; }

  Bus bus_;
  reference_board::Config cfg_;
  Icm42688 imu_;
  std::array<Adxl35x, 6> accel_;
  std::array<Slot, kSlots> slots_;
  StartReport report_{};
  std::uint32_t cycles_ = 0;
  std::int64_t serviced_us_ = 0;  // when the chips were last drained
};

}  // namespace hins::drivers
