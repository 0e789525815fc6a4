#include "hins/sim/tlm_cli.hpp"

#include <atomic>
#include <charconv>
#include <chrono>
#include <csignal>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "hins/sim/candump.hpp"
#include "hins/sim/command_line.hpp"
#include "hins/sim/csv.hpp"
#include "hins/sim/dbc_text.hpp"
#include "hins/sim/input_error.hpp"
#include "hins/sim/output_error.hpp"
#include "hins/sim/socketcan_reader.hpp"
#include "hins/sim/solution_assembler.hpp"
#include "hins/sim/status_screen.hpp"
#include "hins/telemetry/command.hpp"

namespace hins::sim {
namespace {

constexpr const char* kUsage =
    "usage: hins-tlm [--csv FILE] [--once] LOG        decode a candump log ('-': standard input)\n"
    "       hins-tlm [--csv FILE] [--once] [--duration S] -i IFACE   decode live from SocketCAN\n"
    "       hins-tlm --print-dbc | --print-frame-table\n"
    "       hins-tlm --command start_alignment|reset|set_mode SEQ [ARG]   print a command frame for cansend\n"
    "  --csv FILE   write the selected solution, one row per cycle (columns as nav logs, then more)\n"
    "  --once       print the status once at the end instead of refreshing the screen\n"
    "  --duration S live: stop after S seconds (default: until interrupted; with --once: 1 s)\n"
    "  --command    ARG defaults to 0, for reset to its key 0x52534554; SEQ 0..255 (docs/telemetry.md)\n";

std::atomic<bool> g_interrupted{false};
extern "C" void on_sigint(int) { g_interrupted = true; }

struct Options {
  std::string log, iface, csv;
  bool once = false;
  std::optional<double> duration_s;
  bool print_dbc = false, print_frame_table = false;
  std::vector<std::string> command;  // --command NAME SEQ [ARG]
};

Options parse(const std::vector<std::string>& args) {
  Options o;
  CLI::App app("Decodes hins CAN telemetry (docs/telemetry.md) from a candump log or live from SocketCAN.", "hins-tlm");
  app.footer(kUsage);
  app.add_option("LOG", o.log, "candump log to decode ('-': standard input)");
  app.add_option("-i,--iface", o.iface, "decode live from this SocketCAN interface");
  app.add_option("--csv", o.csv, "write the selected solution, one row per cycle");
  app.add_flag("--once", o.once, "print the status once at the end instead of refreshing the screen");
  double duration = 0;
  CLI::Option* dur = app.add_option("--duration", duration, "live: stop after S seconds")->check(positive_number_validator());
  CLI::Option* dbc = app.add_flag("--print-dbc", o.print_dbc, "print the DBC file of the telemetry");
  CLI::Option* table = app.add_flag("--print-frame-table", o.print_frame_table, "print the frame table (Markdown)");
  CLI::Option* command =
      app.add_option("--command", o.command, "NAME SEQ [ARG]: print a command frame for cansend")->expected(2, 3);
  for (CLI::Option* a : {dbc, table, command})
    for (CLI::Option* b : {dbc, table, command})
      if (a != b) a->excludes(b);
  parse_command_line(app, "hins-tlm", args);
  if (dur->count()) o.duration_s = duration;
  if (o.print_dbc || o.print_frame_table || !o.command.empty()) return o;
  if (o.log.empty() == o.iface.empty()) throw UsageError("hins-tlm: give one candump log or one interface (-i)");
  return o;
}

// A decimal or 0x-hexadecimal number not above max.
std::uint64_t parse_number(const std::string& what, const std::string& text, std::uint64_t max) {
  const bool hex = text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X');
  const char* first = text.data() + (hex ? 2 : 0);
  std::uint64_t v = 0;
  const auto [p, ec] = std::from_chars(first, text.data() + text.size(), v, hex ? 16 : 10);
  if (text.empty() || ec != std::errc() || p != text.data() + text.size() || v > max)
    throw UsageError("hins-tlm: " + what + " " + text + ": expected a number 0.." + std::to_string(max));
  return v;
}

// --command NAME SEQ [ARG]: the COMMAND frame as cansend takes it (ID#DATA).
std::string command_frame(const std::vector<std::string>& args) {
  std::optional<telemetry::CommandCode> code;
  for (const auto c : {telemetry::CommandCode::start_alignment, telemetry::CommandCode::reset,
                       telemetry::CommandCode::set_mode})
    if (args[0] == telemetry::to_string(c)) code = c;
  if (!code) throw UsageError("hins-tlm: --command " + args[0] + ": expected start_alignment, reset or set_mode");
  telemetry::Command c{*code, static_cast<std::uint8_t>(parse_number("SEQ", args[1], 255)),
                       *code == telemetry::CommandCode::reset ? telemetry::kResetKey : 0u};
  if (args.size() == 3) c.argument = static_cast<std::uint32_t>(parse_number("ARG", args[2], 0xFFFFFFFFu));
  return format_cansend_frame(telemetry::encode_command(c));
}

// Feeds records to the monitor, the assembler and the CSV, and keeps the screen up to date.
class Session {
 public:
  Session(const Options& o, std::ostream& out, bool refresh)
      : out_(out), refresh_(refresh && !o.once), source_(o.iface.empty() ? o.log : o.iface + " (live)") {
    if (!o.csv.empty())
      csv_ = std::make_unique<CsvWriter>(o.csv, solution_csv_columns(),
                                         std::vector<std::string>{"hins-tlm: selected solution decoded from " + source_});
  }

