#include "hins/sim/atomic_output_dir.hpp"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>


namespace hins::sim {

namespace {

// A sibling of dir that no other folder, run or AtomicOutputDir uses: DIR.<tag>-<pid>-<n>.
std::filesystem::path unused_sibling(const std::filesystem::path& dir, const char* tag) {
  static std::atomic<unsigned> counter{0};
  for (;;) {
    std::string name = dir.filename().string();
    name.append(".").append(tag).append("-").append(std::to_string(::getpid()));
    name.append("-").append(std::to_string(counter++));
    const auto p = dir.parent_path() / name;
    std::error_code ec;
    if (!std::filesystem::exists(std::filesystem::symlink_status(p, ec))) return p;
  }
}

// True if dir is a folder the tools wrote (it holds the marker) or an empty one.
bool is_replaceable_folder(const std::filesystem::path& dir) {
  std::error_code ec;
  if (std::filesystem::exists(std::filesystem::symlink_status(dir / kOutputMarkerName, ec))) return true;
  return std::filesystem::is_empty(dir, ec) && !ec;
}

}  // namespace

void AtomicOutputDir::check_replaceable() const {
  std::error_code ec;
  const auto status = std::filesystem::symlink_status(final_, ec);
  if (!std::filesystem::exists(status)) return;
  if (!std::filesystem::is_directory(status))
    throw OutputRefused(final_.string() + ": exists and is not a folder; not replacing it");
  if (policy_ == ReplacePolicy::force || is_replaceable_folder(final_)) return;
  throw OutputRefused(final_.string() + ": exists and was not written by hins-sim (no " + kOutputMarkerName +
                    " in it); not replacing it: choose another folder, or add --force to replace it whole");
}

AtomicOutputDir::AtomicOutputDir(std::filesystem::path final_dir, ReplacePolicy policy) : policy_(policy) {
  // "out/" names the folder out, not an empty name inside it.
  final_ = final_dir.lexically_normal();
  if (!final_.has_filename()) final_ = final_.parent_path();
  if (final_.empty() || final_ == "." || final_ == "..")
    throw OutputError(final_dir.string() + ": not a usable output folder name");
  // Refuse before the run spends its time, not only at commit.
  check_replaceable();
  std::error_code ec;
  if (final_.has_parent_path()) std::filesystem::create_directories(final_.parent_path(), ec);
  for (;;) {
    tmp_ = unused_sibling(final_, "tmp");
    if (std::filesystem::create_directory(tmp_, ec)) break;
    if (ec) throw OutputError(tmp_.string() + ": cannot create output folder: " + ec.message());
  }
  std::ofstream marker(tmp_ / kOutputMarkerName);
  marker << "This folder was written by hins-sim; a later run with --out here replaces it whole.\n";
  marker.close();
  if (!marker) {
    std::filesystem::remove_all(tmp_, ec);
    throw OutputError((tmp_ / kOutputMarkerName).string() + ": cannot be written");
  }
}

AtomicOutputDir::~AtomicOutputDir() {
  if (committed_) return;
  std::error_code ec;
  std::filesystem::remove_all(tmp_, ec);
}

void AtomicOutputDir::commit() {
  if (committed_) throw std::logic_error(final_.string() + ": output folder committed twice");
  // Again: the folder may have appeared, or changed, while the run flew.
  check_replaceable();
  std::error_code ec;
  const auto status = std::filesystem::symlink_status(final_, ec);
  std::filesystem::path old;
  if (std::filesystem::exists(status)) {
    // rename() cannot replace a non-empty folder: move the old one aside first.
    old = unused_sibling(final_, "old");
    std::filesystem::rename(final_, old, ec);
    if (ec) throw OutputError(final_.string() + ": cannot replace: " + ec.message());
  }
  std::filesystem::rename(tmp_, final_, ec);
  if (ec) {
    std::error_code restore;
    if (!old.empty()) std::filesystem::rename(old, final_, restore);
    throw OutputError(final_.string() + ": cannot move the new output in place: " + ec.message());
  }
  committed_ = true;
  if (!old.empty()) std::filesystem::remove_all(old, ec);
}

}  // namespace hins::sim
