// SGP4/SDP4 after Vallado et al. (2006) and their 2020 C++ revision. Variable names follow the
// reference so each line can be checked against it; `why` comments mark the "sgp4fix" choices.
#include "dynamics/orbit/sgp4.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace glint {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kX2o3 = 2.0 / 3.0;

struct Dscom {
  double snodm, cnodm, sinim, cosim, sinomm, cosomm, day, e3, ee2, em, emsq, gam, peo, pgho, pho, pinco, plo, rtemsq,
      se2, se3, sgh2, sgh3, sgh4, sh2, sh3, si2, si3, sl2, sl3, sl4, s1, s2, s3, s4, s5, s6, s7, ss1, ss2, ss3, ss4,
      ss5, ss6, ss7, sz1, sz2, sz3, sz11, sz12, sz13, sz21, sz22, sz23, sz31, sz32, sz33, xgh2, xgh3, xgh4, xh2, xh3,
      xi2, xi3, xl2, xl3, xl4, nm, z1, z2, z3, z11, z12, z13, z21, z22, z23, z31, z32, z33, zmol, zmos;
};

// Deep-space common terms: lunar and solar perturbation coefficients at epoch.
Dscom dscom(double epoch, double ep, double argpp, double tc, double inclp, double nodep, double np) {
  constexpr double zes = 0.01675, zel = 0.05490, c1ss = 2.9864797e-6, c1l = 4.7968065e-7, zsinis = 0.39785416,
                   zcosis = 0.91744867, zcosgs = 0.1945905, zsings = -0.98088458;
  Dscom d{};
  d.nm = np;
  d.em = ep;
  d.snodm = std::sin(nodep);
  d.cnodm = std::cos(nodep);
  d.sinomm = std::sin(argpp);
  d.cosomm = std::cos(argpp);
  d.sinim = std::sin(inclp);
  d.cosim = std::cos(inclp);
  d.emsq = d.em * d.em;
  double betasq = 1.0 - d.emsq;
  d.rtemsq = std::sqrt(betasq);

  d.peo = d.pinco = d.plo = d.pgho = d.pho = 0.0;
  d.day = epoch + 18261.5 + tc / 1440.0;
  double xnodce = std::fmod(4.5236020 - 9.2422029e-4 * d.day, kTwoPi);
  double stem = std::sin(xnodce), ctem = std::cos(xnodce);
  double zcosil = 0.91375164 - 0.03568096 * ctem;
  double zsinil = std::sqrt(1.0 - zcosil * zcosil);
  double zsinhl = 0.089683511 * stem / zsinil;
  double zcoshl = std::sqrt(1.0 - zsinhl * zsinhl);
  d.gam = 5.8351514 + 0.0019443680 * d.day;
  double zx = 0.39785416 * stem / zsinil;
  double zy = zcoshl * ctem + 0.91744867 * zsinhl * stem;
  zx = std::atan2(zx, zy);
  zx = d.gam + zx - xnodce;
  double zcosgl = std::cos(zx), zsingl = std::sin(zx);

  double zcosg = zcosgs, zsing = zsings, zcosi = zcosis, zsini = zsinis, zcosh = d.cnodm, zsinh = d.snodm;
  double cc = c1ss;
  double xnoi = 1.0 / d.nm;
  const double emsq = d.emsq, cosim = d.cosim, sinim = d.sinim, sinomm = d.sinomm, cosomm = d.cosomm, em = d.em;

  for (int lsflg = 1; lsflg <= 2; ++lsflg) {
    double a1 = zcosg * zcosh + zsing * zcosi * zsinh;
    double a3 = -zsing * zcosh + zcosg * zcosi * zsinh;
    double a7 = -zcosg * zsinh + zsing * zcosi * zcosh;
    double a8 = zsing * zsini;
    double a9 = zsing * zsinh + zcosg * zcosi * zcosh;
    double a10 = zcosg * zsini;
    double a2 = cosim * a7 + sinim * a8;
    double a4 = cosim * a9 + sinim * a10;
    double a5 = -sinim * a7 + cosim * a8;
    double a6 = -sinim * a9 + cosim * a10;

    double x1 = a1 * cosomm + a2 * sinomm;
    double x2 = a3 * cosomm + a4 * sinomm;
    double x3 = -a1 * sinomm + a2 * cosomm;
    double x4 = -a3 * sinomm + a4 * cosomm;
    double x5 = a5 * sinomm;
    double x6 = a6 * sinomm;
    double x7 = a5 * cosomm;
    double x8 = a6 * cosomm;

    d.z31 = 12.0 * x1 * x1 - 3.0 * x3 * x3;
    d.z32 = 24.0 * x1 * x2 - 6.0 * x3 * x4;
    d.z33 = 12.0 * x2 * x2 - 3.0 * x4 * x4;
    d.z1 = 3.0 * (a1 * a1 + a2 * a2) + d.z31 * emsq;
    d.z2 = 6.0 * (a1 * a3 + a2 * a4) + d.z32 * emsq;
    d.z3 = 3.0 * (a3 * a3 + a4 * a4) + d.z33 * emsq;
    d.z11 = -6.0 * a1 * a5 + emsq * (-24.0 * x1 * x7 - 6.0 * x3 * x5);
    d.z12 = -6.0 * (a1 * a6 + a3 * a5) + emsq * (-24.0 * (x2 * x7 + x1 * x8) - 6.0 * (x3 * x6 + x4 * x5));
    d.z13 = -6.0 * a3 * a6 + emsq * (-24.0 * x2 * x8 - 6.0 * x4 * x6);
    d.z21 = 6.0 * a2 * a5 + emsq * (24.0 * x1 * x5 - 6.0 * x3 * x7);
    d.z22 = 6.0 * (a4 * a5 + a2 * a6) + emsq * (24.0 * (x2 * x5 + x1 * x6) - 6.0 * (x4 * x7 + x3 * x8));
    d.z23 = 6.0 * a4 * a6 + emsq * (24.0 * x2 * x6 - 6.0 * x4 * x8);
    d.z1 = d.z1 + d.z1 + betasq * d.z31;
    d.z2 = d.z2 + d.z2 + betasq * d.z32;
    d.z3 = d.z3 + d.z3 + betasq * d.z33;
    d.s3 = cc * xnoi;
    d.s2 = -0.5 * d.s3 / d.rtemsq;
    d.s4 = d.s3 * d.rtemsq;
    d.s1 = -15.0 * em * d.s4;
    d.s5 = x1 * x3 + x2 * x4;
    d.s6 = x2 * x3 + x1 * x4;
    d.s7 = x2 * x4 - x1 * x3;

    if (lsflg == 1) {  // first pass is the Sun; keep its terms, then do the Moon
      d.ss1 = d.s1; d.ss2 = d.s2; d.ss3 = d.s3; d.ss4 = d.s4; d.ss5 = d.s5; d.ss6 = d.s6; d.ss7 = d.s7;
      d.sz1 = d.z1; d.sz2 = d.z2; d.sz3 = d.z3;
      d.sz11 = d.z11; d.sz12 = d.z12; d.sz13 = d.z13;
      d.sz21 = d.z21; d.sz22 = d.z22; d.sz23 = d.z23;
      d.sz31 = d.z31; d.sz32 = d.z32; d.sz33 = d.z33;
      zcosg = zcosgl;
      zsing = zsingl;
      zcosi = zcosil;
      zsini = zsinil;
      zcosh = zcoshl * d.cnodm + zsinhl * d.snodm;
      zsinh = d.snodm * zcoshl - d.cnodm * zsinhl;
      cc = c1l;
    }
  }

  d.zmol = std::fmod(4.7199672 + 0.22997150 * d.day - d.gam, kTwoPi);
  d.zmos = std::fmod(6.2565837 + 0.017201977 * d.day, kTwoPi);

  d.se2 = 2.0 * d.ss1 * d.ss6;
  d.se3 = 2.0 * d.ss1 * d.ss7;
  d.si2 = 2.0 * d.ss2 * d.sz12;
  d.si3 = 2.0 * d.ss2 * (d.sz13 - d.sz11);
  d.sl2 = -2.0 * d.ss3 * d.sz2;
  d.sl3 = -2.0 * d.ss3 * (d.sz3 - d.sz1);
  d.sl4 = -2.0 * d.ss3 * (-21.0 - 9.0 * emsq) * zes;
  d.sgh2 = 2.0 * d.ss4 * d.sz32;
  d.sgh3 = 2.0 * d.ss4 * (d.sz33 - d.sz31);
  d.sgh4 = -18.0 * d.ss4 * zes;
  d.sh2 = -2.0 * d.ss2 * d.sz22;
  d.sh3 = -2.0 * d.ss2 * (d.sz23 - d.sz21);

  d.ee2 = 2.0 * d.s1 * d.s6;
  d.e3 = 2.0 * d.s1 * d.s7;
  d.xi2 = 2.0 * d.s2 * d.z12;
  d.xi3 = 2.0 * d.s2 * (d.z13 - d.z11);
  d.xl2 = -2.0 * d.s3 * d.z2;
  d.xl3 = -2.0 * d.s3 * (d.z3 - d.z1);
  d.xl4 = -2.0 * d.s3 * (-21.0 - 9.0 * emsq) * zel;
  d.xgh2 = 2.0 * d.s4 * d.z32;
  d.xgh3 = 2.0 * d.s4 * (d.z33 - d.z31);
  d.xgh4 = -18.0 * d.s4 * zel;
  d.xh2 = -2.0 * d.s2 * d.z22;
  d.xh3 = -2.0 * d.s2 * (d.z23 - d.z21);
  return d;
}
}  // namespace

