// In lockstep simulation the scheduler's budgets are judged in simulated time with the
// scenario's deterministic cost model: overruns follow from the model alone and repeat exactly.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "hins/sim/commands.hpp"
#include "hins/test/scratch_dir.hpp"

namespace fs = std::filesystem;

namespace {

nlohmann::json run_summary(const std::string& name, std::vector<std::string> sets) {
  const fs::path out = hins::test::scratch_dir("hins_sched_budget_" + name);
  fs::remove_all(out);
  sets.push_back("scenario.duration_s=2");
  hins::sim::RunArgs a{"seed-ideal", out.string(), sets, std::nullopt, false};
  EXPECT_EQ(hins::sim::command_run(a), 0);
  std::ifstream in(out / "summary.json");
  return nlohmann::json::parse(in);
}

TEST(SchedulerBudget, DefaultCostsFitTheCycle) {
  const nlohmann::json s = run_summary("default", {});
  EXPECT_EQ(s["scheduler"]["cycles"], 200);
  EXPECT_EQ(s["scheduler"]["overruns"], 0);
  EXPECT_EQ(s["scheduler"]["task_overruns"], 0);
  EXPECT_EQ(s["heap_allocations_in_loop"], 0);
}

TEST(SchedulerBudget, ACostlyTaskOverrunsItsBudgetAndTheCycleEveryTime) {
  // 9900 us of navigation plus the other tasks' defaults exceed the 10 ms period in every cycle.
  const nlohmann::json s = run_summary("costly", {"sim.task_cost.nav_autonomous_us=9900"});
  EXPECT_EQ(s["scheduler"]["cycles"], 200);
  EXPECT_EQ(s["scheduler"]["overruns"], 200);
  EXPECT_GT(s["scheduler"]["sim_max_cycle_us"].get<int>(), 10000);
  bool found = false;
  for (const auto& t : s["scheduler"]["tasks"]) {
    if (t["name"] != "nav_autonomous") continue;
    found = true;
    EXPECT_EQ(t["overruns"], 200);
    EXPECT_EQ(t["sim_max_us"], 9900);
  }
  EXPECT_TRUE(found);
}

TEST(SchedulerBudget, SimulatedTimingRepeatsExactly) {
  const nlohmann::json a = run_summary("repeat_a", {"sim.task_cost.sense_us=4000"});
  const nlohmann::json b = run_summary("repeat_b", {"sim.task_cost.sense_us=4000"});
  EXPECT_EQ(a["scheduler"]["sim_max_cycle_us"], b["scheduler"]["sim_max_cycle_us"]);
  EXPECT_EQ(a["scheduler"]["sim_mean_cycle_us"], b["scheduler"]["sim_mean_cycle_us"]);
  EXPECT_EQ(a["scheduler"]["tasks"][0]["overruns"], 200);  // sense: 4000 us > 1500 us budget
}

}  // namespace
