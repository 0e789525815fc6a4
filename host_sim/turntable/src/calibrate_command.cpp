#include "hins/sim/calibrate_command.hpp"

#include <cmath>
#include <fstream>
#include <iostream>
#include <numbers>
#include <optional>
#include <sstream>

#include "hins/sim/atomic_output_dir.hpp"
#include "hins/sim/calibration_file.hpp"
#include "hins/sim/calibration_session.hpp"
#include "hins/sim/command_line.hpp"
#include "hins/sim/csv.hpp"
#include "hins/sim/input_error.hpp"
#include "hins/sim/table1_study.hpp"
#include "hins/sim/turntable_log.hpp"
#include "hins/sim/turntable_simulator.hpp"

namespace hins::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct CalibrateArgs {
  enum class Mode { simulate, log, observability, table1, programs } mode = Mode::simulate;
  std::vector<std::string> programs;
  std::string log, out;
  std::vector<std::string> sets;
  std::optional<std::uint64_t> seed;
  int runs = 20;
  bool force = false;  // --force: replace --out DIR even if hins-sim did not write it
};

[[noreturn]] void usage(const std::string& problem) { throw UsageError("calibrate: " + problem); }

CalibrateArgs parse(const std::vector<std::string>& args) {
  CalibrateArgs a;
  CLI::App app("Turntable calibration of the accelerometer block (docs/calibration.md).", "hins-sim calibrate");
  app.footer(std::string("Forms:\n") + calibrate_usage());
  app.add_option("--program", a.programs, "motion program: a built-in name (--programs) or a TOML file")
      ->allow_extra_args(false);
  app.add_option("--out", a.out, "output folder: replaced only if empty or an earlier hins-sim output");
  app.add_flag("--force", a.force, "replace --out DIR even if hins-sim did not write it");
  CLI::Option* log = app.add_option("--log", a.log, "calibrate a recorded turntable log instead of a simulation");
  bool observability_on = false, table1_on = false, programs_on = false;
  CLI::Option* observability = app.add_flag("--observability", observability_on,
                                            "print what the program would determine, to which 1-sigma");
  CLI::Option* table1 = app.add_flag("--table1", table1_on, "the seed's Table 1 beside a Monte-Carlo of each program");
  CLI::Option* programs = app.add_flag("--programs", programs_on, "list the built-in motion programs");
  std::string noise_class, duration;
  CLI::Option* noise = app.add_option("--noise-class", noise_class, "accelerometer noise class")
                           ->check(CLI::IsMember({"low", "medium", "high", "board"}));
  CLI::Option* dur = app.add_option("--duration", duration, "program duration, s (program.duration_s)");
  std::uint64_t seed = 0, runs = 20;
  CLI::Option* seed_opt = app.add_option("--seed", seed, "seed of the simulation (first seed of --table1)")
                                 ->check(whole_number_validator());
  app.add_option("--runs", runs, "--table1: seeded runs per class and program")->check(whole_number_validator())
      ->check(CLI::Range(1, 100000));
  app.add_option("--set", a.sets, "override a program key (repeatable)")
      ->check(key_value_validator())
      ->allow_extra_args(false);
  const std::vector<CLI::Option*> modes{log, observability, table1, programs};
  for (CLI::Option* m : modes)
    for (CLI::Option* n : modes)
      if (m != n) m->excludes(n);
  parse_command_line(app, "calibrate", args);
  if (log->count()) a.mode = CalibrateArgs::Mode::log;
  if (observability->count()) a.mode = CalibrateArgs::Mode::observability;
  if (table1->count()) a.mode = CalibrateArgs::Mode::table1;
  if (programs->count()) a.mode = CalibrateArgs::Mode::programs;
  if (noise->count()) a.sets.insert(a.sets.begin(), "module.noise_class=" + noise_class);
  if (dur->count()) a.sets.insert(a.sets.begin(), "program.duration_s=" + duration);
  if (seed_opt->count()) a.seed = seed;
  a.runs = static_cast<int>(runs);
  const bool needs_program = a.mode != CalibrateArgs::Mode::table1 && a.mode != CalibrateArgs::Mode::programs;
  if (needs_program && a.programs.size() != 1) usage("give exactly one --program NAME|FILE");
  const bool needs_out = a.mode == CalibrateArgs::Mode::simulate || a.mode == CalibrateArgs::Mode::log;
  if (needs_out && a.out.empty()) usage("--out DIR is missing");
  return a;
}

std::string sci(double v) {
  std::ostringstream s;
  s.precision(2);
  s << std::scientific << v;
  return s.str();
}