const char* sgp4_status_name(Sgp4Status s) {
  switch (s) {
    case Sgp4Status::ok: return "ok";
    case Sgp4Status::mean_eccentricity: return "mean_eccentricity";
    case Sgp4Status::mean_motion: return "mean_motion";
    case Sgp4Status::perturbed_eccentricity: return "perturbed_eccentricity";
    case Sgp4Status::semi_latus_rectum: return "semi_latus_rectum";
    case Sgp4Status::suborbital_epoch: return "suborbital_epoch";
    case Sgp4Status::decayed: return "decayed";
    case Sgp4Status::time_out_of_range: return "time_out_of_range";
  }
  return "unknown";
}

ErrorCode sgp4_error_code(Sgp4Status s) {
  switch (s) {
    case Sgp4Status::mean_eccentricity: return ErrorCode::sgp4_mean_eccentricity;
    case Sgp4Status::mean_motion: return ErrorCode::sgp4_mean_motion;
    case Sgp4Status::perturbed_eccentricity: return ErrorCode::sgp4_perturbed_eccentricity;
    case Sgp4Status::semi_latus_rectum: return ErrorCode::sgp4_semi_latus_rectum;
    case Sgp4Status::suborbital_epoch: return ErrorCode::sgp4_suborbital_epoch;
    case Sgp4Status::decayed: return ErrorCode::sgp4_decayed;
    case Sgp4Status::time_out_of_range: return ErrorCode::sgp4_time_out_of_range;
    case Sgp4Status::ok: break;
  }
  GLINT_CHECK(false, "sgp4_error_code: status " + std::to_string(int(s)) + " is not an error");
}

double gstime_1982_rad(double jd_ut1) {
  double tut1 = (jd_ut1 - 2451545.0) / 36525.0;
  double temp = -6.2e-6 * tut1 * tut1 * tut1 + 0.093104 * tut1 * tut1 + (876600.0 * 3600 + 8640184.812866) * tut1 +
                67310.54841;  // [s]
  temp = std::fmod(temp * (kPi / 180.0) / 240.0, kTwoPi);  // 360/86400 = 1/240, to rad
  if (temp < 0.0) temp += kTwoPi;
  return temp;
}

