#include "hins/sim/csv.hpp"

#include <zlib.h>

#include <stdexcept>

#include "hins/sim/number_text.hpp"
#include "hins/sim/output_error.hpp"

namespace hins::sim {

namespace {

bool breaks_a_field(std::string_view text) {
  return text.find_first_of(",\r\n") != std::string_view::npos;
}

}  // namespace

void append_csv_header(std::string& line, const std::vector<std::string>& columns) {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i) line += ',';
    line += columns[i];
  }
}

void append_csv_row(std::string& line, std::span<const double> values, std::span<const std::string_view> text_columns) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) line += ',';
    append_number(line, values[i]);
  }
  for (std::size_t i = 0; i < text_columns.size(); ++i) {
    if (i || !values.empty()) line += ',';
    line += text_columns[i];
  }
}

CsvWriter::CsvWriter(const std::filesystem::path& file, std::vector<std::string> columns,
                     std::vector<std::string> comment_lines)
    : file_(file), column_count_(columns.size()) {
  if (columns.empty()) throw std::invalid_argument(file.string() + ": a CSV needs columns");
  for (const auto& c : columns)
    if (c.empty() || c.front() == '#' || breaks_a_field(c))
      throw std::invalid_argument(file.string() + ": bad column name '" + c + "'");
  for (const auto& c : comment_lines)
    if (c.find_first_of("\r\n") != std::string::npos)
      throw std::invalid_argument(file.string() + ": a comment line holds a line break");
  if (file.extension() == ".gz") {
    gz_ = gzopen(file.c_str(), "wb6");
    if (!gz_) throw OutputError(file.string() + ": cannot open for writing");
    gzbuffer(static_cast<gzFile>(gz_), 1 << 16);
  } else {
    out_.open(file, std::ios::binary | std::ios::trunc);
    if (!out_) throw OutputError(file.string() + ": cannot open for writing");
  }
  for (const auto& c : comment_lines) {
    line_ = "# " + c;
    write_line();
  }
  line_.clear();
  append_csv_header(line_, columns);
  write_line();
}

void CsvWriter::row(std::span<const double> values) {
  if (values.size() != column_count_)
    throw std::invalid_argument(file_.string() + ": row of " + std::to_string(values.size()) +
                                " values for " + std::to_string(column_count_) + " columns");
  line_.clear();
  append_csv_row(line_, values);
  write_line();
}

void CsvWriter::row_with_text(std::span<const double> values, std::string_view last_text_column) {
  row_with_texts(values, std::span<const std::string_view>(&last_text_column, 1));
}

void CsvWriter::row_with_texts(std::span<const double> values, std::span<const std::string_view> text_columns) {
  if (values.size() + text_columns.size() != column_count_)
    throw std::invalid_argument(file_.string() + ": row of " + std::to_string(values.size()) + " values and " +
                                std::to_string(text_columns.size()) + " texts for " + std::to_string(column_count_) +
                                " columns");
  for (const std::string_view t : text_columns)
    if (breaks_a_field(t))
      throw std::invalid_argument(file_.string() + ": text field '" + std::string(t) + "' holds ',' or a line break");
  line_.clear();
  append_csv_row(line_, values, text_columns);
  write_line();
}

void CsvWriter::write_line() {
  line_ += '\n';
  if (gz_) {
    if (gzwrite(static_cast<gzFile>(gz_), line_.data(), static_cast<unsigned>(line_.size())) !=
        static_cast<int>(line_.size()))
      gz_failed_ = true;
    return;
  }
  out_.write(line_.data(), static_cast<std::streamsize>(line_.size()));
}

CsvWriter::~CsvWriter() {
  if (gz_) gzclose(static_cast<gzFile>(gz_));
}

void CsvWriter::close() {
  if (gz_) {
    const int rc = gzclose(static_cast<gzFile>(gz_));
    gz_ = nullptr;
    if (rc != Z_OK || gz_failed_) throw OutputError(file_.string() + ": could not be written completely");
    return;
  }
  if (!out_.is_open()) return;  // closed before
  out_.close();
  if (out_.fail()) throw OutputError(file_.string() + ": could not be written completely");
}

}  // namespace hins::sim
