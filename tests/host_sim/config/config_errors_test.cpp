// Every way a config file can be wrong gives one exact line naming file, line, key, value and
// what is allowed.
#include <gtest/gtest.h>

#include "config_files.hpp"
#include "hins/sim/config_document.hpp"
#include "hins/test/scratch_dir.hpp"

namespace hins::sim {
namespace {

using test::input_error;
using test::write_config;

constexpr Range kBias{0, 1000};

TEST(ConfigErrors, UnknownTopLevelKeyNamesLineAndKnownKeys) {
  const auto file = write_config("name = \"a\"\nduraton_s = 3\n");
  auto doc = ConfigDocument::load(file, {});
  doc.root().string("name", "");
  doc.root().number("duration_s", 60, {0, 1e6});
  EXPECT_EQ(input_error([&] { doc.finish(); }),
            file.string() + ":2: unknown key 'duraton_s' (known top-level keys: name, duration_s)");
}

TEST(ConfigErrors, UnknownNestedKeyNamesItsTable) {
  const auto file = write_config("[sensors.gyro]\nbias_dph = 1\nbais = 2\n");
  auto doc = ConfigDocument::load(file, {});
  auto gyro = doc.root().table("sensors").table("gyro");
  gyro.number("bias_dph", 0, kBias);
  gyro.number("scale_ppm", 0, {-1e4, 1e4});
  EXPECT_EQ(input_error([&] { doc.finish(); }),
            file.string() +
                ":3: unknown key 'sensors.gyro.bais' (known keys in 'sensors.gyro': bias_dph, "
                "scale_ppm)");
}

TEST(ConfigErrors, UnknownTableIsOneUnknownKey) {
  const auto file = write_config("seed = 1\n\n[sensorz.gyro]\nbias_dph = 1\n");
  auto doc = ConfigDocument::load(file, {});
  doc.root().integer("seed", 0, 0, 10);
  doc.root().table("sensors");
  EXPECT_EQ(input_error([&] { doc.finish(); }),
            file.string() + ":3: unknown key 'sensorz' (known top-level keys: seed, sensors)");
}

TEST(ConfigErrors, FirstUnknownKeyIsTheEarliestInTheFile) {
  // toml++ keeps keys sorted; the report must follow the file instead.
  const auto file = write_config("zz = 1\naa = 2\n");
  auto doc = ConfigDocument::load(file, {});
  EXPECT_EQ(input_error([&] { doc.finish(); }),
            file.string() + ":1: unknown key 'zz' (no top-level keys are read)");
}

TEST(ConfigErrors, UnknownKeyInATableNobodyReadsFrom) {
  const auto file = write_config("[roll]\nmethod = \"seed\"\n");
  auto doc = ConfigDocument::load(file, {});
  doc.root().table("roll");
  EXPECT_EQ(input_error([&] { doc.finish(); }),
            file.string() + ":2: unknown key 'roll.method' (nothing is read from 'roll')");
}

TEST(ConfigErrors, UnknownKeyInAnArrayOfTablesNamesTheElement) {
  const auto file =
      write_config("[[segment]]\nduration_s = 1\n\n[[segment]]\nduraton_s = 2\n");
  auto doc = ConfigDocument::load(file, {});
  for (auto s : doc.root().tables("segment")) s.number("duration_s", 0, {0, 100});
  EXPECT_EQ(input_error([&] { doc.finish(); }),
            file.string() +
                ":5: unknown key 'segment[1].duraton_s' (known keys in 'segment[1]': duration_s)");
}

TEST(ConfigErrors, WrongTypeNamesKeyValueAndExpectedType) {
  const auto file =
      write_config("[sensors.gyro]\nbias_dph = \"abc\"\nseed = 2.5\nenabled = 1\nmodel = 3\n");
  auto doc = ConfigDocument::load(file, {});
  auto gyro = doc.root().table("sensors").table("gyro");
  const std::string f = file.string();
  EXPECT_EQ(input_error([&] { gyro.number("bias_dph", 0, kBias); }),
            f + ":2: key 'sensors.gyro.bias_dph' = \"abc\": expected a number");
  EXPECT_EQ(input_error([&] { gyro.integer("seed", 0, 0, 10); }),
            f + ":3: key 'sensors.gyro.seed' = 2.5: expected an integer");
  EXPECT_EQ(input_error([&] { gyro.boolean("enabled", false); }),
            f + ":4: key 'sensors.gyro.enabled' = 1: expected true or false");
  EXPECT_EQ(input_error([&] { gyro.string("model", ""); }),
            f + ":5: key 'sensors.gyro.model' = 3: expected a string");
  EXPECT_EQ(input_error([&] { doc.root().table("sensors").table("gyro").table("model"); }),
            f + ":5: key 'sensors.gyro.model' = 3: expected a table");
  EXPECT_EQ(input_error([&] { gyro.tables("model"); }),
            f + ":5: key 'sensors.gyro.model' = 3: expected an array of tables "
                "([[sensors.gyro.model]])");
  EXPECT_EQ(input_error([&] { gyro.vec3("model", Eigen::Vector3d::Zero(), kBias); }),
            f + ":5: key 'sensors.gyro.model' = 3: expected an array of 3 numbers");
  EXPECT_EQ(input_error([&] { gyro.numbers("model", {}, kBias, 0, 9); }),
            f + ":5: key 'sensors.gyro.model' = 3: expected an array of numbers");
}

TEST(ConfigErrors, OutOfRangeNamesTheAllowedRange) {
  const auto file = write_config("bias_dph = -3\nscale = 1e-7\nseed = 11\nlimit = nan\n");
  auto doc = ConfigDocument::load(file, {});
  auto root = doc.root();
  const std::string f = file.string();
  EXPECT_EQ(input_error([&] { root.number("bias_dph", 0, kBias); }),
            f + ":1: key 'bias_dph' = -3: must be in [0, 1000]");
  EXPECT_EQ(input_error([&] { root.require_number("scale", {0.5, 2.5}); }),
            f + ":2: key 'scale' = 1e-07: must be in [0.5, 2.5]");
  EXPECT_EQ(input_error([&] { root.integer("seed", 0, 0, 10); }),
            f + ":3: key 'seed' = 11: must be in [0, 10]");
  EXPECT_EQ(input_error([&] { root.number("limit", 0, {-1e300, 1e300}); }),
            f + ":4: key 'limit' = nan: must be in [-1e+300, 1e+300]");
}

TEST(ConfigErrors, StringOutsideTheAllowedSetListsTheChoices) {
  const auto file = write_config("[roll_correction]\nmethod = \"sed\"\n");
  auto doc = ConfigDocument::load(file, {});
  EXPECT_EQ(input_error([&] {
              doc.root().table("roll_correction").string("method", "seed", {"seed", "none"});
            }),
            file.string() +
                ":2: key 'roll_correction.method' = \"sed\": must be one of \"seed\", \"none\"");
}

TEST(ConfigErrors, BadArrayLengthAndBadElement) {
  const auto file = write_config("v = [1, 2]\nrho = [0.1, 5, 0]\nw = [1]\nu = [1, 2, 3, 4]\n"
                                 "z = [1, \"x\", 3]\n");
  auto doc = ConfigDocument::load(file, {});
  auto root = doc.root();
  const std::string f = file.string();
  EXPECT_EQ(input_error([&] { root.vec3("v", Eigen::Vector3d::Zero(), {-10, 10}); }),
            f + ":1: key 'v' = [1, 2]: must have exactly 3 elements");
  EXPECT_EQ(input_error([&] { root.vec3("rho", Eigen::Vector3d::Zero(), {-1, 1}); }),
            f + ":2: key 'rho[1]' = 5: must be in [-1, 1]");
  EXPECT_EQ(input_error([&] { root.numbers("w", {}, {-10, 10}, 2, 9); }),
            f + ":3: key 'w' = [1]: must have 2 to 9 elements");
  EXPECT_EQ(input_error([&] { root.numbers("u", {}, {-10, 10}, 1, 3); }),
            f + ":4: key 'u' = [1, 2, 3, 4]: must have 1 to 3 elements");
  EXPECT_EQ(input_error([&] { root.numbers("z", {}, {-10, 10}, 0, SIZE_MAX); }),
            f + ":5: key 'z[1]' = \"x\": expected a number");
  EXPECT_EQ(input_error([&] { root.numbers("u", {}, {-10, 10}, 5, SIZE_MAX); }),
            f + ":4: key 'u' = [1, 2, 3, 4]: must have at least 5 elements");
}

TEST(ConfigErrors, MissingRequiredKeyNamesKeyAndRange) {
  const auto file = write_config("seed = 1\n\n[sensors.gyro]\nscale_ppm = 1\n");
  auto doc = ConfigDocument::load(file, {});
  const std::string f = file.string();
  EXPECT_EQ(input_error([&] { doc.root().require_number("duration_s", {0, 3600}); }),
            f + ": missing required key 'duration_s': expected a number in [0, 3600]");
  EXPECT_EQ(
      input_error([&] { doc.root().table("sensors").table("gyro").require_number("bias_dph", kBias); }),
      f + ":3: missing required key 'sensors.gyro.bias_dph': expected a number in [0, 1000]");
  EXPECT_EQ(input_error([&] { doc.root().table("alt").require_number("std_m", {0, 100}); }),
            f + ": missing required key 'alt.std_m': expected a number in [0, 100]");
}

TEST(ConfigErrors, SyntaxErrorNamesFileLineAndColumn) {
  const auto file = write_config("a = 1\nb = [1, 2\n");
  const std::string msg = input_error([&] { ConfigDocument::load(file, {}); });
  // toml++'s own description follows the position.
  EXPECT_EQ(msg, file.string() + ":2:11: Error while parsing array: encountered end-of-file");
}

TEST(ConfigErrors, DuplicateKeyIsASyntaxError) {
  const auto file = write_config("a = 1\na = 2\n");
  const std::string msg = input_error([&] { ConfigDocument::load(file, {}); });
  EXPECT_EQ(msg.rfind(file.string() + ":2:", 0), 0u) << msg;
  EXPECT_NE(msg.find("'a'"), std::string::npos) << msg;
}

TEST(ConfigErrors, MissingFileSaysSo) {
  const auto file = hins::test::scratch_dir("hins-config-test") / "absent.toml";
  EXPECT_EQ(input_error([&] { ConfigDocument::load(file, {}); }),
            file.string() + ": cannot open for reading");
  EXPECT_EQ(input_error([&] { ConfigDocument::load(file.parent_path(), {}); }),
            file.parent_path().string() + ": cannot open for reading");
}

}  // namespace
}  // namespace hins::sim
