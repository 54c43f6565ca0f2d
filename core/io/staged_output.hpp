// An output directory that is never left half-written: files go into a hidden staging directory beside
// the target and are moved into it on commit(). Without commit() the staging directory is removed. A
// process killed outright (SIGKILL, a power cut) leaves its staging directory behind; the next
// StagedOutput of the same target finds it by the marker file inside (the target and the process id),
// removes it once that process is gone, and says so.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace flapsim {

class StagedOutput {
 public:
  using Note = std::function<void(const std::string&)>;

  // Throws InputError naming `target` if it is a file, or if its parent cannot be created or written.
  // `note` hears of each stale staging directory of `target` removed.
  explicit StagedOutput(std::filesystem::path target, const Note& note = {});
  ~StagedOutput();
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;

  // Path of `file` inside the staging directory (subdirectories are created on demand).
  std::filesystem::path file(const std::string& name) const;
  const std::filesystem::path& target() const { return target_; }
  // Moves every staged file into the target directory (created if missing), replacing files of the
  // same name; other files already in the target stay.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

// The marker a staging directory holds until commit: "<pid>\n<absolute target>\n".
inline constexpr const char* kStagingMarker = ".flapsim-staging";

}  // namespace flapsim
