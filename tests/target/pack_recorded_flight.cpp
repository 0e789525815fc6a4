// hins-m7-pack-flight: the host-side pre-conversion of a recorded flight for the mps2-an500
// replay image (platform/cortex-m7/mps2-an500/include/hins/m7/recorded_flight_format.hpp).
// It reads the recording exactly as `hins-sim replay` does (load_scenario, RecordedFlight),
// and writes the firmware configuration and every cycle's inputs as the runner would inject
// them, so the target navigates the same inputs as the host replay.
//   hins-m7-pack-flight --sensors FILE [--gnss FILE] [--alt FILE] --config SCENARIO
//                       [--set key=value ...] [--seed N] --out FLIGHT_FILE
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <iostream>
#include <string>
#include <vector>

#include "hins/m7/recorded_flight_format.hpp"
#include "hins/sim/alignment_survey.hpp"
#include "hins/sim/recorded_flight.hpp"
#include "hins/sim/scenario.hpp"

int main(int argc, char** argv) {
  using namespace hins;
  std::string sensors, gnss, alt, config, out;
  std::vector<std::string> sets;
  std::optional<std::uint64_t> seed;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string o = argv[i], v = argv[i + 1];
    if (o == "--sensors") sensors = v;
    else if (o == "--gnss") gnss = v;
    else if (o == "--alt") alt = v;
    else if (o == "--config") config = v;
    else if (o == "--set") sets.push_back(v);
    else if (o == "--out") out = v;
    else if (o == "--seed") seed = std::stoull(v);
    else {
      std::cerr << "hins-m7-pack-flight: unknown argument " << o << "\n";
      return 2;
    }
  }
  if (sensors.empty() || config.empty() || out.empty()) {
    std::cerr << "usage: hins-m7-pack-flight --sensors FILE [--gnss FILE] [--alt FILE] --config SCENARIO"
                 " [--set key=value ...] [--seed N] --out FILE\n";
    return 2;
  }
  try {
    sim::Scenario s = sim::load_scenario(config, sets);
    if (seed) s.seed = *seed;
    // As command_replay: the run navigated with the launcher survey its scenario and seed draw.
    const app::FirmwareConfig firmware =
        sim::surveyed_firmware_config(s.firmware, sim::draw_alignment_survey_error(s.alignment_survey, s.seed));
    sim::RecordingFiles files{sensors, std::nullopt, std::nullopt, std::nullopt};
    if (!gnss.empty()) files.gnss = gnss;
    if (!alt.empty()) files.alt = alt;
    sim::RecordedFlight flight(files, s.firmware.cycle_us);

    std::vector<m7::CycleRecord> records;
    sim::CycleInputs in;
    for (std::int64_t k = 1;; ++k) {  // the tick times of LockstepRunner::run
      const std::int64_t t_us = k * s.firmware.cycle_us;
      in.has_sample = false;
      in.fixes.clear();
      in.alts.clear();
      in.truth.reset();
      in.truth_point.reset();
      if (!flight.next(t_us, in)) break;
      if (in.fixes.size() > m7::kMaxFixesPerRecord || in.alts.size() > m7::kMaxAltsPerRecord) {
        std::cerr << "hins-m7-pack-flight: more than 4 fixes or altimeter samples at t = " << t_us << " us\n";
        return 2;
      }
      m7::CycleRecord r{};
      std::memset(static_cast<void*>(&r), 0, sizeof r);  // padding bytes too: the file is reproducible
      r.t_us = t_us;
      r.has_sample = in.has_sample ? 1 : 0;
      r.sample = in.sample;
      r.fix_count = static_cast<std::uint32_t>(in.fixes.size());
      for (std::size_t i = 0; i < in.fixes.size(); ++i) r.fixes[i] = in.fixes[i];
      r.alt_count = static_cast<std::uint32_t>(in.alts.size());
      for (std::size_t i = 0; i < in.alts.size(); ++i) r.alts[i] = in.alts[i];
      records.push_back(r);
    }
    m7::FlightHeader h{};
    std::memcpy(h.magic, m7::kFlightMagic, sizeof h.magic);
    h.version = m7::kFlightVersion;
    h.config_size = sizeof(app::FirmwareConfig);
    h.record_size = sizeof(m7::CycleRecord);
    h.cycle_us = s.firmware.cycle_us;
    h.cycles = records.size();
    std::ofstream f(out, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(&h), sizeof h);
    f.write(reinterpret_cast<const char*>(&firmware), sizeof firmware);
    f.write(reinterpret_cast<const char*>(records.data()), static_cast<std::streamsize>(records.size() * sizeof(m7::CycleRecord)));
    if (!f) {
      std::cerr << "hins-m7-pack-flight: cannot write " << out << "\n";
      return 2;
    }
    std::cout << "hins-m7-pack-flight: " << records.size() << " cycles, " << sizeof h + sizeof firmware + records.size() * sizeof(m7::CycleRecord)
              << " bytes -> " << out << "\n";
  } catch (const std::exception& e) {
    std::cerr << "hins-m7-pack-flight: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
