#include "hins/sim/calibrate_command.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <iostream>
#include <numbers>
#include <optional>
#include <sstream>

#include "hins/sim/atomic_output_dir.hpp"
#include "hins/sim/calibration_file.hpp"
#include "hins/sim/calibration_session.hpp"
#include "hins/sim/csv.hpp"
#include "hins/sim/input_error.hpp"
#include "hins/sim/table1_study.hpp"
#include "hins/sim/turntable_log.hpp"
#include "hins/sim/turntable_simulator.hpp"

namespace hins::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct CalibrateArgs {
  enum class Mode { simulate, log, observability, table1, programs, help } mode = Mode::simulate;
  std::vector<std::string> programs;
  std::string log, out;
  std::vector<std::string> sets;
  std::optional<std::uint64_t> seed;
  int runs = 20;
  bool force = false;  // --force: replace --out DIR even if hins-sim did not write it
};

[[noreturn]] void usage(const std::string& problem) {
  throw InputError("calibrate: " + problem + " (hins-sim calibrate --help)");
}

const std::string& value_of(const std::vector<std::string>& args, std::size_t& i) {
  if (i + 1 >= args.size()) usage("option " + args[i] + " needs a value");
  return args[++i];
}

std::uint64_t parse_count(const std::string& option, const std::string& s) {
  std::uint64_t v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size()) usage(option + " " + s + ": expected a non-negative integer");
  return v;
}

CalibrateArgs parse(const std::vector<std::string>& args) {
  CalibrateArgs a;
  bool mode_set = false;
  const auto set_mode = [&](CalibrateArgs::Mode m, const std::string& o) {
    if (mode_set) usage(o + ": only one of --log, --observability, --table1, --programs, --help");
    a.mode = m;
    mode_set = true;
  };
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& o = args[i];
    if (o == "--program") a.programs.push_back(value_of(args, i));
    else if (o == "--out") a.out = value_of(args, i);
    else if (o == "--force") a.force = true;
    else if (o == "--log") { set_mode(CalibrateArgs::Mode::log, o); a.log = value_of(args, i); }
    else if (o == "--observability") set_mode(CalibrateArgs::Mode::observability, o);
    else if (o == "--table1") set_mode(CalibrateArgs::Mode::table1, o);
    else if (o == "--programs") set_mode(CalibrateArgs::Mode::programs, o);
    else if (o == "--help" || o == "-h") set_mode(CalibrateArgs::Mode::help, o);
    else if (o == "--noise-class") a.sets.push_back("module.noise_class=" + value_of(args, i));
    else if (o == "--duration") a.sets.push_back("program.duration_s=" + value_of(args, i));
    else if (o == "--seed") a.seed = parse_count(o, value_of(args, i));
    else if (o == "--runs") a.runs = static_cast<int>(parse_count(o, value_of(args, i)));
    else if (o == "--set") {
      a.sets.push_back(value_of(args, i));
      if (a.sets.back().find('=') == std::string::npos || a.sets.back().front() == '=')
        usage("--set " + a.sets.back() + ": expected key.path=value");
    } else usage("unknown argument '" + o + "'");
  }
  if (a.mode == CalibrateArgs::Mode::help) return a;
  const bool needs_program = a.mode != CalibrateArgs::Mode::table1 && a.mode != CalibrateArgs::Mode::programs;
  if (needs_program && a.programs.size() != 1) usage("give exactly one --program NAME|FILE");
  const bool needs_out = a.mode == CalibrateArgs::Mode::simulate || a.mode == CalibrateArgs::Mode::log;
  if (needs_out && a.out.empty()) usage("--out DIR is missing");
  if (a.mode == CalibrateArgs::Mode::table1 && a.runs < 1) usage("--runs must be at least 1");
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
    case CalibrateArgs::Mode::help:
      std::cout << "usage:" << (calibrate_usage() + 6);
      return 0;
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
