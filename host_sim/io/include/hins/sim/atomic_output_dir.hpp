#pragma once
// A run's output folder appears complete or not at all, and a folder the tools did not write
// is never replaced. Everything is written into a temporary sibling DIR.tmp-<pid>-<n> that
// carries the marker file `.hins-output`; commit() moves it to DIR. An existing DIR is
// replaced only when it is empty or is a previous output of these tools (it holds the
// marker), unless the caller forces it (`--force`); anything else is refused before the run
// starts, and checked again at commit. Destruction without commit() removes the temporary
// folder, so a failed run leaves nothing half-written and the previous DIR intact.
#include <filesystem>

#include "hins/sim/output_error.hpp"

namespace hins::sim {

// DIR exists and may not be replaced: a choice of the command line, not a failure of the
// machine (hins-sim exits 2 for it, as for a usage error).
class OutputRefused : public OutputError {
 public:
  using OutputError::OutputError;
};

// The file every output folder of hins-sim holds; its presence is what lets a later run
// replace the folder.
inline constexpr const char* kOutputMarkerName = ".hins-output";

enum class ReplacePolicy {
  own_output_only,  // replace DIR only if empty or written by these tools (the default)
  force,            // replace whatever folder DIR is (the user said --force)
};

class AtomicOutputDir {
 public:
  // Creates the temporary folder (and DIR's parents) with its marker; OutputError if it
  // cannot, OutputRefused if DIR exists and may not be replaced (nothing is created then).
  explicit AtomicOutputDir(std::filesystem::path final_dir, ReplacePolicy policy = ReplacePolicy::own_output_only);
  AtomicOutputDir(const AtomicOutputDir&) = delete;
  AtomicOutputDir& operator=(const AtomicOutputDir&) = delete;
  ~AtomicOutputDir();

  // Where to write: the temporary folder until commit(), DIR after it.
  const std::filesystem::path& path() const { return committed_ ? final_ : tmp_; }
  const std::filesystem::path& final_path() const { return final_; }
  // OutputRefused if DIR exists but is no folder or is a folder the policy forbids replacing,
  // OutputError if a rename fails (DIR is then left as it was); std::logic_error if called twice.
  void commit();

 private:
  // OutputRefused unless the existing DIR (if any) may be replaced under policy_.
  void check_replaceable() const;

  std::filesystem::path final_;
  std::filesystem::path tmp_;
  ReplacePolicy policy_;
  bool committed_ = false;
};

}  // namespace hins::sim
