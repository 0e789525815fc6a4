#pragma once
// candump log files, as can-utils' `candump -l` writes and `canplayer` reads:
//   (1436509052.249713) can0 101#0011223344556677
// seconds with six decimals, interface, identifier (3 hex digits standard, 8 extended), '#',
// data bytes in hex. Remote frames (ID#R) and CAN FD frames (ID##...) are read as such, so a
// log of a mixed bus can be read; telemetry is classic data frames only.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <istream>
#include <string>
#include <string_view>

#include "hins/hal/can.hpp"

namespace hins::sim {

enum class CandumpKind : std::uint8_t { data, remote, fd };

struct CandumpRecord {
  hal::TimeUs time_us = 0;
  std::string iface;
  CandumpKind kind = CandumpKind::data;
  hal::CanFrame frame;  // frame.time_us == time_us; for remote and fd frames only id/extended
};

// std::invalid_argument for a negative time, a dlc above 8 or an identifier out of range.
std::string format_candump_line(hal::TimeUs t_us, std::string_view iface, const hal::CanFrame& f);
// The frame alone, ID#DATA, as can-utils' cansend takes it (std::invalid_argument as above).
std::string format_cansend_frame(const hal::CanFrame& f);
// InputError "<where>: ..." naming the problem for anything that is not a candump line.
CandumpRecord parse_candump_line(std::string_view line, std::string_view where);

class CandumpWriter {
 public:
  // OutputError if the file cannot be created.
  explicit CandumpWriter(const std::filesystem::path& file, std::string iface = "can0");
  CandumpWriter(const CandumpWriter&) = delete;
  CandumpWriter& operator=(const CandumpWriter&) = delete;

  void write(hal::TimeUs t_us, const hal::CanFrame& f);
  void write(const hal::CanFrame& f) { write(f.time_us, f); }  // at the frame's own time stamp
  // Flushes; OutputError if anything could not be written.
  void close();

 private:
  std::filesystem::path file_;
  std::string iface_;
  std::ofstream out_;
};

// Reads a log line by line; empty lines are skipped.
class CandumpReader {
 public:
  CandumpReader(std::istream& in, std::string name);
  bool next(CandumpRecord& out);  // false at the end; InputError on a bad line

 private:
  std::istream& in_;
  std::string name_;
  std::string line_;
  std::size_t line_number_ = 0;
};

}  // namespace hins::sim
