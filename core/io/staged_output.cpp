#include "core/io/staged_output.hpp"

#include <random>
#include <system_error>

#include "core/common/errors.hpp"

namespace fs = std::filesystem;

namespace flapsim {

StagedOutput::StagedOutput(fs::path target) : target_(std::move(target)) {
  std::error_code ec;
  if (fs::exists(target_, ec) && !fs::is_directory(target_, ec))
    throw InputError(target_.string(), 0, "output path exists and is not a directory");
  fs::path parent = fs::absolute(target_, ec).parent_path();
  fs::create_directories(parent, ec);
  if (ec) throw InputError(parent.string(), 0, "cannot create output directory: " + ec.message());
  std::random_device rd;
  for (int attempt = 0; attempt < 16; ++attempt) {
    fs::path candidate = parent / (".flapsim-staging-" + std::to_string(rd()));
    if (fs::create_directory(candidate, ec)) {
      staging_ = candidate;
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
