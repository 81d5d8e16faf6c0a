// DAF/SPK reading after NAIF's "DAF Required Reading" and "SPK Required Reading" (type 2).
#include "dynamics/ephemeris/spk.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "dynamics/core/error.hpp"
#include "dynamics/util/input_file.hpp"
#include "dynamics/time/time_scales.hpp"

namespace glint {
namespace {
constexpr std::size_t kRecord = 1024;

// TDB seconds past J2000 as an ISO-8601 UTC string, for messages.
std::string et_to_iso(double et) {
  if (!std::isfinite(et) || std::fabs(et) > 3.0e10) return std::to_string(et) + " s TDB past J2000";
  double days = std::floor(et / kSecondsPerDay);
  try {
    return format_iso8601_utc(from_jd(kJ2000_jd + days, (et - days * kSecondsPerDay) / kSecondsPerDay, TimeScale::tdb), 0);
  } catch (const std::exception&) {
    return std::to_string(et) + " s TDB past J2000";
  }
}

template <class T>
T read_raw(const std::vector<unsigned char>& b, std::size_t off, bool swap) {
  unsigned char tmp[sizeof(T)];
  std::memcpy(tmp, b.data() + off, sizeof(T));
  if (swap)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(tmp[i], tmp[sizeof(T) - 1 - i]);
  T v;
  std::memcpy(&v, tmp, sizeof(T));
  return v;
}

bool host_little_endian() {
  const std::uint16_t one = 1;
  unsigned char c;
  std::memcpy(&c, &one, 1);
  return c == 1;
}
}  // namespace

SpkKernel::SpkKernel(const std::string& path) : path_(path) {
  check_input_file(path, path, "SPK kernel", kMaxBinaryFileBytes);
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(ErrorCode::file_not_found, path, "cannot open the SPK kernel");
  bytes_.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  auto bad = [&](const std::string& why) { throw InputError(ErrorCode::invalid_file, path, why); };
  if (bytes_.size() < 3 * kRecord) bad("file too short for a DAF (" + std::to_string(bytes_.size()) + " bytes)");
  if (std::memcmp(bytes_.data(), "DAF/SPK ", 8) != 0) bad("not a DAF/SPK file (expected 'DAF/SPK ' at byte 0)");
  std::string fmt(reinterpret_cast<const char*>(bytes_.data()) + 88, 8);
  bool file_little;
  if (fmt == "LTL-IEEE") file_little = true;
  else if (fmt == "BIG-IEEE") file_little = false;
  else bad("unsupported binary format '" + fmt + "' (expected LTL-IEEE or BIG-IEEE)");
  swap_ = file_little != host_little_endian();
  const int nd = read_raw<std::int32_t>(bytes_, 8, swap_);
  const int ni = read_raw<std::int32_t>(bytes_, 12, swap_);
  int fward = read_raw<std::int32_t>(bytes_, 76, swap_);
  if (nd != 2 || ni != 6) bad("SPK summaries must have ND = 2, NI = 6, got " + std::to_string(nd) + ", " + std::to_string(ni));
  const std::size_t ss = static_cast<std::size_t>(nd + (ni + 1) / 2);  // summary size in doubles
  int guard = 0;
  while (fward > 0) {
    if (++guard > 100000) bad("summary records form a loop");
    const std::size_t off = static_cast<std::size_t>(fward - 1) * kRecord;
    if (off + kRecord > bytes_.size()) bad("summary record " + std::to_string(fward) + " beyond the end of the file");
    const double next = read_raw<double>(bytes_, off, swap_);
    const int nsum = static_cast<int>(read_raw<double>(bytes_, off + 16, swap_));
    if (nsum < 0 || static_cast<std::size_t>(nsum) * ss + 3 > 128) bad("bad summary count in record " + std::to_string(fward));
    for (int i = 0; i < nsum; ++i) {
      const std::size_t so = off + 24 + static_cast<std::size_t>(i) * ss * 8;
      Segment s;
      s.start_et_s = read_raw<double>(bytes_, so, swap_);
      s.end_et_s = read_raw<double>(bytes_, so + 8, swap_);
      s.target = read_raw<std::int32_t>(bytes_, so + 16, swap_);
      s.center = read_raw<std::int32_t>(bytes_, so + 20, swap_);
      s.frame = read_raw<std::int32_t>(bytes_, so + 24, swap_);
      s.type = read_raw<std::int32_t>(bytes_, so + 28, swap_);
      int b = read_raw<std::int32_t>(bytes_, so + 32, swap_), e = read_raw<std::int32_t>(bytes_, so + 36, swap_);
      if (b < 1 || e < b || static_cast<std::size_t>(e) * 8 > bytes_.size())
        bad("segment " + std::to_string(s.target) + "→" + std::to_string(s.center) + " has addresses outside the file");
      s.begin_word = static_cast<std::size_t>(b);
      s.end_word = static_cast<std::size_t>(e);
      if (s.type == 2) {
        double rsize = word(s.end_word - 1), n = word(s.end_word);
        if (!(rsize >= 5) || !(n >= 1) || (static_cast<std::size_t>(rsize) - 2) % 3 != 0 ||
            s.begin_word + static_cast<std::size_t>(rsize * n) + 3 != s.end_word)
          bad("type-2 segment " + std::to_string(s.target) + " has an inconsistent directory");
      }
      segments_.push_back(s);
    }
    fward = static_cast<int>(next);
  }
  if (segments_.empty()) bad("no segments");
}

double SpkKernel::word(std::size_t addr) const { return read_raw<double>(bytes_, (addr - 1) * 8, swap_); }

Eigen::Vector3d SpkKernel::evaluate_km(const Segment& s, double et) const {
  const double init = word(s.end_word - 3), intlen = word(s.end_word - 2);
  const std::size_t rsize = static_cast<std::size_t>(word(s.end_word - 1));
  const std::size_t n = static_cast<std::size_t>(word(s.end_word));
  double idx = std::floor((et - init) / intlen);
  std::size_t i = idx < 0 ? 0 : static_cast<std::size_t>(idx);
  if (i >= n) i = n - 1;  // the end of the last interval belongs to it
  const std::size_t rec = s.begin_word + i * rsize;
  const double mid = word(rec), radius = word(rec + 1);
  const double x = (et - mid) / radius;
  const std::size_t nc = (rsize - 2) / 3;
  Eigen::Vector3d out;
  for (int k = 0; k < 3; ++k) {
    // Clenshaw recurrence for Σ c_j T_j(x)
    double b1 = 0, b2 = 0;
    const std::size_t c0 = rec + 2 + static_cast<std::size_t>(k) * nc;
    for (std::size_t j = nc; j-- > 1;) {
      double b0 = 2 * x * b1 - b2 + word(c0 + j);
      b2 = b1;
      b1 = b0;
    }
    out[k] = x * b1 - b2 + word(c0);
  }
  return out;
}

Eigen::Vector3d SpkKernel::relative_to_ssb_km(int body, double et) const {
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  int guard = 0;
  while (body != 0) {
    const Segment* found = nullptr;
    bool any = false;
    std::ostringstream cover;
    for (auto it = segments_.rbegin(); it != segments_.rend(); ++it) {  // later segments take precedence
      if (it->target != body || it->type != 2) continue;
      any = true;
      cover << " [" << et_to_iso(it->start_et_s) << ", " << et_to_iso(it->end_et_s) << "]";
      if (et >= it->start_et_s && et <= it->end_et_s) {
        found = &*it;
        break;
      }
    }
    if (!found) {
      std::ostringstream os;
      if (!any)
        os << "SPK kernel " << path_ << " has no type-2 segment for body " << body;
      else
        os << "SPK kernel " << path_ << ": body " << body << " not covered at " << et_to_iso(et) << "; coverage" << cover.str();
      throw ComputeError(ErrorCode::spk_coverage, os.str());
    }
    r += evaluate_km(*found, et);
    body = found->center;
    if (++guard > 20) throw ComputeError(ErrorCode::spk_chain, "SPK segment centres form a loop in " + path_);
  }
  return r;
}

Eigen::Vector3d SpkKernel::position_m(int target, int center, double et) const {
  return (relative_to_ssb_km(target, et) - relative_to_ssb_km(center, et)) * 1e3;
}

Eigen::Vector3d SpkKernel::position_m(int target, int center, const Epoch& t) const {
  auto [d1, d2] = to_jd(t, TimeScale::tdb);
  const double et = ((d1 - kJ2000_jd) + d2) * kSecondsPerDay;
  return position_m(target, center, et);
}

}  // namespace glint
