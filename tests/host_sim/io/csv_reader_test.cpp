// read_csv: the happy paths (plain, gzip, comments, optional and text columns) and one exact
// message for every way a file can be wrong.
#include <gtest/gtest.h>
#include <zlib.h>

#include "hins/sim/csv.hpp"
#include "io_test_files.hpp"

namespace hins::sim {
namespace {

using test::input_error;

const std::vector<std::string> kAlt{"t", "h_m", "std_m"};

std::filesystem::path write_csv(const std::string& name, const std::string& text) {
  const auto file = test::fresh_dir() / name;
  test::write_text(file, text);
  return file;
}

void write_gz(const std::filesystem::path& file, const std::string& text) {
  gzFile gz = gzopen(file.c_str(), "wb");
  ASSERT_NE(gz, nullptr);
  ASSERT_EQ(gzwrite(gz, text.data(), static_cast<unsigned>(text.size())), static_cast<int>(text.size()));
  ASSERT_EQ(gzclose(gz), Z_OK);
}

TEST(CsvReader, ReadsHeaderRowsAndLineNumbersSkippingComments) {
  const auto file = write_csv("alt.csv",
                              "# made by a test\n# second comment\nt,h_m,std_m\n0.01,500,0.5\n"
                              "# a comment between rows\n0.02,-1.5e-3,+2\n");
  const CsvTable t = read_csv(file, kAlt);
  EXPECT_EQ(t.file, file.string());
  EXPECT_EQ(t.columns, kAlt);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0], (std::vector<double>{0.01, 500, 0.5}));
  EXPECT_EQ(t.rows[1], (std::vector<double>{0.02, -1.5e-3, 2}));
  EXPECT_EQ(t.line_numbers, (std::vector<std::size_t>{4, 6}));
  EXPECT_TRUE(t.text_column.empty());
  EXPECT_EQ(t.find("std_m"), 2u);
  EXPECT_FALSE(t.find("t_rx").has_value());
}

TEST(CsvReader, ReadsGzipAndCrlfLineEndings) {
  const auto file = test::fresh_dir() / "alt.csv.gz";
  write_gz(file, "# gz\r\nt,h_m,std_m\r\n1,2,3\r\n2,4,6");  // no line break at the end
  const CsvTable t = read_csv(file, kAlt);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[1], (std::vector<double>{2, 4, 6}));
  EXPECT_EQ(t.line_numbers, (std::vector<std::size_t>{3, 4}));
}

TEST(CsvReader, ReadsLinesLongerThanTheReadBuffer) {
  std::string header = "t", row = "1";
  std::vector<std::string> required{"t"};
  for (int i = 0; i < 600; ++i) {
    std::string name("c");
    name += std::to_string(i);
    header.append(",").append(name);
    row += ",0.12345678901234567";
    required.push_back(name);
  }
  const CsvTable t = read_csv(write_csv("wide.csv", header + "\n" + row + "\n"), required);
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0].size(), 601u);
  EXPECT_EQ(t.rows[0][600], 0.12345678901234567);
}

TEST(CsvReader, OptionalColumnsInAnyOrderAfterTheRequiredOnes) {
  const auto file = write_csv("gnss.csv",
                              "t,lat_deg,lon_deg,h_m,vn_mps,ve_mps,vd_mps,pos_std_m,vel_std_mps,t_rx\n"
                              "1,48.5,35,500,0,0,0,1,0.1,1.05\n");
  const CsvTable t = read_csv(file, columns::gnss(), columns::gnss_optional());
  EXPECT_EQ(t.find("t_rx"), 9u);
  EXPECT_EQ(t.rows[0][9], 1.05);
  const auto sensors = write_csv("sensors.csv",
                                 "t,gyro_x,gyro_y,gyro_z,acc_x,acc_y,acc_z,a1,a2,a3,a4,a5,a6,a7,a8,"
                                 "a9,b2,b1\n0.01,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,17,16\n");
  const CsvTable s = read_csv(sensors, columns::sensors(), columns::sensors_optional());
  EXPECT_EQ(s.rows[0][s.find("b1").value()], 16);
  EXPECT_EQ(s.rows[0][s.find("b2").value()], 17);
}

TEST(CsvReader, TrailingColumnsAsText) {
  const auto file =
      write_csv("nav.csv",
                "t,lat_deg,lon_deg,h_m,vn_mps,ve_mps,vd_mps,roll_deg,pitch_deg,yaw_deg,mode,flight_mode\n"
                "0,48.5,35,500,0,0,0,0,0,0,align,align\n0.01,48.5,35,500,0,0,0,1,0,0,abins,flight\n");
  const CsvTable t = read_csv(file, columns::nav(), {}, 2);
  EXPECT_EQ(t.columns.size(), 12u);
  EXPECT_EQ(t.rows[1].size(), 10u);
  EXPECT_EQ(t.rows[1][7], 1.0);
  EXPECT_EQ(t.text_column, (std::vector<std::string>{"align", "abins"}));
  EXPECT_EQ(t.texts[1], (std::vector<std::string>{"abins", "flight"}));
  // Read as one text column, the mode column must be a number, and is refused as one.
  EXPECT_EQ(input_error([&] { read_csv(file, columns::nav(), {}, 1); }),
            file.string() + ":2: column 'mode': 'align' is not a number");
}

TEST(CsvReader, HeaderOnlyIsAnEmptyTable) {
  EXPECT_TRUE(read_csv(write_csv("alt.csv", "t,h_m,std_m\n"), kAlt).rows.empty());
}

