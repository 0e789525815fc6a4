#pragma once
// The sensor-source seam: one SI sample per channel per 10 ms cycle, exactly the `sensors.csv`
// row. Every value is the AVERAGE over the interval (t_us - dt_us, t_us] (increment / dt, as an
// integrating IMU outputs), never a point sample: at 360 deg/s half a sample is 1.8 deg of roll
// (HIGH-SPIN-NOTES item 1). Below this type the samples come either from the drivers (device
// path) or are injected exactly (error-free runs, replay); above it the firmware is the same.
#include <array>
#include <cstdint>

#include <Eigen/Core>

namespace hins::sensing {

inline constexpr int kRedundantChannels = 9;   // a1..a9 of the seed's nine-accelerometer block
inline constexpr int kChipAxes = 18;           // b1..b18: every axis of the six accelerometer chips

struct CycleSample {
  std::int64_t t_us = 0;    // end of the averaging interval on the firmware clock
  std::int64_t dt_us = 0;   // interval length (10000 at 100 Hz)
  Eigen::Vector3d gyro_radps = Eigen::Vector3d::Zero();  // ω_ib, body FRD
  Eigen::Vector3d acc_mps2 = Eigen::Vector3d::Zero();    // specific force of the IMU triad, body FRD
  std::array<double, kRedundantChannels> a_mps2{};       // along each channel's configured axis e_i
  bool has_chip_axes = false;
  std::array<double, kChipAxes> b_mps2{};                // optional raw chip axes
  // Health: a bit per source (see SampleHealth); 0 means every source delivered a full interval.
  std::uint32_t health = 0;
  // Which channels clipped: a bit per channel (saturated_channel, saturated_gyro, saturated_acc),
  // set when a chip sample inside the interval was at full scale. A saturated interval average
  // is biased toward zero exactly where a spinning body's lateral force peaks, so consumers
  // drop the channel, not the cycle (docs/roll-correction.md, docs/abins.md).
  std::uint32_t saturated = 0;
};

enum SampleHealth : std::uint32_t {
  kImuMissing = 1u << 0,          // no gyro/accel data for the interval
  kRedundantMissing = 1u << 1,    // at least one redundant channel has no data
  kImuSaturated = 1u << 2,        // some IMU axis clipped (saturated says which)
  kRedundantSaturated = 1u << 3,  // some channel a1..a9 clipped (saturated says which)
  // Not measured: the firmware bridged an interval no source could deliver (missed ticks past
  // what the FIFOs hold, dropped samples) by interpolating between the samples on either side
  // (docs/navigation.md, "Missed ticks and missing samples"). Never set by a source.
  kInterpolated = 1u << 4,
};

// Bits of CycleSample::saturated: a1..a9 at 0..8, the IMU gyro body x,y,z at 16..18 and its
// accelerometer body x,y,z at 19..21.
constexpr std::uint32_t saturated_channel(int i) { return 1u << i; }  // a(i+1), i = 0..8
constexpr std::uint32_t saturated_gyro(int axis) { return 1u << (16 + axis); }
constexpr std::uint32_t saturated_acc(int axis) { return 1u << (19 + axis); }
inline constexpr std::uint32_t kSaturatedRedundantMask = (1u << kRedundantChannels) - 1u;
inline constexpr std::uint32_t kSaturatedImuMask = 0x3Fu << 16;

// The channels to treat as clipped: CycleSample::saturated, and every channel of a source whose
// block flag is set without a channel bit (a producer that knows only the block, e.g. a test
// or an external source): not knowing which, all are suspect.
constexpr std::uint32_t saturated_channels(const CycleSample& s) {
  std::uint32_t m = s.saturated;
  if ((s.health & kImuSaturated) && !(m & kSaturatedImuMask)) m |= kSaturatedImuMask;
  if ((s.health & kRedundantSaturated) && !(m & kSaturatedRedundantMask)) m |= kSaturatedRedundantMask;
  return m;
}

// Whatever produces the per-cycle sample: the driver chain on a board, a device-model chain in
// simulation, or an exact injector/replayer. Called once per cycle by the sensing task.
class CycleSampleSource {
 public:
  virtual ~CycleSampleSource() = default;
  // Fills out with the sample for the interval ending at cycle_end_us. Returns false when no
  // sample exists for this cycle (the firmware then flags the cycle and does not integrate).
  // After missed ticks the firmware asks for every missed cycle's interval in turn, oldest
  // first, before the current one: a source backed by FIFOs delivers them from its backlog.
  virtual bool read(std::int64_t cycle_end_us, CycleSample& out) = 0;
};

}  // namespace hins::sensing
