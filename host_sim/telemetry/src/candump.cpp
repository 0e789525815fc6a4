#include "hins/sim/candump.hpp"

#include <charconv>
#include <cstdio>
#include <stdexcept>

#include "hins/sim/input_error.hpp"
#include "hins/sim/output_error.hpp"

namespace hins::sim {
namespace {

constexpr char kHex[] = "0123456789ABCDEF";

[[noreturn]] void bad(std::string_view where, std::string_view line, std::string_view problem) {
  throw InputError(std::string(where) + ": '" + std::string(line) + "': " + std::string(problem) +
                   " (expected '(seconds.micros) iface ID#DATA')");
}

bool hex_digit(char c, std::uint8_t& v) {
  if (c >= '0' && c <= '9') v = static_cast<std::uint8_t>(c - '0');
  else if (c >= 'a' && c <= 'f') v = static_cast<std::uint8_t>(c - 'a' + 10);
  else if (c >= 'A' && c <= 'F') v = static_cast<std::uint8_t>(c - 'A' + 10);
  else return false;
  return true;
}

template <class T>
bool parse_uint(std::string_view s, T& out, int base = 10) {
  if (s.empty()) return false;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out, base);
  return ec == std::errc() && p == s.data() + s.size();
}

}  // namespace

std::string format_cansend_frame(const hal::CanFrame& f) {
  if (f.dlc > 8) throw std::invalid_argument("candump: dlc " + std::to_string(f.dlc) + " above 8");
  if (f.id > (f.extended ? 0x1FFFFFFFu : 0x7FFu))
    throw std::invalid_argument("candump: identifier " + std::to_string(f.id) + " out of range");
  char id[16];
  std::snprintf(id, sizeof id, f.extended ? "%08X#" : "%03X#", static_cast<unsigned>(f.id));
  std::string text = id;
  for (std::uint8_t i = 0; i < f.dlc; ++i) {
    text += kHex[f.data[i] >> 4];
    text += kHex[f.data[i] & 0xF];
  }
  return text;
}

std::string format_candump_line(hal::TimeUs t_us, std::string_view iface, const hal::CanFrame& f) {
  if (t_us < 0) throw std::invalid_argument("candump: negative time " + std::to_string(t_us));
  char head[48];
  std::snprintf(head, sizeof head, "(%lld.%06lld) ",
                static_cast<long long>(t_us / 1000000), static_cast<long long>(t_us % 1000000));
  std::string line = head;
  line += iface;
  line += ' ';
  return line + format_cansend_frame(f);
}

CandumpRecord parse_candump_line(std::string_view line, std::string_view where) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  CandumpRecord r;
  const std::size_t close = line.find(") ");
  if (line.size() < 2 || line.front() != '(' || close == std::string_view::npos) bad(where, line, "no '(time) '");
  const std::string_view time = line.substr(1, close - 1);
  const std::size_t dot = time.find('.');
  std::int64_t sec = 0, micro = 0;
  if (dot == std::string_view::npos || time.size() - dot - 1 != 6 || !parse_uint(time.substr(0, dot), sec) ||
      !parse_uint(time.substr(dot + 1), micro))
    bad(where, line, "time must be seconds with six decimals");
  r.time_us = sec * 1000000 + micro;

  std::string_view rest = line.substr(close + 2);
  const std::size_t space = rest.find(' ');
  if (space == 0 || space == std::string_view::npos) bad(where, line, "no interface");
  r.iface = std::string(rest.substr(0, space));
  rest = rest.substr(space + 1);

  const std::size_t hash = rest.find('#');
  if (hash == std::string_view::npos) bad(where, line, "no '#' after the identifier");
  const std::string_view id = rest.substr(0, hash);
  if ((id.size() != 3 && id.size() != 8) || !parse_uint(id, r.frame.id, 16))
    bad(where, line, "identifier must be 3 (standard) or 8 (extended) hex digits");
  r.frame.extended = id.size() == 8;
  if (r.frame.id > (r.frame.extended ? 0x1FFFFFFFu : 0x7FFu)) bad(where, line, "identifier out of range");
  r.frame.time_us = r.time_us;

  std::string_view data = rest.substr(hash + 1);
  if (!data.empty() && data.front() == '#') {
    r.kind = CandumpKind::fd;
    return r;
  }
  if (!data.empty() && (data.front() == 'R' || data.front() == 'r')) {
    r.kind = CandumpKind::remote;
    return r;
  }
  std::uint8_t n = 0;
  for (std::size_t i = 0; i < data.size();) {
    if (data[i] == '.') {
      ++i;
      continue;
    }
    std::uint8_t hi = 0, lo = 0;
    if (i + 1 >= data.size() || !hex_digit(data[i], hi) || !hex_digit(data[i + 1], lo))
      bad(where, line, "data must be pairs of hex digits");
    if (n == 8) bad(where, line, "more than 8 data bytes");
    r.frame.data[n++] = static_cast<std::uint8_t>(hi << 4 | lo);
    i += 2;
  }
  r.frame.dlc = n;
  return r;
}

CandumpWriter::CandumpWriter(const std::filesystem::path& file, std::string iface)
    : file_(file), iface_(std::move(iface)), out_(file) {
  if (!out_) throw OutputError("cannot create " + file.string());
}

void CandumpWriter::write(hal::TimeUs t_us, const hal::CanFrame& f) {
  out_ << format_candump_line(t_us, iface_, f) << '\n';
}

void CandumpWriter::close() {
  if (!out_.is_open()) return;
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok) throw OutputError("cannot write " + file_.string());
}

CandumpReader::CandumpReader(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {}

bool CandumpReader::next(CandumpRecord& out) {
  while (std::getline(in_, line_)) {
    ++line_number_;
    if (line_.empty() || line_ == "\r") continue;
    out = parse_candump_line(line_, name_ + ":" + std::to_string(line_number_));
    return true;
  }
  return false;
}

}  // namespace hins::sim