Sgp4::Sgp4(const Sgp4Elements& el, Sgp4Gravity gravity, Sgp4Mode mode) : el_(el), mode_(mode) {
  switch (gravity) {
    case Sgp4Gravity::wgs72old:
      mu_ = 398600.79964;
      radiusearthkm_ = 6378.135;
      xke_ = 0.0743669161;
      j2_ = 0.001082616; j3_ = -0.00000253881; j4_ = -0.00000165597;
      break;
    case Sgp4Gravity::wgs72:
      mu_ = 398600.8;
      radiusearthkm_ = 6378.135;
      xke_ = 60.0 / std::sqrt(radiusearthkm_ * radiusearthkm_ * radiusearthkm_ / mu_);
      j2_ = 0.001082616; j3_ = -0.00000253881; j4_ = -0.00000165597;
      break;
    case Sgp4Gravity::wgs84:
      mu_ = 398600.5;
      radiusearthkm_ = 6378.137;
      xke_ = 60.0 / std::sqrt(radiusearthkm_ * radiusearthkm_ * radiusearthkm_ / mu_);
      j2_ = 0.00108262998905; j3_ = -0.00000253215306; j4_ = -0.00000161098761;
      break;
  }
  tumin_ = 1.0 / xke_;
  j3oj2_ = j3_ / j2_;
  init();
}

double Sgp4::period_min() const { return kTwoPi / no_unkozai_; }

