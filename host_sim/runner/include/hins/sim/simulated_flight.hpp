#pragma once
// A simulated flight: the truth generator and the sensor models produce each cycle's inputs.
#include <memory>

#include "hins/sim/lockstep_runner.hpp"
#include "hins/sim/motion_signal.hpp"
#include "hins/sim/scenario.hpp"

namespace hins::sim {

// The truth as the chip models sample it, at their own clocks' instants. Instants are clamped
// to the truth's latest interval: the models may run a few microseconds past the tick while the
// drivers busy-wait, and before the first interval the body is at its start state.
class TruthMotionSignal final : public MotionSignal {
 public:
  explicit TruthMotionSignal(const TruthGenerator& truth) : truth_(truth) {}
  void at(double t_s, Eigen::Vector3d& omega_ib_b, Eigen::Vector3d& domega_b, Eigen::Vector3d& f_O_b) const override;
  void set_interval(double t_begin_s, double t_end_s) { begin_s_ = t_begin_s; end_s_ = t_end_s; started_ = true; }

 private:
  const TruthGenerator& truth_;
  bool started_ = false;
  double begin_s_ = 0, end_s_ = 0;
};

class SimulatedFlight final : public CycleInputProvider {
 public:
  explicit SimulatedFlight(const Scenario& s);
  ~SimulatedFlight() override;
  bool next(std::int64_t t_us, CycleInputs& in) override;
  double distance_m() const override { return distance_m_; }
  // On the device path: the simulated board the firmware's drivers read.
  std::optional<DeviceBoardSetup> device_setup();
  // On the GNSS byte path: the simulated receiver the firmware's driver reads.
  std::optional<GnssReceiverSetup> gnss_receiver_setup();

 private:
  TruthGenerator truth_;
  SensorSuite sensors_;
  TruthMotionSignal motion_;
  std::unique_ptr<SimulatedBoard> board_;
  drivers::reference_board::Config board_config_;
  std::unique_ptr<SimulatedGnssReceiver> receiver_;
  bool use_pps_ = true;
  TruthPoint last_;
  double distance_m_ = 0;
  TimingFaultSettings faults_;
  std::int64_t cycle_us_ = 10000;
};

NavRow truth_row(const TruthPoint& p);

}  // namespace hins::sim
