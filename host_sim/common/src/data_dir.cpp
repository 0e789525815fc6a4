#include "hins/sim/data_dir.hpp"

#include <cstdlib>
#include <system_error>

namespace hins::sim {

std::filesystem::path data_dir(const char* env, const char* installed_name, const std::filesystem::path& source_dir) {
  if (const char* dir = std::getenv(env); dir && *dir) return dir;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path installed = exe.parent_path().parent_path() / "share" / "hins" / installed_name;
    if (std::filesystem::is_directory(installed, ec)) return installed;
  }
  return source_dir;
}

}  // namespace hins::sim