void Sgp4::init() {
  constexpr double temp4 = 1.5e-12;
  ecco_ = el_.ecco; inclo_ = el_.inclo_rad; nodeo_ = el_.nodeo_rad; argpo_ = el_.argpo_rad; mo_ = el_.mo_rad;
  bstar_ = el_.bstar;
  const double epoch = el_.epoch_days_1950;

  const double ss = 78.0 / radiusearthkm_ + 1.0;
  const double qzms2ttemp = (120.0 - 78.0) / radiusearthkm_;
  const double qzms2t = qzms2ttemp * qzms2ttemp * qzms2ttemp * qzms2ttemp;

  // ---- initl: un-Kozai the mean motion, common terms
  double eccsq = ecco_ * ecco_;
  double omeosq = 1.0 - eccsq;
  double rteosq = std::sqrt(omeosq);
  double cosio = std::cos(inclo_);
  double cosio2 = cosio * cosio;
  double ak = std::pow(xke_ / el_.no_kozai_rad_min, kX2o3);
  double d1 = 0.75 * j2_ * (3.0 * cosio2 - 1.0) / (rteosq * omeosq);
  double del = d1 / (ak * ak);
  double adel = ak * (1.0 - del * del - del * (1.0 / 3.0 + 134.0 * del * del / 81.0));
  del = d1 / (adel * adel);
  no_unkozai_ = el_.no_kozai_rad_min / (1.0 + del);
  double ao = std::pow(xke_ / no_unkozai_, kX2o3);
  double sinio = std::sin(inclo_);
  double po = ao * omeosq;
  double con42 = 1.0 - 5.0 * cosio2;
  con41_ = -con42 - cosio2 - cosio2;
  double posq = po * po;
  double rp = ao * (1.0 - ecco_);
  if (mode_ == Sgp4Mode::afspc) {
    // AFSPC's GMST from 1970-based constants (sgp4fix: kept for operational compatibility).
    double ts70 = epoch - 7305.0;
    double ds70 = std::floor(ts70 + 1.0e-8);
    double tfrac = ts70 - ds70;
    constexpr double c1 = 1.72027916940703639e-2, thgr70 = 1.7321343856509374, fk5r = 5.07551419432269442e-15;
    double c1p2p = c1 + kTwoPi;
    gsto_ = std::fmod(thgr70 + c1 * ds70 + c1p2p * tfrac + ts70 * ts70 * fk5r, kTwoPi);
    if (gsto_ < 0.0) gsto_ += kTwoPi;
  } else {
    gsto_ = gstime_1982_rad(epoch + 2433281.5);
  }

  if (omeosq >= 0.0 || no_unkozai_ >= 0.0) {
    isimp_ = 0;
    if (rp < (220.0 / radiusearthkm_ + 1.0)) isimp_ = 1;
    double sfour = ss;
    double qzms24 = qzms2t;
    double perige = (rp - 1.0) * radiusearthkm_;
    // For perigees below 156 km, s and qoms2t are altered.
    if (perige < 156.0) {
      sfour = perige - 78.0;
      if (perige < 98.0) sfour = 20.0;
      double qzms24temp = (120.0 - sfour) / radiusearthkm_;
      qzms24 = qzms24temp * qzms24temp * qzms24temp * qzms24temp;
      sfour = sfour / radiusearthkm_ + 1.0;
    }
    double pinvsq = 1.0 / posq;
    double tsi = 1.0 / (ao - sfour);
    eta_ = ao * ecco_ * tsi;
    double etasq = eta_ * eta_;
    double eeta = ecco_ * eta_;
    double psisq = std::fabs(1.0 - etasq);
    double coef = qzms24 * std::pow(tsi, 4.0);
    double coef1 = coef / std::pow(psisq, 3.5);
    double cc2 = coef1 * no_unkozai_ *
                 (ao * (1.0 + 1.5 * etasq + eeta * (4.0 + etasq)) +
                  0.375 * j2_ * tsi / psisq * con41_ * (8.0 + 3.0 * etasq * (8.0 + etasq)));
    cc1_ = bstar_ * cc2;
    double cc3 = 0.0;
    if (ecco_ > 1.0e-4) cc3 = -2.0 * coef * tsi * j3oj2_ * no_unkozai_ * sinio / ecco_;
    x1mth2_ = 1.0 - cosio2;
    cc4_ = 2.0 * no_unkozai_ * coef1 * ao * omeosq *
           (eta_ * (2.0 + 0.5 * etasq) + ecco_ * (0.5 + 2.0 * etasq) -
            j2_ * tsi / (ao * psisq) *
                (-3.0 * con41_ * (1.0 - 2.0 * eeta + etasq * (1.5 - 0.5 * eeta)) +
                 0.75 * x1mth2_ * (2.0 * etasq - eeta * (1.0 + etasq)) * std::cos(2.0 * argpo_)));
    cc5_ = 2.0 * coef1 * ao * omeosq * (1.0 + 2.75 * (etasq + eeta) + eeta * etasq);
    double cosio4 = cosio2 * cosio2;
    double temp1 = 1.5 * j2_ * pinvsq * no_unkozai_;
    double temp2 = 0.5 * temp1 * j2_ * pinvsq;
    double temp3 = -0.46875 * j4_ * pinvsq * pinvsq * no_unkozai_;
    mdot_ = no_unkozai_ + 0.5 * temp1 * rteosq * con41_ + 0.0625 * temp2 * rteosq * (13.0 - 78.0 * cosio2 + 137.0 * cosio4);
    argpdot_ = -0.5 * temp1 * con42 + 0.0625 * temp2 * (7.0 - 114.0 * cosio2 + 395.0 * cosio4) +
               temp3 * (3.0 - 36.0 * cosio2 + 49.0 * cosio4);
    double xhdot1 = -temp1 * cosio;
    nodedot_ = xhdot1 + (0.5 * temp2 * (4.0 - 19.0 * cosio2) + 2.0 * temp3 * (3.0 - 7.0 * cosio2)) * cosio;
    double xpidot = argpdot_ + nodedot_;
    omgcof_ = bstar_ * cc3 * std::cos(argpo_);
    xmcof_ = 0.0;
    if (ecco_ > 1.0e-4) xmcof_ = -kX2o3 * coef * bstar_ / eeta;
    nodecf_ = 3.5 * omeosq * xhdot1 * cc1_;
    t2cof_ = 1.5 * cc1_;
    // sgp4fix for divide by zero with xinco = 180 deg
    if (std::fabs(cosio + 1.0) > 1.5e-12)
      xlcof_ = -0.25 * j3oj2_ * sinio * (3.0 + 5.0 * cosio) / (1.0 + cosio);
    else
      xlcof_ = -0.25 * j3oj2_ * sinio * (3.0 + 5.0 * cosio) / temp4;
    aycof_ = -0.5 * j3oj2_ * sinio;
    double delmotemp = 1.0 + eta_ * std::cos(mo_);
    delmo_ = delmotemp * delmotemp * delmotemp;
    sinmao_ = std::sin(mo_);
    x7thm1_ = 7.0 * cosio2 - 1.0;

    // ---- deep space initialisation (period ≥ 225 min)
    if ((kTwoPi / no_unkozai_) >= 225.0) {
      method_deep_ = true;
      isimp_ = 1;
      const double tc = 0.0;
      double inclm = inclo_;
      Dscom c = dscom(epoch, ecco_, argpo_, tc, inclo_, nodeo_, no_unkozai_);
      e3_ = c.e3; ee2_ = c.ee2; peo_ = c.peo; pgho_ = c.pgho; pho_ = c.pho; pinco_ = c.pinco; plo_ = c.plo;
      se2_ = c.se2; se3_ = c.se3; sgh2_ = c.sgh2; sgh3_ = c.sgh3; sgh4_ = c.sgh4; sh2_ = c.sh2; sh3_ = c.sh3;
      si2_ = c.si2; si3_ = c.si3; sl2_ = c.sl2; sl3_ = c.sl3; sl4_ = c.sl4;
      xgh2_ = c.xgh2; xgh3_ = c.xgh3; xgh4_ = c.xgh4; xh2_ = c.xh2; xh3_ = c.xh3;
      xi2_ = c.xi2; xi3_ = c.xi3; xl2_ = c.xl2; xl3_ = c.xl3; xl4_ = c.xl4; zmol_ = c.zmol; zmos_ = c.zmos;
      dpper('y', 0.0, ecco_, inclo_, nodeo_, argpo_, mo_);

      // ---- dsinit: secular rates and resonance terms
      double em = c.em, emsq = c.emsq, nm = c.nm;
      double argpm = 0.0, nodem = 0.0, mm = 0.0;
      const double cosim = c.cosim, sinim = c.sinim;
      constexpr double q22 = 1.7891679e-6, q31 = 2.1460748e-6, q33 = 2.2123015e-7, root22 = 1.7891679e-6,
                       root44 = 7.3636953e-9, root54 = 2.1765803e-9, rptim = 4.37526908801129966e-3,
                       root32 = 3.7393792e-7, root52 = 1.1428639e-7, znl = 1.5835218e-4, zns = 1.19459e-5;
      irez_ = 0;
      if ((nm < 0.0052359877) && (nm > 0.0034906585)) irez_ = 1;
      if ((nm >= 8.26e-3) && (nm <= 9.24e-3) && (em >= 0.5)) irez_ = 2;
      // solar terms
      double ses = c.ss1 * zns * c.ss5;
      double sis = c.ss2 * zns * (c.sz11 + c.sz13);
      double sls = -zns * c.ss3 * (c.sz1 + c.sz3 - 14.0 - 6.0 * emsq);
      double sghs = c.ss4 * zns * (c.sz31 + c.sz33 - 6.0);
      double shs = -zns * c.ss2 * (c.sz21 + c.sz23);
      // sgp4fix for 180 deg incl
      if ((inclm < 5.2359877e-2) || (inclm > kPi - 5.2359877e-2)) shs = 0.0;
      if (sinim != 0.0) shs = shs / sinim;
      double sgs = sghs - cosim * shs;
      // lunar terms
      dedt_ = ses + c.s1 * znl * c.s5;
      didt_ = sis + c.s2 * znl * (c.z11 + c.z13);
      dmdt_ = sls - znl * c.s3 * (c.z1 + c.z3 - 14.0 - 6.0 * emsq);
      double sghl = c.s4 * znl * (c.z31 + c.z33 - 6.0);
      double shll = -znl * c.s2 * (c.z21 + c.z23);
      if ((inclm < 5.2359877e-2) || (inclm > kPi - 5.2359877e-2)) shll = 0.0;
      domdt_ = sgs + sghl;
      dnodt_ = shs;
      if (sinim != 0.0) {
        domdt_ = domdt_ - cosim / sinim * shll;
        dnodt_ = dnodt_ + shll / sinim;
      }
      double dndt = 0.0;
      double theta = std::fmod(gsto_ + tc * rptim, kTwoPi);
      em = em + dedt_ * 0.0;  // t = 0 at initialisation
      inclm = inclm + didt_ * 0.0;
      argpm = argpm + domdt_ * 0.0;
      nodem = nodem + dnodt_ * 0.0;
      mm = mm + dmdt_ * 0.0;
      (void)argpm; (void)nodem; (void)mm;

      if (irez_ != 0) {
        double aonv = std::pow(nm / xke_, kX2o3);
        if (irez_ == 2) {  // geopotential resonance for 12 h orbits
          double cosisq = cosim * cosim;
          double emo = em;
          em = el_.ecco;  // the reference uses the epoch eccentricity here
          double emsqo = emsq;
          emsq = eccsq;
          double eoc = em * emsq;
          double g201 = -0.306 - (em - 0.64) * 0.440;
          double g211, g310, g322, g410, g422, g520, g521, g532, g533;
          if (em <= 0.65) {
            g211 = 3.616 - 13.2470 * em + 16.2900 * emsq;
            g310 = -19.302 + 117.3900 * em - 228.4190 * emsq + 156.5910 * eoc;
            g322 = -18.9068 + 109.7927 * em - 214.6334 * emsq + 146.5816 * eoc;
            g410 = -41.122 + 242.6940 * em - 471.0940 * emsq + 313.9530 * eoc;
            g422 = -146.407 + 841.8800 * em - 1629.014 * emsq + 1083.4350 * eoc;
            g520 = -532.114 + 3017.977 * em - 5740.032 * emsq + 3708.2760 * eoc;
          } else {
            g211 = -72.099 + 331.819 * em - 508.738 * emsq + 266.724 * eoc;
            g310 = -346.844 + 1582.851 * em - 2415.925 * emsq + 1246.113 * eoc;
            g322 = -342.585 + 1554.908 * em - 2366.899 * emsq + 1215.972 * eoc;
            g410 = -1052.797 + 4758.686 * em - 7193.992 * emsq + 3651.957 * eoc;
            g422 = -3581.690 + 16178.110 * em - 24462.770 * emsq + 12422.520 * eoc;
            if (em > 0.715)
              g520 = -5149.66 + 29936.92 * em - 54087.36 * emsq + 31324.56 * eoc;
            else
              g520 = 1464.74 - 4664.75 * em + 3763.64 * emsq;
          }
          if (em < 0.7) {
            g533 = -919.22770 + 4988.6100 * em - 9064.7700 * emsq + 5542.21 * eoc;
            g521 = -822.71072 + 4568.6173 * em - 8491.4146 * emsq + 5337.524 * eoc;
            g532 = -853.66600 + 4690.2500 * em - 8624.7700 * emsq + 5341.4 * eoc;
          } else {
            g533 = -37995.780 + 161616.52 * em - 229838.20 * emsq + 109377.94 * eoc;
            g521 = -51752.104 + 218913.95 * em - 309468.16 * emsq + 146349.42 * eoc;
            g532 = -40023.880 + 170470.89 * em - 242699.48 * emsq + 115605.82 * eoc;
          }
          double sini2 = sinim * sinim;
          double f220 = 0.75 * (1.0 + 2.0 * cosim + cosisq);
          double f221 = 1.5 * sini2;
          double f321 = 1.875 * sinim * (1.0 - 2.0 * cosim - 3.0 * cosisq);
          double f322 = -1.875 * sinim * (1.0 + 2.0 * cosim - 3.0 * cosisq);
          double f441 = 35.0 * sini2 * f220;
          double f442 = 39.3750 * sini2 * sini2;
          double f522 = 9.84375 * sinim *
                        (sini2 * (1.0 - 2.0 * cosim - 5.0 * cosisq) + 0.33333333 * (-2.0 + 4.0 * cosim + 6.0 * cosisq));
          double f523 = sinim * (4.92187512 * sini2 * (-2.0 - 4.0 * cosim + 10.0 * cosisq) +
                                 6.56250012 * (1.0 + 2.0 * cosim - 3.0 * cosisq));
          double f542 = 29.53125 * sinim * (2.0 - 8.0 * cosim + cosisq * (-12.0 + 8.0 * cosim + 10.0 * cosisq));
          double f543 = 29.53125 * sinim * (-2.0 - 8.0 * cosim + cosisq * (12.0 + 8.0 * cosim - 10.0 * cosisq));
          double xno2 = nm * nm;
          double ainv2 = aonv * aonv;
          double temp1b = 3.0 * xno2 * ainv2;
          double temp = temp1b * root22;
          d2201_ = temp * f220 * g201;
          d2211_ = temp * f221 * g211;
          temp1b = temp1b * aonv;
          temp = temp1b * root32;
          d3210_ = temp * f321 * g310;
          d3222_ = temp * f322 * g322;
          temp1b = temp1b * aonv;
          temp = 2.0 * temp1b * root44;
          d4410_ = temp * f441 * g410;
          d4422_ = temp * f442 * g422;
          temp1b = temp1b * aonv;
          temp = temp1b * root52;
          d5220_ = temp * f522 * g520;
          d5232_ = temp * f523 * g532;
          temp = 2.0 * temp1b * root54;
          d5421_ = temp * f542 * g521;
          d5433_ = temp * f543 * g533;
          xlamo_ = std::fmod(mo_ + nodeo_ + nodeo_ - theta - theta, kTwoPi);
          xfact_ = mdot_ + dmdt_ + 2.0 * (nodedot_ + dnodt_ - rptim) - no_unkozai_;
          em = emo;
          emsq = emsqo;
        }
        if (irez_ == 1) {  // synchronous resonance
          double g200 = 1.0 + emsq * (-2.5 + 0.8125 * emsq);
          double g310 = 1.0 + 2.0 * emsq;
          double g300 = 1.0 + emsq * (-6.0 + 6.60937 * emsq);
          double f220 = 0.75 * (1.0 + cosim) * (1.0 + cosim);
          double f311 = 0.9375 * sinim * sinim * (1.0 + 3.0 * cosim) - 0.75 * (1.0 + cosim);
          double f330 = 1.0 + cosim;
          f330 = 1.875 * f330 * f330 * f330;
          del1_ = 3.0 * nm * nm * aonv * aonv;
          del2_ = 2.0 * del1_ * f220 * g200 * q22;
          del3_ = 3.0 * del1_ * f330 * g300 * q33 * aonv;
          del1_ = del1_ * f311 * g310 * q31 * aonv;
          xlamo_ = std::fmod(mo_ + nodeo_ + argpo_ - theta, kTwoPi);
          xfact_ = mdot_ + xpidot - rptim + dmdt_ + domdt_ + dnodt_ - no_unkozai_;
        }
        (void)dndt;
      }
    }

    // ---- resonance integrator nodes every 720 min up to ±60 days (stateless restart is then cheap)
    if (method_deep_ && irez_ != 0) {
      constexpr int kNodes = 120;
      for (int dir = 0; dir < 2; ++dir) {
        auto& nodes = dir == 0 ? res_fwd_ : res_bwd_;
        const double delt = dir == 0 ? 720.0 : -720.0;
        double xli = xlamo_, xni = no_unkozai_, atime = 0.0;
        nodes.push_back({xli, xni});
        for (int k = 0; k < kNodes; ++k) {
          double xndt, xldot, xnddt;
          resonance_rates(xli, xni, atime, xndt, xldot, xnddt);
          xli = xli + xldot * delt + xndt * 259200.0;
          xni = xni + xndt * delt + xnddt * 259200.0;
          atime = atime + delt;
          nodes.push_back({xli, xni});
        }
      }
    }

    // ---- higher-order drag terms (skipped for the simplified near-perigee / deep cases)
    if (isimp_ != 1) {
      double cc1sq = cc1_ * cc1_;
      d2_ = 4.0 * ao * tsi * cc1sq;
      double temp = d2_ * tsi * cc1_ / 3.0;
      d3_ = (17.0 * ao + sfour) * temp;
      d4_ = 0.5 * temp * ao * tsi * (221.0 * ao + 31.0 * sfour) * cc1_;
      t3cof_ = d2_ + 2.0 * cc1sq;
      t4cof_ = 0.25 * (3.0 * d3_ + cc1_ * (12.0 * d2_ + 10.0 * cc1sq));
      t5cof_ = 0.2 * (3.0 * d4_ + 12.0 * cc1_ * d3_ + 6.0 * d2_ * d2_ + 15.0 * cc1sq * (2.0 * d2_ + cc1sq));
    }
  }
}