  void feed(const CandumpRecord& r) {
    if (r.kind != CandumpKind::data) {
      monitor_.feed_foreign(r.time_us);
    } else {
      assembler_.add(r.time_us, monitor_.feed(r.time_us, r.frame), rows_);
      write_rows();
    }
    if (!refresh_) {
      for (; printed_events_ < monitor_.events().size(); ++printed_events_) {
        const LinkEvent& e = monitor_.events()[printed_events_];
        out_ << format_time(e.t_us) << ' ' << e.text << '\n';
      }
    }
    const auto now = std::chrono::steady_clock::now();
    if (refresh_ && now - last_draw_ > std::chrono::milliseconds(100)) {
      draw(monitor_.last_rx_us());
      last_draw_ = now;
    }
  }

  void idle(hal::TimeUs now_us) {
    if (refresh_ && std::chrono::steady_clock::now() - last_draw_ > std::chrono::milliseconds(100)) {
      draw(now_us);
      last_draw_ = std::chrono::steady_clock::now();
    }
  }

  void finish(hal::TimeUs now_us) {
    assembler_.finish(rows_);
    write_rows();
    if (csv_) csv_->close();
    draw(now_us);
  }

 private:
  static std::string format_time(hal::TimeUs t) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6f", static_cast<double>(t) * 1e-6);
    return b;
  }
  void write_rows() {
    for (const SolutionRow& row : rows_)
      if (csv_) csv_->row_with_text(row.values, row.source);
    rows_.clear();
  }
  void draw(hal::TimeUs now_us) {
    const std::string screen = render_status(monitor_, {source_, now_us, 6});
    if (refresh_) out_ << "\x1b[H\x1b[2J";
    out_ << screen << std::flush;
  }

  std::ostream& out_;
  bool refresh_;
  std::string source_;
  TelemetryMonitor monitor_;
  SolutionAssembler assembler_;
  std::vector<SolutionRow> rows_;
  std::unique_ptr<CsvWriter> csv_;
  std::size_t printed_events_ = 0;
  std::chrono::steady_clock::time_point last_draw_{};
};

hal::TimeUs wall_us() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

void run_log(const Options& o, std::istream& in, std::ostream& out, bool refresh) {
  std::ifstream file;
  std::istream* src = &in;
  if (o.log != "-") {
    file.open(o.log);
    if (!file) throw InputError("cannot read " + o.log);
    src = &file;
  }
  Session session(o, out, refresh);
  CandumpReader reader(*src, o.log == "-" ? "<stdin>" : o.log);
  CandumpRecord r;
  hal::TimeUs last = 0;
  while (reader.next(r)) {
    session.feed(r);
    last = std::max(last, r.time_us);
  }
  session.finish(last);
}

void run_live(const Options& o, std::ostream& out, bool refresh) {
  SocketCanReader reader(o.iface);
  Session session(o, out, refresh);
  const double duration = o.duration_s.value_or(o.once ? 1.0 : 0.0);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(duration);
  g_interrupted = false;
  auto previous = std::signal(SIGINT, on_sigint);
  CandumpRecord r;
  while (!g_interrupted && (duration == 0 || std::chrono::steady_clock::now() < end)) {
    if (reader.read(r, 50)) session.feed(r);
    else session.idle(wall_us());
  }
  std::signal(SIGINT, previous);
  session.finish(wall_us());
}

}  // namespace

int run_tlm(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err,
            bool refresh_screen) {
  try {
    const Options o = parse(args);
    if (o.print_dbc) {
      out << dbc_text();
      return 0;
    }
    if (o.print_frame_table) {
      out << frame_table_markdown();
      return 0;
    }
    if (!o.command.empty()) {
      out << command_frame(o.command) << '\n';
      return 0;
    }
    if (o.iface.empty()) run_log(o, in, out, refresh_screen);
    else run_live(o, out, refresh_screen);
    return 0;
  } catch (const HelpRequested& h) {
    out << h.what();
    return 0;
  } catch (const UsageError& e) {
    err << e.what() << " (hins-tlm --help)\n";
    return 2;
  } catch (const InputError& e) {  // bad input: 2, as for hins-sim
    err << "hins-tlm: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {  // output, devices, anything unexpected: a runtime failure
    err << "hins-tlm: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace hins::sim
