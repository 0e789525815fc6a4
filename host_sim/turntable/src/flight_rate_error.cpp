#include "hins/sim/flight_rate_error.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace hins::sim {

FlightRateError flight_abins_rate_error(const TrajectorySpec& trajectory, const SensorSuiteConfig& sensors,
                                        std::uint64_t seed, const abins::AbinsConfig& abins) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  constexpr std::int64_t kCycleUs = 10000;  // the firmware's only cycle
  abins::HybridRateSwitch hybrid;
  const abins::AbinsCheck check = hybrid.init(abins);
  if (!check.ok()) throw std::invalid_argument(std::string("abins: ") + abins::to_string(check.rule));
  TruthGenerator truth(trajectory);
  SensorSuite suite(sensors, seed);
  FlightRateError out;
  double sum = 0, sum_sq = 0;
  std::int64_t n = 0;
  for (std::int64_t k = 1; !truth.done(); ++k) {
    const TruthInterval& iv = truth.next_interval();
    const abins::RateSourceResult r = hybrid.update(suite.measure(iv, k * kCycleUs));
    if (r.source != abins::RateSource::abins) continue;
    const double e = r.omega_b_radps.x() - interval_average(iv, [](const TruthPoint& p) { return p.omega_ib_b_radps.x(); });
    sum += e;
    sum_sq += e * e;
    out.max_dps = std::max(out.max_dps, std::abs(e) / kDeg);
    ++n;
  }
  if (n > 0) {
    out.mean_dps = sum / static_cast<double>(n) / kDeg;
    out.rms_dps = std::sqrt(sum_sq / static_cast<double>(n)) / kDeg;
  }
  out.abins_s = static_cast<double>(n * kCycleUs) * 1e-6;
  return out;
}

}  // namespace hins::sim