TEST(CsvReader, BadFieldsNameFileLineColumnAndValue) {
  struct Case {
    const char* row;
    const char* problem;
  };
  const Case cases[] = {
      {"0.02,abc,1", "column 'h_m': 'abc' is not a number"},
      {"0.02,1,", "column 'std_m': '' is not a number"},
      {"0.02, 1,2", "column 'h_m': ' 1' is not a number"},
      {"0.02,1.5.2,2", "column 'h_m': '1.5.2' is not a number"},
      {"0.02,nan,2", "column 'h_m': 'nan' is not a finite number"},
      {"0.02,1,-inf", "column 'std_m': '-inf' is not a finite number"},
      {"0.02,1e999,2", "column 'h_m': '1e999' is not a number"},
      {"0.02,1", "2 fields, but the header has 3 columns"},
      {"0.02,1,2,3", "4 fields, but the header has 3 columns"},
      {"", "empty line, but the header has 3 columns"},
      {"0.01,1,2", "column 't': '0.01' is not after the previous row's 0.01 (time must increase)"},
      {"0.005,1,2",
       "column 't': '0.005' is not after the previous row's 0.01 (time must increase)"},
  };
  for (const auto& c : cases) {
    const auto file = write_csv("alt.csv", std::string("t,h_m,std_m\n0.01,1,2\n# note\n") + c.row + "\n");
    EXPECT_EQ(input_error([&] { read_csv(file, kAlt); }), file.string() + ":4: " + c.problem);
  }
}

TEST(CsvReader, BadHeadersNameTheColumnAndWhatIsAllowed) {
  struct Case {
    const char* header;
    const char* problem;
  };
  const std::string must_begin = " (the header must begin with t,h_m,std_m)";
  const Case cases[] = {
      {"t,h_m", "missing column 'std_m'"},
      {"t,std_m,h_m", "column 2 is 'std_m' but must be 'h_m'"},
      {"t,height,h_m,std_m", "column 2 is 'height' but must be 'h_m'"},
      {"time,h_m,std_m", "missing column 't'"},
  };
  for (const auto& c : cases) {
    const auto file = write_csv("alt.csv", std::string("# c\n") + c.header + "\n");
    EXPECT_EQ(input_error([&] { read_csv(file, kAlt); }),
              file.string() + ":2: " + c.problem + must_begin);
  }
  const auto extra = write_csv("alt.csv", "t,h_m,std_m,temp_c\n");
  EXPECT_EQ(input_error([&] { read_csv(extra, kAlt); }),
            extra.string() + ":1: unknown column 'temp_c' (no columns may follow std_m)");
  EXPECT_EQ(input_error([&] { read_csv(extra, kAlt, {"t_rx", "mode"}); }),
            extra.string() + ":1: unknown column 'temp_c' (allowed after std_m: t_rx, mode)");
  const auto twice = write_csv("alt.csv", "t,h_m,std_m,t_rx,t_rx\n");
  EXPECT_EQ(input_error([&] { read_csv(twice, kAlt, {"t_rx"}); }),
            twice.string() + ":1: duplicate column 't_rx'");
  const auto repeated = write_csv("alt.csv", "t,h_m,std_m,h_m\n");
  EXPECT_EQ(input_error([&] { read_csv(repeated, kAlt, {"t_rx"}); }),
            repeated.string() + ":1: duplicate column 'h_m'");
}

TEST(CsvReader, FileWithoutHeaderOrFileItself) {
  const auto empty = write_csv("alt.csv", "# only a comment\n");
  EXPECT_EQ(input_error([&] { read_csv(empty, kAlt); }),
            empty.string() + ": no header line (the file holds no data)");
  const auto absent = test::fresh_dir() / "absent.csv";
  EXPECT_EQ(input_error([&] { read_csv(absent, kAlt); }), absent.string() + ": cannot open for reading");
  EXPECT_EQ(input_error([&] { read_csv(absent.parent_path(), kAlt); }),
            absent.parent_path().string() + ": cannot open for reading");
}

TEST(CsvReader, TruncatedGzipIsAnErrorNotAShortTable) {
  const auto dir = test::fresh_dir();
  std::string text = "t,h_m,std_m\n";
  for (int i = 1; i <= 2000; ++i) text += std::to_string(i) + ",500.123456789,0.5\n";
  write_gz(dir / "full.csv.gz", text);
  const std::string gz = test::read_text(dir / "full.csv.gz");
  test::write_text(dir / "cut.csv.gz", gz.substr(0, gz.size() / 2));
  const std::string msg = input_error([&] { read_csv(dir / "cut.csv.gz", kAlt); });
  // The line is where the data ends, which depends on how zlib packed it.
  const std::string prefix = (dir / "cut.csv.gz").string() + ":";
  ASSERT_EQ(msg.rfind(prefix, 0), 0u) << msg;
  const std::string rest = msg.substr(prefix.size());
  EXPECT_GT(std::stoi(rest), 1) << msg;
  EXPECT_EQ(rest.substr(rest.find(':')), ": cannot read: unexpected end of file") << msg;
}

TEST(CsvReader, TimeIsCheckedOnlyWhenThereIsATColumn) {
  const CsvTable t = read_csv(write_csv("x.csv", "a,b\n2,1\n1,1\n"), {"a", "b"});
  EXPECT_EQ(t.rows.size(), 2u);
}

TEST(CsvReader, ErrorForACallersCheckNamesTheRowsLine) {
  const auto file = write_csv("gnss.csv", "# c\nt,h_m,std_m\n1,2,3\n2,2,-1\n");
  const CsvTable t = read_csv(file, kAlt);
  EXPECT_EQ(std::string(t.error(1, "std_m", "'-1' must be > 0").what()),
            file.string() + ":4: column 'std_m': '-1' must be > 0");
}

}  // namespace
}  // namespace hins::sim
