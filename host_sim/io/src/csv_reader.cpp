#include "hins/sim/csv.hpp"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "hins/sim/number_text.hpp"

namespace hins::sim {

namespace {

// gzgets reads gzip and, transparently, plain files.
class LineReader {
 public:
  explicit LineReader(const std::filesystem::path& file) : name_(file.string()) {
    if (!std::filesystem::is_directory(file)) gz_.reset(gzopen(file.c_str(), "rb"));
    if (!gz_) throw InputError(name_ + ": cannot open for reading");
  }

  // Next line without its line break; false at the end of the file.
  bool next(std::string& line) {
    line.clear();
    ++line_number_;
    char buf[4096];
    while (gzgets(gz_.get(), buf, sizeof buf) != nullptr) {
      line += buf;
      if (!line.empty() && line.back() == '\n') {
        line.pop_back();
        if (!line.empty() && line.back() == '\r') line.pop_back();
        return true;
      }
    }
    int err = Z_OK;
    std::string_view what = gzerror(gz_.get(), &err);
    if (err != Z_OK) {
      if (what.starts_with(name_ + ": ")) what.remove_prefix(name_.size() + 2);  // zlib's own
      throw InputError(name_ + ":" + std::to_string(line_number_) +
                       ": cannot read: " + std::string(what));
    }
    return !line.empty();
  }

  std::size_t line_number() const { return line_number_; }

 private:
  struct Close {
    void operator()(gzFile f) const { gzclose(f); }
  };
  std::string name_;
  std::unique_ptr<gzFile_s, Close> gz_;
  std::size_t line_number_ = 0;
};

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  for (std::size_t begin = 0;;) {
    const auto comma = line.find(',', begin);
    fields.push_back(line.substr(begin, comma - begin));
    if (comma == std::string_view::npos) return fields;
    begin = comma + 1;
  }
}

std::string joined(const std::vector<std::string>& names, const char* separator) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : separator) + n;
  return out;
}

bool contains(const std::vector<std::string>& names, std::string_view name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// The header's problem, if any: required first and in order, then optional ones, no repeats.
std::string header_problem(const std::vector<std::string>& header,
                           const std::vector<std::string>& required,
                           const std::vector<std::string>& optional) {
  const std::string must_begin = " (the header must begin with " + joined(required, ",") + ")";
  for (std::size_t i = 0; i < required.size(); ++i) {
    if (!contains(header, required[i])) return "missing column '" + required[i] + "'" + must_begin;
    if (header[i] != required[i])
      return "column " + std::to_string(i + 1) + " is '" + header[i] + "' but must be '" +
             required[i] + "'" + must_begin;
  }
  for (std::size_t i = required.size(); i < header.size(); ++i) {
    if (std::find(header.begin(), header.begin() + static_cast<std::ptrdiff_t>(i), header[i]) !=
        header.begin() + static_cast<std::ptrdiff_t>(i))
      return "duplicate column '" + header[i] + "'";
    if (!contains(optional, header[i]))
      return "unknown column '" + header[i] + "' (" +
             (optional.empty() ? std::string("no columns may follow ") + required.back()
                               : "allowed after " + required.back() + ": " +
                                     joined(optional, ", ")) +
             ")";
  }
  return {};
}

}  // namespace

std::optional<std::size_t> CsvTable::find(std::string_view column) const {
  const auto it = std::find(columns.begin(), columns.end(), column);
  if (it == columns.end()) return std::nullopt;
  return static_cast<std::size_t>(it - columns.begin());
}

InputError CsvTable::error(std::size_t row, std::string_view column,
                           std::string_view problem) const {
  return InputError(file + ":" + std::to_string(line_numbers.at(row)) + ": column '" +
                    std::string(column) + "': " + std::string(problem));
}

CsvTable read_csv(const std::filesystem::path& file, const std::vector<std::string>& required,
                  const std::vector<std::string>& optional, std::size_t text_columns) {
  if (required.empty()) throw std::invalid_argument("read_csv: no required columns given");
  CsvTable table;
  table.file = file.string();
  LineReader reader(file);
  const auto fail = [&](const std::string& problem) {
    throw InputError(table.file + ":" + std::to_string(reader.line_number()) + ": " + problem);
  };

  std::string line;
  bool have_header = false;
  while (!have_header && reader.next(line)) {
    if (line.starts_with('#')) continue;
    for (const auto f : split(line)) table.columns.emplace_back(f);
    if (const auto problem = header_problem(table.columns, required, optional); !problem.empty())
      fail(problem);
    have_header = true;
  }
  if (!have_header) throw InputError(table.file + ": no header line (the file holds no data)");

  const std::size_t width = table.columns.size();
  if (text_columns > width) fail(std::to_string(text_columns) + " text columns asked for, but the header has " + std::to_string(width));
  const std::size_t numeric = width - text_columns;
  const auto t_col = table.find("t");
  const bool check_time = t_col && *t_col < numeric;
  while (reader.next(line)) {
    if (line.starts_with('#')) continue;
    if (line.empty()) fail("empty line, but the header has " + std::to_string(width) + " columns");
    const auto fields = split(line);
    if (fields.size() != width)
      fail(std::to_string(fields.size()) + " fields, but the header has " + std::to_string(width) +
           " columns");
    std::vector<double> values(numeric);
    for (std::size_t i = 0; i < numeric; ++i) {
      const auto v = parse_number(fields[i]);
      if (!v || !std::isfinite(*v))
        fail("column '" + table.columns[i] + "': '" + std::string(fields[i]) +
             (v ? "' is not a finite number" : "' is not a number"));
      values[i] = *v;
    }
    if (check_time && !table.rows.empty() && !(values[*t_col] > table.rows.back()[*t_col]))
      fail("column 't': '" + std::string(fields[*t_col]) + "' is not after the previous row's " +
           format_number(table.rows.back()[*t_col]) + " (time must increase)");
    if (text_columns > 0) {
      table.text_column.emplace_back(fields[numeric]);
      table.texts.emplace_back(fields.begin() + static_cast<std::ptrdiff_t>(numeric), fields.end());
    }
    table.rows.push_back(std::move(values));
    table.line_numbers.push_back(reader.line_number());
  }
  return table;
}

}  // namespace hins::sim
