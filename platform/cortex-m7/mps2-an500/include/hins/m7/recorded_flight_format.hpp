#pragma once
// The recorded flight as the mps2-an500 replay image reads it through semihosting, and the nav
// records it writes back: a compact binary pre-conversion of what `hins-sim replay` reads
// (sensors.csv, gnss.csv, alt.csv and the scenario, docs/file-formats.md), made on the host by
// tests/target/pack_recorded_flight (the replay's own parser and RecordedFlight, so the target
// navigates exactly the inputs the host replay navigates). The structs are copied byte for
// byte: x86-64 and the Cortex-M7 (AAPCS) give these plain-data types the same size and
// alignment, and the header carries the sizes so that a mismatch is refused, not misread.
#include <cstdint>

#include "hins/app/firmware_config.hpp"
#include "hins/sensing/aiding_samples.hpp"
#include "hins/sensing/cycle_sample.hpp"

namespace hins::m7 {

inline constexpr char kFlightMagic[8] = {'H', 'I', 'N', 'S', 'M', '7', 'R', '1'};
inline constexpr std::uint32_t kFlightVersion = 1;
inline constexpr std::uint32_t kMaxFixesPerRecord = 4;  // FirmwareApp::kMaxFixesPerCycle
inline constexpr std::uint32_t kMaxAltsPerRecord = 4;

struct FlightHeader {
  char magic[8];
  std::uint32_t version;
  std::uint32_t config_size;  // sizeof(app::FirmwareConfig); the config follows the header
  std::uint32_t record_size;  // sizeof(CycleRecord)
  std::uint32_t cycle_us;
  std::uint64_t cycles;       // CycleRecords after the config
};

// One cycle's inputs: what RecordedFlight::next() gave the host runner for the tick at t_us.
struct CycleRecord {
  std::int64_t t_us;
  std::uint32_t has_sample;
  std::uint32_t fix_count;
  std::uint32_t alt_count;
  std::uint32_t reserved;
  sensing::CycleSample sample;
  sensing::GnssFix fixes[kMaxFixesPerRecord];
  sensing::AltSample alts[kMaxAltsPerRecord];
};

// What the target writes per cycle (tests/target/compare_nav.py reads it).
struct NavChannelRecord {
  std::uint32_t mode;  // app::ChannelMode
  std::uint32_t reserved;
  double lat_rad, lon_rad, h_m;
  double v_ned_mps[3];
  double euler_rad[3];  // roll, pitch, yaw
};

struct NavRecord {
  std::int64_t t_us;
  std::uint8_t sample_ok;
  std::uint8_t flight_mode;        // modes::FlightMode
  std::uint8_t selected_position;  // app::PositionSource
  std::uint8_t fix_count;          // GNSS fixes that reached the firmware this cycle
  std::uint32_t cycle_ticks;       // run_cycle, timer ticks of 40 ns (= 40 instructions under -icount shift=0)
  std::uint32_t missed_ticks;
  std::uint32_t task_ticks[8];     // each task of the table, in table order (nav_corrected, index 3, has the 1 Hz filter update)
  std::uint32_t reserved;
  NavChannelRecord corrected, autonomous, selected;
};

static_assert(sizeof(FlightHeader) == 32);
static_assert(sizeof(NavChannelRecord) == 80);
static_assert(sizeof(NavRecord) == 296);

}  // namespace hins::m7
