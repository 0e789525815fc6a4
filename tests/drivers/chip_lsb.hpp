#pragma once
// One LSB of each chip at the reference board's settings (docs/board.md), in SI units: the
// resolution the device path is judged against. ICM-42688-P 20-bit FIFO packets: 19-bit gyro
// at ±2000 dps (131.072 LSB/dps), 18-bit accelerometer at ±16 g (8192 LSB/g); ADXL355 at ±8 g
// (64000 LSB/g).
namespace hins::test {

inline constexpr double kStandardGravity = 9.80665;
inline constexpr double kGyroLsb_radps = 3.14159265358979323846 / 180.0 / 131.072;
inline constexpr double kImuAccelLsb_mps2 = kStandardGravity / 8192.0;
inline constexpr double kArmAccelLsb_mps2 = kStandardGravity / 64000.0;

}  // namespace hins::test
