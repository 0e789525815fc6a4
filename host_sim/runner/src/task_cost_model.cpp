#include "hins/sim/task_cost_model.hpp"

namespace hins::sim {

std::uint32_t default_task_cost_us(const std::string& task) {
  // Placeholders until the Cortex-M7 issue measures the tasks on the target; chosen from the
  // host benchmarks scaled by a conservative 20x for a 400 MHz Cortex-M7 with double FPU.
  if (task == "sense") return 100;
  if (task == "nav_autonomous") return 200;
  if (task == "aiding") return 20;
  if (task == "alignment") return 10;
  // 19-state covariance propagation, 3.9 us on the host (BM_FusionPropagate), + its strapdown.
  if (task == "nav_corrected") return 150;
  if (task == "modes") return 10;
  if (task == "publish") return 40;
  if (task == "telemetry") return 60;
  return 50;
}

std::uint32_t TaskCostModel::cost_of(const char* task_name) const {
  const auto it = cost_us.find(task_name);
  return it == cost_us.end() ? default_us : it->second;
}

void CostModelObserver::bind(const sched::CyclicExecutive& executive) {
  cost_by_index_.clear();
  for (std::size_t i = 0; i < executive.size(); ++i) cost_by_index_.push_back(model_.cost_of(executive.task(i).name));
  host_.assign(executive.size(), HostTaskTime{});
}

void CostModelObserver::on_task_begin(std::size_t) { began_ = std::chrono::steady_clock::now(); }

void CostModelObserver::on_task_end(std::size_t index) {
  const auto end = std::chrono::steady_clock::now();
  HostTaskTime& h = host_.at(index);
  h.last_us = std::chrono::duration<double, std::micro>(end - began_).count();
  h.max_us = std::max(h.max_us, h.last_us);
  h.total_us += h.last_us;
  ++h.runs;
  clock_.advance_by(cost_by_index_.at(index));
}

}  // namespace hins::sim
