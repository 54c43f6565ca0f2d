// An output directory that is never left half-written: files go into a hidden staging directory beside
// the target and are moved into it on commit(). Without commit() the staging directory is removed.
#pragma once

#include <filesystem>
#include <string>

namespace flapsim {

class StagedOutput {
 public:
  // Throws InputError naming `target` if it is a file, or if its parent cannot be created or written.
  explicit StagedOutput(std::filesystem::path target);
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

}  // namespace flapsim