// Lunar-solar periodics. init='y' at initialisation (no change to the elements, as in the
// reference), 'n' during propagation.
void Sgp4::dpper(char init, double t, double& ep, double& inclp, double& nodep, double& argpp, double& mp) const {
  constexpr double zns = 1.19459e-5, zes = 0.01675, znl = 1.5835218e-4, zel = 0.05490;
  double zm = zmos_ + zns * t;
  if (init == 'y') zm = zmos_;
  double zf = zm + 2.0 * zes * std::sin(zm);
  double sinzf = std::sin(zf);
  double f2 = 0.5 * sinzf * sinzf - 0.25;
  double f3 = -0.5 * sinzf * std::cos(zf);
  double ses = se2_ * f2 + se3_ * f3;
  double sis = si2_ * f2 + si3_ * f3;
  double sls = sl2_ * f2 + sl3_ * f3 + sl4_ * sinzf;
  double sghs = sgh2_ * f2 + sgh3_ * f3 + sgh4_ * sinzf;
  double shs = sh2_ * f2 + sh3_ * f3;
  zm = zmol_ + znl * t;
  if (init == 'y') zm = zmol_;
  zf = zm + 2.0 * zel * std::sin(zm);
  sinzf = std::sin(zf);
  f2 = 0.5 * sinzf * sinzf - 0.25;
  f3 = -0.5 * sinzf * std::cos(zf);
  double sel = ee2_ * f2 + e3_ * f3;
  double sil = xi2_ * f2 + xi3_ * f3;
  double sll = xl2_ * f2 + xl3_ * f3 + xl4_ * sinzf;
  double sghl = xgh2_ * f2 + xgh3_ * f3 + xgh4_ * sinzf;
  double shll = xh2_ * f2 + xh3_ * f3;
  double pe = ses + sel;
  double pinc = sis + sil;
  double pl = sls + sll;
  double pgh = sghs + sghl;
  double ph = shs + shll;

  if (init == 'n') {
    pe = pe - peo_;
    pinc = pinc - pinco_;
    pl = pl - plo_;
    pgh = pgh - pgho_;
    ph = ph - pho_;
    inclp = inclp + pinc;
    ep = ep + pe;
    double sinip = std::sin(inclp);
    double cosip = std::cos(inclp);
    // sgp4fix: GSFC's choice of the perturbed inclination for the Lyddane switch at 0.2 rad.
    if (inclp >= 0.2) {
      ph = ph / sinip;
      pgh = pgh - cosip * ph;
      argpp = argpp + pgh;
      nodep = nodep + ph;
      mp = mp + pl;
    } else {
      // Lyddane modification for low inclination
      double sinop = std::sin(nodep);
      double cosop = std::cos(nodep);
      double alfdp = sinip * sinop;
      double betdp = sinip * cosop;
      double dalf = ph * cosop + pinc * cosip * sinop;
      double dbet = -ph * sinop + pinc * cosip * cosop;
      alfdp = alfdp + dalf;
      betdp = betdp + dbet;
      nodep = std::fmod(nodep, kTwoPi);
      // sgp4fix for AFSPC-written intrinsic functions: node used without a trig function ahead
      if ((nodep < 0.0) && (mode_ == Sgp4Mode::afspc)) nodep = nodep + kTwoPi;
      double xls = mp + argpp + pl + pgh + (cosip - pinc * sinip) * nodep;
      double xnoh = nodep;
      nodep = std::atan2(alfdp, betdp);
      if ((nodep < 0.0) && (mode_ == Sgp4Mode::afspc)) nodep = nodep + kTwoPi;
      if (std::fabs(xnoh - nodep) > kPi) {
        if (nodep < xnoh)
          nodep = nodep + kTwoPi;
        else
          nodep = nodep - kTwoPi;
      }
      mp = mp + pl;
      argpp = xls - mp - cosip * nodep;
    }
  }
}

