#pragma once
// The CSV logs (docs/file-formats.md): their column sets, writing with round-trip number text,
// and strict reading of plain or gzipped files. Bad input is one InputError line naming file,
// line, column and value:
//   sensors.csv:12: column 'gyro_x': 'abc' is not a number
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hins/sim/input_error.hpp"

namespace hins::sim {

// The column sets of the product's formats: the contract between writers, readers and docs.
namespace columns {
const std::vector<std::string>& sensors();           // t, gyro_x..z, acc_x..z, a1..a9
const std::vector<std::string>& sensors_optional();  // sensors_chip_axes(), sensors_health()
const std::vector<std::string>& sensors_chip_axes(); // b1..b18
const std::vector<std::string>& sensors_health();    // health, saturated: the sample's two words
const std::vector<std::string>& gnss();              // t, lat_deg..vel_std_mps
const std::vector<std::string>& gnss_optional();     // t_rx
const std::vector<std::string>& alt();               // t, h_m, std_m
const std::vector<std::string>& truth();             // t, lat_deg..yaw_deg
const std::vector<std::string>& nav();               // truth() + the text column mode
}  // namespace columns

// The text of one header or row, without the line break: the one formatting of every hins CSV
// line, used by CsvWriter and by writers that manage their own file (the board's flight
// recorder). Numbers in round-trip text; texts are appended after the values as given (the
// caller keeps ',' and line breaks out of them).
void append_csv_header(std::string& line, const std::vector<std::string>& columns);
void append_csv_row(std::string& line, std::span<const double> values,
                    std::span<const std::string_view> text_columns = {});

// Writes one log: '# ' comment lines, the header, then one row per call, every number in
// round-trip text (number_text.hpp). Non-finite values are written as nan/inf (a diverged
// estimate is still worth seeing) although read_csv refuses them as input. A file named *.gz
// is written gzip-compressed (zlib), the same text inside; read_csv reads both.
class CsvWriter {
 public:
  // OutputError if the file cannot be created; std::invalid_argument for a column name or
  // comment that would break the format (empty, ',' or a line break, a name starting with '#').
  CsvWriter(const std::filesystem::path& file, std::vector<std::string> columns,
            std::vector<std::string> comment_lines = {});
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  ~CsvWriter();  // an unclosed writer is abandoned: only close() reports write errors

  // One value per column; std::invalid_argument otherwise.
  void row(std::span<const double> values);
  // One value per column but the last, which is text without ',' or line breaks.
  void row_with_text(std::span<const double> values, std::string_view last_text_column);
  // One value per column but the last text_columns.size(), which are texts as above.
  void row_with_texts(std::span<const double> values, std::span<const std::string_view> text_columns);
  // Flushes; OutputError if anything could not be written. Closing again does nothing.
  void close();

 private:
  void write_line();
  std::filesystem::path file_;
  std::size_t column_count_;
  std::ofstream out_;
  void* gz_ = nullptr;  // zlib's gzFile when the file is *.gz (zlib.h stays out of this header)
  bool gz_failed_ = false;
  std::string line_;
};

struct CsvTable {
  std::string file;                       // as given, for messages
  std::vector<std::string> columns;       // the header, text column included
  std::vector<std::vector<double>> rows;  // the numeric columns (all but a text column)
  std::vector<std::size_t> line_numbers;  // 1-based line of each row in the file
  std::vector<std::string> text_column;   // one per row: the first text column, if any
  std::vector<std::vector<std::string>> texts;  // one per row: all its text columns, if any

  std::optional<std::size_t> find(std::string_view column) const;
  // The error for a check the caller makes on a value: "<file>:<line>: column '<c>': <problem>".
  InputError error(std::size_t row, std::string_view column, std::string_view problem) const;
};

// Lines starting with '#' are comments; the first other line is the header. It must begin
// with `required`, in this order; after them only `optional` columns may follow, in any order,
// each at most once. With last_column_is_text the header's last column holds text, e.g. the
// nav file's mode. If a numeric column t exists, it must increase from row to row. Reads
// gzip (by content, whatever the name) and plain files alike.
CsvTable read_csv(const std::filesystem::path& file, const std::vector<std::string>& required,
                  const std::vector<std::string>& optional = {}, std::size_t text_columns = 0);

}  // namespace hins::sim