void print_observability(const TurntableSetup& setup, const ProgramObservability& o, std::ostream& out) {
  out << "program '" << setup.program.name << "', " << setup.program.duration_s << " s, accelerometer noise "
      << sci(channel_noise_sd(setup, 0)) << " m/s² per sample: predicted 1-sigma (unseen marked *)\n";
  out << "channel   drho_x_m  drho_y_m  drho_z_m  dlambda_deg dmu_deg   bias      scale     temp_coeff\n";
  for (int c = 0; c < o.channels; ++c) {
    out << calib::channel_name(c) << std::string(8 - std::string(calib::channel_name(c)).size(), ' ');
    for (int p = 0; p < calib::kParamCount; ++p) {
      const double v = o.reports[c].posterior_sd[p] / (p == calib::kDlambda || p == calib::kDmu ? kDeg : 1.0);
      const bool unseen = o.reports[c].unseen & calib::param_bit(p);
      out << "  " << (v == 0 ? std::string("   -    ") : sci(v)) << (unseen ? "*" : " ");
    }
    out << "\n";
  }
}

std::vector<std::string> convergence_columns(bool with_truth) {
  std::vector<std::string> c{"elapsed_s", "drho_x_m", "drho_y_m", "drho_z_m", "dlambda_deg", "dmu_deg", "bias", "scale_ppm", "temp_coeff",
                             "sd_drho_x_m", "sd_drho_y_m", "sd_drho_z_m", "sd_dlambda_deg", "sd_dmu_deg", "sd_bias",
                             "sd_scale_ppm", "sd_temp_coeff"};
  if (with_truth) c.insert(c.end(), {"err_drho_m", "err_alpha_deg"});
  c.push_back("channel");
  return c;
}

void write_convergence(const std::filesystem::path& file, const CalibrationOutcome& o,
                       const calib::ModuleCalibration* truth) {
  CsvWriter w(file, convergence_columns(truth != nullptr),
              {"hins-sim calibrate: estimates and 1-sigma of every channel at each report time (docs/calibration.md)",
               "bias and temp_coeff in m/s^2 (gyro_*: rad/s), per K for temp_coeff"});
  const calib::ParamVector file_unit =
      (calib::ParamVector() << 1, 1, 1, kDeg, kDeg, 1, 1e-6, 1).finished();
  std::vector<double> row;
  for (const ConvergenceRow& h : o.history) {
    row.assign({h.t_s});
    for (int p = 0; p < calib::kParamCount; ++p) row.push_back(h.value[p] / file_unit[p]);
    for (int p = 0; p < calib::kParamCount; ++p) row.push_back(h.sd[p] / file_unit[p]);
    if (truth) {
      const calib::ParamVector& x = truth->channels[h.channel].value;
      row.push_back((h.value.head<3>() - x.head<3>()).norm());
      row.push_back(std::hypot(h.value[calib::kDlambda] - x[calib::kDlambda], h.value[calib::kDmu] - x[calib::kDmu]) / kDeg);
    }
    w.row_with_text(row, calib::channel_name(h.channel));
  }
  w.close();
}

void print_result(const calib::ModuleCalibration& r, const calib::ModuleCalibration* truth, std::ostream& out) {
  out << "channel   |drho| m   Δα deg     bias        sd(drho) m  sd(α) deg" << (truth ? "   err(drho) m err(α) deg" : "") << "\n";
  for (int c = 0; c < (r.has_imu ? calib::kCalibratedChannels : calib::kRedundant); ++c) {
    const calib::ParamVector& x = r.channels[c].value;
    const calib::ParamVector& sd = r.channels[c].sd;
    out << calib::channel_name(c) << std::string(8 - std::string(calib::channel_name(c)).size(), ' ') << "  "
        << sci(x.head<3>().norm()) << "  " << sci(std::hypot(x[calib::kDlambda], x[calib::kDmu]) / kDeg) << "  "
        << sci(x[calib::kBias]) << "  " << sci(sd.head<3>().norm()) << "  "
        << sci(std::hypot(sd[calib::kDlambda], sd[calib::kDmu]) / kDeg);
    if (truth) {
      const calib::ParamVector& t = truth->channels[c].value;
      out << "  " << sci((x.head<3>() - t.head<3>()).norm()) << "  "
          << sci(std::hypot(x[calib::kDlambda] - t[calib::kDlambda], x[calib::kDmu] - t[calib::kDmu]) / kDeg);
    }
    out << "\n";
  }
}