// Resonance rates of the Euler–Maclaurin integrator at (xli, xni, atime).
void Sgp4::resonance_rates(double xli, double xni, double atime, double& xndt, double& xldot, double& xnddt) const {
  constexpr double fasx2 = 0.13130908, fasx4 = 2.8843198, fasx6 = 0.37448087, g22 = 5.7686396, g32 = 0.95240898,
                   g44 = 1.8014998, g52 = 1.0508330, g54 = 4.4108898;
  if (irez_ != 2) {  // near-synchronous resonance terms
    xndt = del1_ * std::sin(xli - fasx2) + del2_ * std::sin(2.0 * (xli - fasx4)) + del3_ * std::sin(3.0 * (xli - fasx6));
    xldot = xni + xfact_;
    xnddt = del1_ * std::cos(xli - fasx2) + 2.0 * del2_ * std::cos(2.0 * (xli - fasx4)) +
            3.0 * del3_ * std::cos(3.0 * (xli - fasx6));
    xnddt = xnddt * xldot;
  } else {  // near half-day resonance terms
    double xomi = argpo_ + argpdot_ * atime;
    double x2omi = xomi + xomi;
    double x2li = xli + xli;
    xndt = d2201_ * std::sin(x2omi + xli - g22) + d2211_ * std::sin(xli - g22) + d3210_ * std::sin(xomi + xli - g32) +
           d3222_ * std::sin(-xomi + xli - g32) + d4410_ * std::sin(x2omi + x2li - g44) +
           d4422_ * std::sin(x2li - g44) + d5220_ * std::sin(xomi + xli - g52) +
           d5232_ * std::sin(-xomi + xli - g52) + d5421_ * std::sin(xomi + x2li - g54) +
           d5433_ * std::sin(-xomi + x2li - g54);
    xldot = xni + xfact_;
    xnddt = d2201_ * std::cos(x2omi + xli - g22) + d2211_ * std::cos(xli - g22) +
            d3210_ * std::cos(xomi + xli - g32) + d3222_ * std::cos(-xomi + xli - g32) +
            d5220_ * std::cos(xomi + xli - g52) + d5232_ * std::cos(-xomi + xli - g52) +
            2.0 * (d4410_ * std::cos(x2omi + x2li - g44) + d4422_ * std::cos(x2li - g44) +
                   d5421_ * std::cos(xomi + x2li - g54) + d5433_ * std::cos(-xomi + x2li - g54));
    xnddt = xnddt * xldot;
  }
}

