#include "core/io/staged_output.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <random>
#include <system_error>

#include "core/common/errors.hpp"

namespace fs = std::filesystem;

namespace flapsim {
namespace {

constexpr const char* kStagingPrefix = ".flapsim-staging-";

bool process_alive(long pid) { return pid > 0 && (kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

// Removes the staging directories in `parent` that a process now gone left for `target`.
void remove_stale_staging(const fs::path& parent, const fs::path& target, const StagedOutput::Note& note) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(parent, ec)) {
    if (entry.path().filename().string().rfind(kStagingPrefix, 0) != 0 || !entry.is_directory(ec)) continue;
    std::ifstream marker(entry.path() / kStagingMarker);
    long pid = 0;
    std::string staged_for;
    if (!(marker >> pid) || !std::getline(marker >> std::ws, staged_for) || fs::path(staged_for) != target) continue;
    if (process_alive(pid)) continue;  // another run into the same target, still going
    fs::remove_all(entry.path(), ec);
    if (!ec && note)
      note("removed " + entry.path().string() + ", left by an earlier run into " + target.string() +
           " that was killed before it finished (process " + std::to_string(pid) + ")");
  }
}

}  // namespace

StagedOutput::StagedOutput(fs::path target, const Note& note) : target_(std::move(target)) {
  std::error_code ec;
  if (fs::exists(target_, ec) && !fs::is_directory(target_, ec))
    throw InputError(target_.string(), 0, "output path exists and is not a directory");
  const fs::path absolute = fs::absolute(target_, ec).lexically_normal();
  const fs::path parent = absolute.parent_path();
  fs::create_directories(parent, ec);
  if (ec) throw InputError(parent.string(), 0, "cannot create output directory: " + ec.message());
  remove_stale_staging(parent, absolute, note);
  std::random_device rd;
  for (int attempt = 0; attempt < 16; ++attempt) {
    fs::path candidate = parent / (kStagingPrefix + std::to_string(rd()));
    if (fs::create_directory(candidate, ec)) {
      staging_ = candidate;
      std::ofstream(staging_ / kStagingMarker) << getpid() << "\n" << absolute.string() << "\n";
      return;
    }
  }
  throw InputError(parent.string(), 0, "cannot write into the output directory's parent");
}

StagedOutput::~StagedOutput() {
  std::error_code ec;
  if (!staging_.empty()) fs::remove_all(staging_, ec);
}

fs::path StagedOutput::file(const std::string& name) const {
  fs::path p = staging_ / name;
  std::error_code ec;
  fs::create_directories(p.parent_path(), ec);
  return p;
}

void StagedOutput::commit() {
  if (committed_) return;
  std::error_code ec;
  fs::remove(staging_ / kStagingMarker, ec);
  if (!fs::exists(target_, ec)) {
    fs::rename(staging_, target_, ec);
    if (!ec) {
      staging_.clear();
      committed_ = true;
      return;
    }
  }
  fs::create_directories(target_, ec);
  if (ec) throw InputError(target_.string(), 0, "cannot create output directory: " + ec.message());
  for (const auto& entry : fs::recursive_directory_iterator(staging_)) {
    const fs::path dest = target_ / fs::relative(entry.path(), staging_);
    if (entry.is_directory()) {
      fs::create_directories(dest, ec);
    } else {
      fs::rename(entry.path(), dest, ec);
    }
    if (ec) throw InputError(dest.string(), 0, "cannot move output into place: " + ec.message());
  }
  committed_ = true;
}

}  // namespace flapsim
