#include "server/cli/output_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "dynamics/core/error.hpp"
#include "dynamics/util/input_file.hpp"
#include "server/cli/output_file.hpp"

namespace glint::cli {
namespace fs = std::filesystem;
namespace {

const char* const kManifest = "manifest.json";
const char* const kOutputs[] = {"lightcurve.csv", "lightcurve.json", "lightcurve.png"};

// frames/frame_* (path-traced) and frames/overlay_* (the raster overlay view); temporary
// files there start with '.' and are not frames.
bool is_frame(const fs::path& p) {
  const std::string n = p.filename().string();
  return n.rfind("frame_", 0) == 0 || n.rfind("overlay_", 0) == 0;
}

}  // namespace

OutputFolder::OutputFolder(const std::string& dir, const std::string& flag) : dir_(dir) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (!fs::is_directory(dir_, ec))
    throw InputError(ErrorCode::io_error, flag, "cannot create the output folder '" + printable(dir_) + "'");
  const std::string lock = (fs::path(dir_) / ".glint.lock").string();
  fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd_ < 0) throw InputError(ErrorCode::io_error, flag, "cannot write in '" + printable(dir_) + "': " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    fd_ = -1;
    throw InputError(ErrorCode::output_busy, flag, "another glint run is writing to '" + printable(dir_) +
                                              "'; wait for it to finish or choose another --out");
  }
}

OutputFolder::~OutputFolder() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

void OutputFolder::supersede() const {
  std::error_code ec;
  const fs::path dir(dir_);
  std::vector<fs::path> stale;
  // What the previous run said it wrote (only names inside this folder).
  try {
    std::ifstream in(dir / kManifest);
    if (in) {
      const auto m = nlohmann::json::parse(in);
      for (const auto& f : m.at("files")) {
        const fs::path rel = fs::path(f.get<std::string>()).lexically_normal();
        if (!rel.is_relative() || rel.empty() || *rel.begin() == "..") continue;
        stale.push_back(dir / rel);
      }
    }
  } catch (const std::exception&) {
    // An unreadable manifest is replaced below; the known names still go.
  }
  fs::remove(dir / kManifest, ec);
  for (const char* n : kOutputs) stale.push_back(dir / n);
  if (fs::is_directory(dir / "frames", ec))
    for (const auto& e : fs::directory_iterator(dir / "frames", ec))
      if (e.is_regular_file() && is_frame(e.path())) stale.push_back(e.path());
  for (const auto& p : stale) fs::remove(p, ec);
}

void OutputFolder::write_manifest(const std::string& glint_version) const {
  std::error_code ec;
  const fs::path dir(dir_);
  std::vector<std::string> files;
  for (const char* n : kOutputs)
    if (fs::is_regular_file(dir / n, ec)) files.push_back(n);
  if (fs::is_directory(dir / "frames", ec)) {
    std::vector<std::string> frames;
    for (const auto& e : fs::directory_iterator(dir / "frames", ec))
      if (e.is_regular_file() && is_frame(e.path())) frames.push_back("frames/" + e.path().filename().string());
    std::sort(frames.begin(), frames.end());
    files.insert(files.end(), frames.begin(), frames.end());
  }
  OutputFile out((dir / kManifest).string(), "--out");
  out.open() << nlohmann::json{{"format", "glint.manifest/1"}, {"glint_version", glint_version}, {"files", files}}.dump(2) << "\n";
  out.commit();
}

}  // namespace glint::cli