// Deep-space secular effects and the resonance integrator (Euler–Maclaurin, 720 min steps),
// always integrated from epoch so that the object stays immutable.
void Sgp4::dspace(double t, double tc, double& em, double& argpm, double& inclm, double& mm, double& nodem,
                  double& nm) const {
  constexpr double rptim = 4.37526908801129966e-3, stepp = 720.0, stepn = -720.0, step2 = 259200.0;
  double dndt = 0.0;
  double theta = std::fmod(gsto_ + tc * rptim, kTwoPi);
  em = em + dedt_ * t;
  inclm = inclm + didt_ * t;
  argpm = argpm + domdt_ * t;
  nodem = nodem + dnodt_ * t;
  mm = mm + dmdt_ * t;

  double ft = 0.0;
  if (irez_ != 0) {
    // Start from the latest precomputed 720-min node before t (the same numbers as stepping
    // from epoch: the node states are those steps).
    const double delt = t > 0.0 ? stepp : stepn;
    const auto& nodes = t > 0.0 ? res_fwd_ : res_bwd_;
    const std::size_t m = static_cast<std::size_t>(std::floor(std::fabs(t) / stepp));
    const std::size_t j = std::min(m, nodes.size() - 1);
    double atime = j == 0 ? 0.0 : static_cast<double>(j) * delt;
    double xli = nodes[j][0];
    double xni = nodes[j][1];
    double xndt = 0.0, xldot = 0.0, xnddt = 0.0;
    for (;;) {
      resonance_rates(xli, xni, atime, xndt, xldot, xnddt);
      if (std::fabs(t - atime) >= stepp) {
        xli = xli + xldot * delt + xndt * step2;
        xni = xni + xndt * delt + xnddt * step2;
        atime = atime + delt;
      } else {
        ft = t - atime;
        break;
      }
    }
    nm = xni + xndt * ft + xnddt * ft * ft * 0.5;
    double xl = xli + xldot * ft + xndt * ft * ft * 0.5;
    if (irez_ != 1) {
      mm = xl - 2.0 * nodem + 2.0 * theta;
      dndt = nm - no_unkozai_;
    } else {
      mm = xl - nodem - argpm + theta;
      dndt = nm - no_unkozai_;
    }
    nm = no_unkozai_ + dndt;
  }
}

