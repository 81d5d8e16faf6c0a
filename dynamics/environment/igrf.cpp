#include "dynamics/environment/igrf.hpp"

#include <fstream>
#include <sstream>

#include "dynamics/core/error.hpp"

namespace glint {

Igrf Igrf::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(ErrorCode::file_not_found, path, "cannot open IGRF .shc file");
  Igrf f;
  std::string line;
  bool have_header = false, have_years = false;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    if (!have_header) {
      int nmin, nmax, ntimes;
      if (!(ls >> nmin >> nmax >> ntimes)) throw InputError(ErrorCode::invalid_file, path + ":" + std::to_string(lineno), "bad .shc header");
      if (nmax < 1 || nmax > kMaxHarmonicDegree) throw InputError(ErrorCode::invalid_file, path, "unsupported IGRF degree");
      f.degree_ = nmax;
      f.epochs_.resize(ntimes);
      for (auto& e : f.epochs_) e.resize(nmax);
      have_header = true;
      continue;
    }
    if (!have_years) {
      double y;
      while (ls >> y) f.years_.push_back(y);
      if (f.years_.size() != f.epochs_.size())
        throw InputError(ErrorCode::invalid_file, path + ":" + std::to_string(lineno), "epoch count differs from header");
      have_years = true;
      continue;
    }
    int n, m;
    if (!(ls >> n >> m) || n < 1 || n > f.degree_ || std::abs(m) > n)
      throw InputError(ErrorCode::invalid_file, path + ":" + std::to_string(lineno), "expected 'n m values…'");
    const double norm = schmidt_normalisation(n, std::abs(m)) * 1e-9;  // nT → T
    for (auto& e : f.epochs_) {
      double v;
      if (!(ls >> v)) throw InputError(ErrorCode::invalid_file, path + ":" + std::to_string(lineno), "missing coefficient value");
      (m >= 0 ? e.C(n, m) : e.S(n, -m)) = v * norm;
    }
  }
  if (f.years_.size() < 2) throw InputError(ErrorCode::invalid_file, path, "no coefficient epochs");
  return f;
}

HarmonicCoefficients Igrf::coefficients_at(double year) const {
  if (!(year >= years_.front() && year <= years_.back())) {
    std::ostringstream os;
    os << "IGRF is defined for " << years_.front() << "-" << years_.back() << ", not " << year;
    throw InputError(ErrorCode::out_of_range, "", os.str());
  }
  size_t i = 0;
  while (i + 2 < years_.size() && year > years_[i + 1]) ++i;
  const double f = (year - years_[i]) / (years_[i + 1] - years_[i]);
  HarmonicCoefficients k = epochs_[i];
  for (size_t j = 0; j < k.c.size(); ++j) {
    k.c[j] = (1 - f) * epochs_[i].c[j] + f * epochs_[i + 1].c[j];
    k.s[j] = (1 - f) * epochs_[i].s[j] + f * epochs_[i + 1].s[j];
  }
  return k;
}

Eigen::Vector3d Igrf::field_itrs(const HarmonicCoefficients& k, const Eigen::Vector3d& r) {
  return -kReferenceRadius_m * harmonic_gradient(k, kReferenceRadius_m, r);
}

double decimal_year(double tt_s) { return 2000.0 + (tt_s + 43200.0) / (365.25 * 86400.0);  /* J2000.0 = 2000 Jan 1.5 */ }

}  // namespace glint