int calibrate_and_write(const TurntableSetup& setup, const std::vector<TurntableRecord>& records, const CalibrateArgs& a,
                        const TurntableSimulator* sim) {
  const CalibrationOutcome o = calibrate_records(setup, records);
  if (o.failed_channel >= 0) throw InputError("calibrate: " + o.failure());
  AtomicOutputDir out(a.out, a.force ? ReplacePolicy::force : ReplacePolicy::own_output_only);
  const std::string source = sim ? "simulation, seed " + std::to_string(setup.seed) : "log " + a.log;
  const CalibrationFileInfo info{utc_now_iso8601(), setup.program.name, source,
                                 setup.module.block.nominal.channels[0].rho_b_m.norm()};
  if (sim) {
    write_turntable_log(out.path() / "turntable.csv", records,
                        {"hins-sim calibrate: turntable log of program '" + setup.program.name + "', seed " +
                             std::to_string(setup.seed) + ", noise class " + setup.module.noise_class,
                         "angles/rates: encoders at t (outer = yaw about down, middle = pitch, inner = roll); "
                         "a1..a9, gyro, acc: averages over (t - dt, t]"});
    CalibrationFileInfo truth_info = info;
    truth_info.source = "TRUE errors of the simulation, seed " + std::to_string(setup.seed);
    write_calibration_file(out.path() / "truth.toml", sim->truth(), truth_info);
  }
  write_calibration_file(out.path() / "calibration.toml", o.result, info);
  write_convergence(out.path() / "convergence.csv", o, sim ? &sim->truth() : nullptr);
  out.commit();
  std::cout << "calibrated " << records.size() - 1 << " samples of program '" << setup.program.name << "' into "
            << a.out << "\n";
  print_result(o.result, sim ? &sim->truth() : nullptr, std::cout);
  return 0;
}

}  // namespace

const char* calibrate_usage() {
  return "       hins-sim calibrate --program NAME|FILE --out DIR [--force] [--noise-class low|medium|high|board]\n"
         "                          [--seed N] [--duration S] [--set key=value ...]\n"
         "       hins-sim calibrate --log TURNTABLE.csv --program NAME|FILE --out DIR [--set key=value ...]\n"
         "       hins-sim calibrate --observability --program NAME|FILE [--noise-class C] [--duration S] [--set ...]\n"
         "       hins-sim calibrate --table1 [--runs N] [--seed N] [--program NAME|FILE ...] [--out DIR]\n"
         "       hins-sim calibrate --programs   (lists the built-in motion programs)\n";
}

int command_calibrate(const std::vector<std::string>& args) {
  const CalibrateArgs a = parse(args);
  switch (a.mode) {
    case CalibrateArgs::Mode::programs:
      for (const auto& [name, description] : list_programs()) std::cout << name << "  " << description << "\n";
      return 0;
    case CalibrateArgs::Mode::table1: {
      const std::vector<std::string> programs = a.programs.empty() ? std::vector<std::string>{"seed-simple", "tumble"} : a.programs;
      std::vector<std::vector<Table1Result>> results;
      for (const std::string& p : programs)
        results.push_back(run_table1(p, a.runs, a.seed.value_or(1), a.sets, results.empty() ? nullptr : &results.front()));
      const std::string table = format_table1(results);
      std::cout << table;
      if (!a.out.empty()) {
        AtomicOutputDir out(a.out, a.force ? ReplacePolicy::force : ReplacePolicy::own_output_only);
        std::ofstream f(out.path() / "table1.md");
        f << "Table 1 (seed) beside " << a.runs << " seeded runs per class and program (hins-sim calibrate --table1)\n\n"
          << table;
        f.close();
        out.commit();
      }
      return 0;
    }
    default: break;
  }
  TurntableSetup setup = load_turntable_setup(a.programs.front(), a.sets);
  if (a.seed) setup.seed = *a.seed;
  if (a.mode == CalibrateArgs::Mode::log) return calibrate_and_write(setup, read_turntable_log(a.log), a, nullptr);
  const ProgramObservability obs = assess_program(setup);
  if (a.mode == CalibrateArgs::Mode::observability) {
    print_observability(setup, obs, std::cout);
    if (!obs.refusal.empty()) std::cout << obs.refusal << "\n";
    return 0;
  }
  if (!obs.refusal.empty()) throw InputError(setup.file.string() + ": " + obs.refusal);
  TurntableSimulator sim(setup);
  return calibrate_and_write(setup, sim.record(), a, &sim);
}

}  // namespace hins::sim
