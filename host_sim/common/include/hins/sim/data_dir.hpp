#pragma once
// Where hins-sim finds its shipped data (scenarios, turntable programs): the folder an
// environment variable names; else beside the installed executable, <prefix>/share/hins/<name>
// for <prefix>/bin/hins-sim; else the source tree the build was configured from. So a build
// tree, an installed package and a relocated copy all find their own files.
#include <filesystem>

namespace hins::sim {

// env: the variable that overrides (e.g. "HINS_SCENARIO_DIR"); installed_name: the folder
// under share/hins; source_dir: the folder in the source tree.
std::filesystem::path data_dir(const char* env, const char* installed_name, const std::filesystem::path& source_dir);

}  // namespace hins::sim
