#pragma once
// Envisat inputs of Sagnières & Sharf (2018) §II.B for tests and benchmarks: the 7 May 2013 TLE,
// inertia (eq. 27) and magnetic (eq. 28) tensors, ω = 2.9 deg/s along body z, 30° from the negative
// orbit normal. The surface model is an approximate box-wing (bus 10 × 2.6 × 2.8 m, ASAR antenna
// 10 × 1.3 m, solar array 14 × 5 m at 22° to the x-y plane), not the paper's 28-triangle model.
#include <Eigen/Geometry>

#include <vector>

#include "dynamics/attitude/quaternion.hpp"
#include "dynamics/environment/orbit_environment.hpp"
#include "dynamics/torques/aerodynamic.hpp"

namespace glint::envisat {

inline const char* kTle1 = "1 27386U 02009A   13127.45641789  .00000089  00000-0  44087-4 0  3555";
inline const char* kTle2 = "2 27386  98.4303 196.5510 0001204  87.6383 272.4946 14.37606880585289";

inline Eigen::Matrix3d inertia() {
  Eigen::Matrix3d I;
  I << 17023.3, 397.1, -2171.4, 397.1, 124825.7, 344.2, -2171.4, 344.2, 129112.2;
  return I;
}
inline Eigen::Matrix3d magnetic_tensor() { return Eigen::Vector3d(931500, 1059000, 1059000).asDiagonal(); }

inline void add_quad(std::vector<AeroFacet>& f, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                     const Eigen::Vector3d& d) {
  f.push_back(aero_facet_from_triangle(a, b, c));
  f.push_back(aero_facet_from_triangle(a, c, d));
}

inline std::vector<AeroFacet> facets() {
  std::vector<AeroFacet> f;
  const double X = 5, Y = 1.3, Z = 1.4;
  auto v = [](double x, double y, double z) { return Eigen::Vector3d(x, y, z); };
  add_quad(f, v(X, -Y, -Z), v(X, Y, -Z), v(X, Y, Z), v(X, -Y, Z));      // +x
  add_quad(f, v(-X, -Y, -Z), v(-X, -Y, Z), v(-X, Y, Z), v(-X, Y, -Z));  // −x
  add_quad(f, v(-X, Y, -Z), v(-X, Y, Z), v(X, Y, Z), v(X, Y, -Z));      // +y
  add_quad(f, v(-X, -Y, -Z), v(X, -Y, -Z), v(X, -Y, Z), v(-X, -Y, Z));  // −y
  add_quad(f, v(-X, -Y, Z), v(X, -Y, Z), v(X, Y, Z), v(-X, Y, Z));      // +z
  add_quad(f, v(-X, -Y, -Z), v(-X, Y, -Z), v(X, Y, -Z), v(X, -Y, -Z));  // −z
  // ASAR antenna below the bus (both faces), solar array beyond −x tilted 22° about x (both faces).
  const double za = -Z - 0.2, ya = 0.65;
  add_quad(f, v(-X, -ya, za), v(-X, ya, za), v(X, ya, za), v(X, -ya, za));
  add_quad(f, v(-X, -ya, za), v(X, -ya, za), v(X, ya, za), v(-X, ya, za));
  const double c = std::cos(22 * M_PI / 180) * 2.5, s = std::sin(22 * M_PI / 180) * 2.5;
  add_quad(f, v(-19, -c, -s), v(-5, -c, -s), v(-5, c, s), v(-19, c, s));
  add_quad(f, v(-19, -c, -s), v(-19, c, s), v(-5, c, s), v(-5, -c, -s));
  return f;
}

/// q0, ω0: body z along ω, 30° from −ĥ_orbit (tilted about the radial direction).
inline void initial_state(const OrbitEnvironment& env, const Epoch& t0, Eigen::Quaterniond& q0, Eigen::Vector3d& w0) {
  const EnvironmentSample e = env.at(t0);
  const Eigen::Vector3d r = e.r_sat_gcrs_m, v = e.v_sat_gcrs_mps;
  const Eigen::Vector3d h = r.cross(v).normalized(), rhat = r.normalized();
  const Eigen::Vector3d z = Eigen::AngleAxisd(30 * M_PI / 180, rhat) * (-h);
  const Eigen::Vector3d x = z.cross(rhat).normalized(), y = z.cross(x);
  Eigen::Matrix3d R;
  R.row(0) = x.transpose();
  R.row(1) = y.transpose();
  R.row(2) = z.transpose();
  q0 = quaternion_from_body_from_inertial(R);
  w0 = Eigen::Vector3d(0, 0, 2.9 * M_PI / 180);
}

}  // namespace glint::envisat