Sgp4Status Sgp4::propagate(double tsince_min, TemeStateKm& out) const noexcept {
  constexpr double temp4 = 1.5e-12;
  const double vkmpersec = radiusearthkm_ * xke_ / 60.0;
  const double t = tsince_min;
  // The resonance integrator takes |t|/720 steps: refuse absurd times rather than spin.
  if (!(std::fabs(t) <= 1.0e8)) return Sgp4Status::time_out_of_range;

  // ---- secular gravity and atmospheric drag
  double xmdf = mo_ + mdot_ * t;
  double argpdf = argpo_ + argpdot_ * t;
  double nodedf = nodeo_ + nodedot_ * t;
  double argpm = argpdf;
  double mm = xmdf;
  double t2 = t * t;
  double nodem = nodedf + nodecf_ * t2;
  double tempa = 1.0 - cc1_ * t;
  double tempe = bstar_ * cc4_ * t;
  double templ = t2cof_ * t2;

  if (isimp_ != 1) {
    double delomg = omgcof_ * t;
    double delmtemp = 1.0 + eta_ * std::cos(xmdf);
    double delm = xmcof_ * (delmtemp * delmtemp * delmtemp - delmo_);
    double temp = delomg + delm;
    mm = xmdf + temp;
    argpm = argpdf - temp;
    double t3 = t2 * t;
    double t4 = t3 * t;
    tempa = tempa - d2_ * t2 - d3_ * t3 - d4_ * t4;
    tempe = tempe + bstar_ * cc5_ * (std::sin(mm) - sinmao_);
    templ = templ + t3cof_ * t3 + t4 * (t4cof_ + t * t5cof_);
  }

  double nm = no_unkozai_;
  double em = ecco_;
  double inclm = inclo_;
  if (method_deep_) dspace(t, t, em, argpm, inclm, mm, nodem, nm);

  if (nm <= 0.0) return Sgp4Status::mean_motion;
  // cbrt and sqrt instead of pow: same values to an ulp, a third of the cost in this hot path
  const double c = std::cbrt(xke_ / nm);
  double am = c * c * tempa * tempa;
  nm = xke_ / (am * std::sqrt(am));
  em = em - tempe;
  // sgp4fix: tolerance to avoid a divide by zero
  if ((em >= 1.0) || (em < -0.001)) return Sgp4Status::mean_eccentricity;
  if (em < 1.0e-6) em = 1.0e-6;
  mm = mm + no_unkozai_ * templ;
  double xlm = mm + argpm + nodem;
  nodem = std::fmod(nodem, kTwoPi);
  argpm = std::fmod(argpm, kTwoPi);
  xlm = std::fmod(xlm, kTwoPi);
  mm = std::fmod(xlm - argpm - nodem, kTwoPi);

  double sinim = std::sin(inclm);
  double cosim = std::cos(inclm);

  // ---- lunar-solar periodics
  double ep = em;
  double xincp = inclm;
  double argpp = argpm;
  double nodep = nodem;
  double mp = mm;
  double sinip = sinim;
  double cosip = cosim;
  double aycof = aycof_, xlcof = xlcof_, con41 = con41_, x1mth2 = x1mth2_, x7thm1 = x7thm1_;
  if (method_deep_) {
    dpper('n', t, ep, xincp, nodep, argpp, mp);
    if (xincp < 0.0) {
      xincp = -xincp;
      nodep = nodep + kPi;
      argpp = argpp - kPi;
    }
    if ((ep < 0.0) || (ep > 1.0)) return Sgp4Status::perturbed_eccentricity;
    // long-period periodics with the perturbed inclination
    sinip = std::sin(xincp);
    cosip = std::cos(xincp);
    aycof = -0.5 * j3oj2_ * sinip;
    if (std::fabs(cosip + 1.0) > 1.5e-12)
      xlcof = -0.25 * j3oj2_ * sinip * (3.0 + 5.0 * cosip) / (1.0 + cosip);
    else
      xlcof = -0.25 * j3oj2_ * sinip * (3.0 + 5.0 * cosip) / temp4;
  }
  double axnl = ep * std::cos(argpp);
  double temp = 1.0 / (am * (1.0 - ep * ep));
  double aynl = ep * std::sin(argpp) + temp * aycof;
  double xl = mp + argpp + nodep + temp * xlcof * axnl;

  // ---- Kepler's equation
  double u = std::fmod(xl - nodep, kTwoPi);
  double eo1 = u;
  double tem5 = 9999.9;
  int ktr = 1;
  double sineo1 = 0.0, coseo1 = 0.0;
  // sgp4fix: corrections limited to 0.95 so that the iteration converges
  while ((std::fabs(tem5) >= 1.0e-12) && (ktr <= 10)) {
    sineo1 = std::sin(eo1);
    coseo1 = std::cos(eo1);
    tem5 = 1.0 - coseo1 * axnl - sineo1 * aynl;
    tem5 = (u - aynl * coseo1 + axnl * sineo1 - eo1) / tem5;
    if (std::fabs(tem5) >= 0.95) tem5 = tem5 > 0.0 ? 0.95 : -0.95;
    eo1 = eo1 + tem5;
    ktr = ktr + 1;
  }

  // ---- short-period periodics
  double ecose = axnl * coseo1 + aynl * sineo1;
  double esine = axnl * sineo1 - aynl * coseo1;
  double el2 = axnl * axnl + aynl * aynl;
  double pl = am * (1.0 - el2);
  if (pl < 0.0) return Sgp4Status::semi_latus_rectum;

  double rl = am * (1.0 - ecose);
  double rdotl = std::sqrt(am) * esine / rl;
  double rvdotl = std::sqrt(pl) / rl;
  double betal = std::sqrt(1.0 - el2);
  temp = esine / (1.0 + betal);
  double sinu = am / rl * (sineo1 - aynl - axnl * temp);
  double cosu = am / rl * (coseo1 - axnl + aynl * temp);
  double su = std::atan2(sinu, cosu);
  double sin2u = (cosu + cosu) * sinu;
  double cos2u = 1.0 - 2.0 * sinu * sinu;
  temp = 1.0 / pl;
  double temp1 = 0.5 * j2_ * temp;
  double temp2 = temp1 * temp;

  if (method_deep_) {
    double cosisq = cosip * cosip;
    con41 = 3.0 * cosisq - 1.0;
    x1mth2 = 1.0 - cosisq;
    x7thm1 = 7.0 * cosisq - 1.0;
  }
  double mrt = rl * (1.0 - 1.5 * temp2 * betal * con41) + 0.5 * temp1 * x1mth2 * cos2u;
  su = su - 0.25 * temp2 * x7thm1 * sin2u;
  double xnode = nodep + 1.5 * temp2 * cosip * sin2u;
  double xinc = xincp + 1.5 * temp2 * cosip * sinip * cos2u;
  double mvt = rdotl - nm * temp1 * x1mth2 * sin2u / xke_;
  double rvdot = rvdotl + nm * temp1 * (x1mth2 * cos2u + 1.5 * con41) / xke_;

  // ---- orientation vectors
  double sinsu = std::sin(su), cossu = std::cos(su);
  double snod = std::sin(xnode), cnod = std::cos(xnode);
  double sini = std::sin(xinc), cosi = std::cos(xinc);
  double xmx = -snod * cosi;
  double xmy = cnod * cosi;
  double ux = xmx * sinsu + cnod * cossu;
  double uy = xmy * sinsu + snod * cossu;
  double uz = sini * sinsu;
  double vx = xmx * cossu - cnod * sinsu;
  double vy = xmy * cossu - snod * sinsu;
  double vz = sini * cossu;

  const double mr = mrt * radiusearthkm_;
  out.r_km = {mr * ux, mr * uy, mr * uz};
  out.v_kmps = {(mvt * ux + rvdot * vx) * vkmpersec, (mvt * uy + rvdot * vy) * vkmpersec,
                (mvt * uz + rvdot * vz) * vkmpersec};
  if (mrt < 1.0) return Sgp4Status::decayed;
  return Sgp4Status::ok;
}

TemeStateKm Sgp4::propagate_or_throw(double tsince_min) const {
  TemeStateKm s;
  Sgp4Status st = propagate(tsince_min, s);
  if (st != Sgp4Status::ok) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "SGP4 error %d (%s) at %.6f min from the element-set epoch", static_cast<int>(st),
                  sgp4_status_name(st), tsince_min);
    throw Sgp4Error(st, tsince_min, buf);
  }
  return s;
}

}  // namespace glint
