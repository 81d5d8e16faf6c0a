#include "dynamics/environment/geopotential.hpp"

#include <fstream>
#include <sstream>

#include "dynamics/core/error.hpp"

namespace glint {

Geopotential Geopotential::load(const std::string& path, int max_degree) {
  if (max_degree < 0 || max_degree > kMaxHarmonicDegree)
    throw InputError(ErrorCode::invalid_value, path, "geopotential degree must be 0.." + std::to_string(kMaxHarmonicDegree));
  std::ifstream in(path);
  if (!in) throw InputError(ErrorCode::file_not_found, path, "cannot open geopotential coefficient file");
  Geopotential g;
  g.k_.resize(max_degree);
  g.k_.C(0, 0) = 1.0;
  int found = 0;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    std::istringstream ls(line);
    if (line[0] == '#') {
      std::string hash, key;
      double v;
      if (ls >> hash >> key >> v) {
        if (key == "GM_m3ps2") g.gm_ = v;
        if (key == "R_ref_m") g.r_ref_ = v;
      }
      continue;
    }
    int n, m;
    double c, s;
    if (!(ls >> n >> m >> c >> s) || m < 0 || m > n)
      throw InputError(ErrorCode::invalid_file, path + ":" + std::to_string(lineno), "expected 'n m C S'");
    if (n > max_degree) continue;
    const double f = full_normalisation(n, m);
    g.k_.C(n, m) = c * f;
    g.k_.S(n, m) = s * f;
    if (n == max_degree) ++found;
  }
  if (!(g.gm_ > 0) || !(g.r_ref_ > 0)) throw InputError(ErrorCode::invalid_file, path, "missing '# GM_m3ps2' or '# R_ref_m' header");
  if (found < max_degree + 1)
    throw InputError(ErrorCode::invalid_value, path, "file has fewer coefficients than degree " + std::to_string(max_degree));
  return g;
}

Geopotential Geopotential::central(double gm, double r_ref) {
  Geopotential g;
  g.k_.resize(0);
  g.k_.C(0, 0) = 1.0;
  g.gm_ = gm;
  g.r_ref_ = r_ref;
  return g;
}

double Geopotential::potential(const Eigen::Vector3d& r) const { return gm_ / r_ref_ * harmonic_sum(k_, r_ref_, r); }
Eigen::Vector3d Geopotential::acceleration(const Eigen::Vector3d& r) const {
  return gm_ / r_ref_ * harmonic_gradient(k_, r_ref_, r);
}
Eigen::Matrix3d Geopotential::gravity_gradient(const Eigen::Vector3d& r) const {
  return gm_ / r_ref_ * harmonic_gradient_jacobian(k_, r_ref_, r);
}

}  // namespace glint
