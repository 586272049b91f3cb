/// @file sgp4.cpp  SGP4/SDP4 initialisation and evaluation (Hoots & Roehrich, Spacetrack Report
/// #3, 1980; Vallado, Crawford, Hujsak & Kelso, AIAA 2006-6753). Written from the published
/// equations; the order of the floating-point operations follows the published definition so
/// that the verification output of AIAA 2006-6753 (tcppver.out) is reproduced to its printed
/// digits.
#include "satforge/propagation/sgp4.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "satforge/core/errors.hpp"
#include "satforge/frames/transforms.hpp"

namespace satforge {

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double twopi = 2.0 * pi;
constexpr double x2o3 = 2.0 / 3.0;
constexpr double deg2rad = pi / 180.0;

/// Greenwich mean sidereal angle [rad] of IAU 1982 at a UT1 Julian date (Vallado 4th ed.
/// eq. 3-45; AIAA 2006-6753 gstime), as the improved operation mode uses it for gsto.
double gmst_1982(double jdut1) {
  const double tut1 = (jdut1 - 2451545.0) / 36525.0;
  double temp = -6.2e-6 * tut1 * tut1 * tut1 + 0.093104 * tut1 * tut1 +
                (876600.0 * 3600 + 8640184.812866) * tut1 + 67310.54841;  // seconds
  temp = std::fmod(temp * deg2rad / 240.0, twopi);  // 360 deg / 86400 s = 1/240
  if (temp < 0.0) temp += twopi;
  return temp;
}

/// Greenwich angle of the AFSPC code (AIAA 2006-6753 initl, opsmode 'a'): a 1970-based linear
/// formula with a quadratic FK5 correction, on days since 1950.
double gsto_afspc(double epoch_1950) {
  const double ts70 = epoch_1950 - 7305.0;
  const double ds70 = std::floor(ts70 + 1.0e-8);
  const double tfrac = ts70 - ds70;
  const double c1 = 1.72027916940703639e-2;
  const double thgr70 = 1.7321343856509374;
  const double fk5r = 5.07551419432269442e-15;
  const double c1p2p = c1 + twopi;
  double g = std::fmod(thgr70 + c1 * ds70 + c1p2p * tfrac + ts70 * ts70 * fk5r, twopi);
  if (g < 0.0) g += twopi;
  return g;
}

/// Lunar-solar terms common to initialisation (Spacetrack Report #3 section 10, "dscom"):
/// the solar and lunar coefficient sets and the quantities dsinit needs.
struct dscom_out {
  double snodm, cnodm, sinim, cosim, sinomm, cosomm, day, em, emsq, gam, rtemsq, nm;
  double s1, s2, s3, s4, s5, s6, s7, ss1, ss2, ss3, ss4, ss5, ss6, ss7;
  double sz1, sz2, sz3, sz11, sz12, sz13, sz21, sz22, sz23, sz31, sz32, sz33;
  double z1, z2, z3, z11, z12, z13, z21, z22, z23, z31, z32, z33;
};

/// The periodic coefficients of one body from its dscom quantities (s1..s7, z1..z33) and the
/// body's eccentricity ze (Spacetrack Report #3 section 10).
sgp4_lunisolar_terms periodic_coefficients(double s1, double s2, double s3, double s4, double s6, double s7,
                                           double z1, double z2, double z3, double z11, double z12, double z13,
                                           double z21, double z22, double z23, double z31, double z32, double z33,
                                           double emsq, double ze) {
  sgp4_lunisolar_terms c;
  c.e2 = 2.0 * s1 * s6;
  c.e3 = 2.0 * s1 * s7;
  c.i2 = 2.0 * s2 * z12;
  c.i3 = 2.0 * s2 * (z13 - z11);
  c.l2 = -2.0 * s3 * z2;
  c.l3 = -2.0 * s3 * (z3 - z1);
  c.l4 = -2.0 * s3 * (-21.0 - 9.0 * emsq) * ze;
  c.gh2 = 2.0 * s4 * z32;
  c.gh3 = 2.0 * s4 * (z33 - z31);
  c.gh4 = -18.0 * s4 * ze;
  c.h2 = -2.0 * s2 * z22;
  c.h3 = -2.0 * s2 * (z23 - z21);
  return c;
}

dscom_out dscom(double epoch, double ep, double argpp, double tc, double inclp, double nodep,
                double np, sgp4_model& m) {
  const double zes = 0.01675, zel = 0.05490, c1ss = 2.9864797e-6, c1l = 4.7968065e-7,
               zsinis = 0.39785416, zcosis = 0.91744867, zcosgs = 0.1945905,
               zsings = -0.98088458;
  dscom_out o{};
  o.nm = np;
  o.em = ep;
  o.snodm = std::sin(nodep);
  o.cnodm = std::cos(nodep);
  o.sinomm = std::sin(argpp);
  o.cosomm = std::cos(argpp);
  o.sinim = std::sin(inclp);
  o.cosim = std::cos(inclp);
  o.emsq = o.em * o.em;
  const double betasq = 1.0 - o.emsq;
  o.rtemsq = std::sqrt(betasq);
  // Initial lunar-solar periodics are zero (AIAA 2006-6753: peo..pho set to zero).
  m.peo = m.pinco = m.plo = m.pgho = m.pho = 0.0;
  o.day = epoch + 18261.5 + tc / 1440.0;
  const double xnodce = std::fmod(4.5236020 - 9.2422029e-4 * o.day, twopi);
  const double stem = std::sin(xnodce), ctem = std::cos(xnodce);
  const double zcosil = 0.91375164 - 0.03568096 * ctem;
  const double zsinil = std::sqrt(1.0 - zcosil * zcosil);
  const double zsinhl = 0.089683511 * stem / zsinil;
  const double zcoshl = std::sqrt(1.0 - zsinhl * zsinhl);
  o.gam = 5.8351514 + 0.0019443680 * o.day;
  double zx = 0.39785416 * stem / zsinil;
  const double zy = zcoshl * ctem + 0.91744867 * zsinhl * stem;
  zx = std::atan2(zx, zy);
  zx = o.gam + zx - xnodce;
  const double zcosgl = std::cos(zx), zsingl = std::sin(zx);

  double zcosg = zcosgs, zsing = zsings, zcosi = zcosis, zsini = zsinis, zcosh = o.cnodm,
         zsinh = o.snodm, cc = c1ss;
  const double xnoi = 1.0 / o.nm;
  for (int lsflg = 1; lsflg <= 2; ++lsflg) {  // 1: Sun, 2: Moon
    const double a1 = zcosg * zcosh + zsing * zcosi * zsinh;
    const double a3 = -zsing * zcosh + zcosg * zcosi * zsinh;
    const double a7 = -zcosg * zsinh + zsing * zcosi * zcosh;
    const double a8 = zsing * zsini;
    const double a9 = zsing * zsinh + zcosg * zcosi * zcosh;
    const double a10 = zcosg * zsini;
    const double a2 = o.cosim * a7 + o.sinim * a8;
    const double a4 = o.cosim * a9 + o.sinim * a10;
    const double a5 = -o.sinim * a7 + o.cosim * a8;
    const double a6 = -o.sinim * a9 + o.cosim * a10;
    const double x1 = a1 * o.cosomm + a2 * o.sinomm;
    const double x2 = a3 * o.cosomm + a4 * o.sinomm;
    const double x3 = -a1 * o.sinomm + a2 * o.cosomm;
    const double x4 = -a3 * o.sinomm + a4 * o.cosomm;
    const double x5 = a5 * o.sinomm;
    const double x6 = a6 * o.sinomm;
    const double x7 = a5 * o.cosomm;
    const double x8 = a6 * o.cosomm;
    o.z31 = 12.0 * x1 * x1 - 3.0 * x3 * x3;
    o.z32 = 24.0 * x1 * x2 - 6.0 * x3 * x4;
    o.z33 = 12.0 * x2 * x2 - 3.0 * x4 * x4;
    o.z1 = 3.0 * (a1 * a1 + a2 * a2) + o.z31 * o.emsq;
    o.z2 = 6.0 * (a1 * a3 + a2 * a4) + o.z32 * o.emsq;
    o.z3 = 3.0 * (a3 * a3 + a4 * a4) + o.z33 * o.emsq;
    o.z11 = -6.0 * a1 * a5 + o.emsq * (-24.0 * x1 * x7 - 6.0 * x3 * x5);
    o.z12 = -6.0 * (a1 * a6 + a3 * a5) +
            o.emsq * (-24.0 * (x2 * x7 + x1 * x8) - 6.0 * (x3 * x6 + x4 * x5));
    o.z13 = -6.0 * a3 * a6 + o.emsq * (-24.0 * x2 * x8 - 6.0 * x4 * x6);
    o.z21 = 6.0 * a2 * a5 + o.emsq * (24.0 * x1 * x5 - 6.0 * x3 * x7);
    o.z22 = 6.0 * (a4 * a5 + a2 * a6) +
            o.emsq * (24.0 * (x2 * x5 + x1 * x6) - 6.0 * (x4 * x7 + x3 * x8));
    o.z23 = 6.0 * a4 * a6 + o.emsq * (24.0 * x2 * x6 - 6.0 * x4 * x8);
    o.z1 = o.z1 + o.z1 + betasq * o.z31;
    o.z2 = o.z2 + o.z2 + betasq * o.z32;
    o.z3 = o.z3 + o.z3 + betasq * o.z33;
    o.s3 = cc * xnoi;
    o.s2 = -0.5 * o.s3 / o.rtemsq;
    o.s4 = o.s3 * o.rtemsq;
    o.s1 = -15.0 * o.em * o.s4;
    o.s5 = x1 * x3 + x2 * x4;
    o.s6 = x2 * x3 + x1 * x4;
    o.s7 = x2 * x4 - x1 * x3;
    if (lsflg == 1) {
      o.ss1 = o.s1; o.ss2 = o.s2; o.ss3 = o.s3; o.ss4 = o.s4;
      o.ss5 = o.s5; o.ss6 = o.s6; o.ss7 = o.s7;
      o.sz1 = o.z1; o.sz2 = o.z2; o.sz3 = o.z3;
      o.sz11 = o.z11; o.sz12 = o.z12; o.sz13 = o.z13;
      o.sz21 = o.z21; o.sz22 = o.z22; o.sz23 = o.z23;
      o.sz31 = o.z31; o.sz32 = o.z32; o.sz33 = o.z33;
      zcosg = zcosgl;
      zsing = zsingl;
      zcosi = zcosil;
      zsini = zsinil;
      zcosh = zcoshl * o.cnodm + zsinhl * o.snodm;
      zsinh = o.snodm * zcoshl - o.cnodm * zsinhl;
      cc = c1l;
    }
  }
  m.zmol = std::fmod(4.7199672 + 0.22997150 * o.day - o.gam, twopi);
  m.zmos = std::fmod(6.2565837 + 0.017201977 * o.day, twopi);
  m.solar = periodic_coefficients(o.ss1, o.ss2, o.ss3, o.ss4, o.ss6, o.ss7, o.sz1, o.sz2, o.sz3, o.sz11, o.sz12,
                                  o.sz13, o.sz21, o.sz22, o.sz23, o.sz31, o.sz32, o.sz33, o.emsq, zes);
  m.lunar = periodic_coefficients(o.s1, o.s2, o.s3, o.s4, o.s6, o.s7, o.z1, o.z2, o.z3, o.z11, o.z12, o.z13,
                                  o.z21, o.z22, o.z23, o.z31, o.z32, o.z33, o.emsq, zel);
  return o;
}

/// The periodic perturbations of one body at its mean anomaly zm: of e, i, mean longitude,
/// perigee and node (before division by sin i), Spacetrack Report #3 section 10.
struct body_periodics {
  double pe, pinc, pl, pgh, ph;
};
body_periodics periodics(const sgp4_lunisolar_terms& c, double zm, double ze) {
  const double zf = zm + 2.0 * ze * std::sin(zm);
  const double sinzf = std::sin(zf);
  const double f2 = 0.5 * sinzf * sinzf - 0.25;
  const double f3 = -0.5 * sinzf * std::cos(zf);
  return {c.e2 * f2 + c.e3 * f3, c.i2 * f2 + c.i3 * f3, c.l2 * f2 + c.l3 * f3 + c.l4 * sinzf,
          c.gh2 * f2 + c.gh3 * f3 + c.gh4 * sinzf, c.h2 * f2 + c.h3 * f3};
}

/// Lunar-solar periodics applied to the elements at t minutes (Spacetrack Report #3 section 10,
/// "dpper"), with Lyddane's modification below 0.2 rad inclination (AIAA 2006-6753).
void dpper(const sgp4_model& m, double t, double& ep, double& inclp, double& nodep,
           double& argpp, double& mp) {
  const double zns = 1.19459e-5, zes = 0.01675, znl = 1.5835218e-4, zel = 0.05490;
  const body_periodics sun = periodics(m.solar, m.zmos + zns * t, zes);
  const body_periodics moon = periodics(m.lunar, m.zmol + znl * t, zel);
  double pe = sun.pe + moon.pe;
  double pinc = sun.pinc + moon.pinc;
  double pl = sun.pl + moon.pl;
  double pgh = sun.pgh + moon.pgh;
  double ph = sun.ph + moon.ph;

  pe = pe - m.peo;
  pinc = pinc - m.pinco;
  pl = pl - m.plo;
  pgh = pgh - m.pgho;
  ph = ph - m.pho;
  inclp = inclp + pinc;
  ep = ep + pe;
  const double sinip = std::sin(inclp), cosip = std::cos(inclp);
  const bool afspc = m.opsmode == sgp4_opsmode::afspc;
  if (inclp >= 0.2) {
    ph = ph / sinip;
    pgh = pgh - cosip * ph;
    argpp = argpp + pgh;
    nodep = nodep + ph;
    mp = mp + pl;
  } else {
    // Lyddane: apply the periodics to the non-singular p = sin i sin Omega, q = sin i cos Omega.
    const double sinop = std::sin(nodep), cosop = std::cos(nodep);
    double alfdp = sinip * sinop;
    double betdp = sinip * cosop;
    const double dalf = ph * cosop + pinc * cosip * sinop;
    const double dbet = -ph * sinop + pinc * cosip * cosop;
    alfdp = alfdp + dalf;
    betdp = betdp + dbet;
    nodep = std::fmod(nodep, twopi);
    if (nodep < 0.0 && afspc) nodep = nodep + twopi;
    double xls = mp + argpp + cosip * nodep;
    const double dls = pl + pgh - pinc * nodep * sinip;
    xls = xls + dls;
    const double xnoh = nodep;
    nodep = std::atan2(alfdp, betdp);
    if (nodep < 0.0 && afspc) nodep = nodep + twopi;
    if (std::fabs(xnoh - nodep) > pi) {
      if (nodep < xnoh)
        nodep = nodep + twopi;
      else
        nodep = nodep - twopi;
    }
    mp = mp + pl;
    argpp = xls - mp - cosip * nodep;
  }
}

/// Lunar-solar secular rates applied over t minutes (Spacetrack Report #3 section 10).
void deep_space_secular(const sgp4_model& m, double t, double& em, double& inclm, double& argpm, double& nodem,
                        double& mm) {
  em = em + m.dedt * t;
  inclm = inclm + m.didt * t;
  argpm = argpm + m.domdt * t;
  nodem = nodem + m.dnodt * t;
  mm = mm + m.dmdt * t;
}

/// Deep-space secular and resonance initialisation (Spacetrack Report #3 section 10, "dsinit").
/// em, argpm, inclm, mm, nodem are the secular-rate-updated elements at t (t = 0 here).
void dsinit(sgp4_model& m, const dscom_out& c, double t, double tc, double xpidot,
            double eccsq, double& em, double& argpm, double& inclm, double& mm, double& nm,
            double& nodem) {
  const double q22 = 1.7891679e-6, q31 = 2.1460748e-6, q33 = 2.2123015e-7,
               root22 = 1.7891679e-6, root44 = 7.3636953e-9, root54 = 2.1765803e-9,
               rptim = 4.37526908801129966e-3,  // Earth rotation [rad/min]
      root32 = 3.7393792e-7, root52 = 1.1428639e-7, znl = 1.5835218e-4, zns = 1.19459e-5;
  double emsq = c.emsq;
  const double cosim = c.cosim, sinim = c.sinim;

  m.irez = 0;
  if (nm < 0.0052359877 && nm > 0.0034906585) m.irez = 1;
  if (nm >= 8.26e-3 && nm <= 9.24e-3 && em >= 0.5) m.irez = 2;

  // Solar secular terms.
  const double ses = c.ss1 * zns * c.ss5;
  const double sis = c.ss2 * zns * (c.sz11 + c.sz13);
  const double sls = -zns * c.ss3 * (c.sz1 + c.sz3 - 14.0 - 6.0 * emsq);
  const double sghs = c.ss4 * zns * (c.sz31 + c.sz33 - 6.0);
  double shs = -zns * c.ss2 * (c.sz21 + c.sz23);
  if (inclm < 5.2359877e-2 || inclm > pi - 5.2359877e-2) shs = 0.0;
  if (sinim != 0.0) shs = shs / sinim;
  const double sgs = sghs - cosim * shs;
  // Lunar secular terms.
  m.dedt = ses + c.s1 * znl * c.s5;
  m.didt = sis + c.s2 * znl * (c.z11 + c.z13);
  m.dmdt = sls - znl * c.s3 * (c.z1 + c.z3 - 14.0 - 6.0 * emsq);
  const double sghl = c.s4 * znl * (c.z31 + c.z33 - 6.0);
  double shll = -znl * c.s2 * (c.z21 + c.z23);
  if (inclm < 5.2359877e-2 || inclm > pi - 5.2359877e-2) shll = 0.0;
  m.domdt = sgs + sghl;
  m.dnodt = shs;
  if (sinim != 0.0) {
    m.domdt = m.domdt - cosim / sinim * shll;
    m.dnodt = m.dnodt + shll / sinim;
  }
  const double dndt = 0.0;
  const double theta = std::fmod(m.gsto + tc * rptim, twopi);
  deep_space_secular(m, t, em, inclm, argpm, nodem, mm);

  if (m.irez != 0) {
    const double aonv = std::pow(nm / m.k.xke, x2o3);
    if (m.irez == 2) {
      // Half-day (12 h) resonance: the Gxyz eccentricity polynomials and Fxyz inclination
      // functions of Spacetrack Report #3 section 10.
      const double cosisq = cosim * cosim;
      const double emo = em;
      em = m.ecco;
      const double emsqo = emsq;
      emsq = eccsq;
      const double eoc = em * emsq;
      const double g201 = -0.306 - (em - 0.64) * 0.440;
      // Eccentricity functions G of the half-day resonance as cubics c0 + c1 e + c2 e^2 + c3 e^3
      // (Spacetrack Report #3 section 10; signs folded into the coefficients, which leaves the
      // arithmetic exactly that of the written-out polynomials).
      static const double g_low[6][4] = {  // e <= 0.65: G211, G310, G322, G410, G422, G520
          {3.616, -13.2470, 16.2900, 0.0},
          {-19.302, 117.3900, -228.4190, 156.5910},
          {-18.9068, 109.7927, -214.6334, 146.5816},
          {-41.122, 242.6940, -471.0940, 313.9530},
          {-146.407, 841.8800, -1629.014, 1083.4350},
          {-532.114, 3017.977, -5740.032, 3708.2760}};
      static const double g_high[6][4] = {  // e > 0.65 (G520 for e > 0.715)
          {-72.099, 331.819, -508.738, 266.724},
          {-346.844, 1582.851, -2415.925, 1246.113},
          {-342.585, 1554.908, -2366.899, 1215.972},
          {-1052.797, 4758.686, -7193.992, 3651.957},
          {-3581.690, 16178.110, -24462.770, 12422.520},
          {-5149.66, 29936.92, -54087.36, 31324.56}};
      static const double g520_mid[4] = {1464.74, -4664.75, 3763.64, 0.0};  // 0.65 < e <= 0.715
      static const double g5_low[3][4] = {  // e < 0.7: G533, G521, G532
          {-919.22770, 4988.6100, -9064.7700, 5542.21},
          {-822.71072, 4568.6173, -8491.4146, 5337.524},
          {-853.66600, 4690.2500, -8624.7700, 5341.4}};
      static const double g5_high[3][4] = {  // e >= 0.7
          {-37995.780, 161616.52, -229838.20, 109377.94},
          {-51752.104, 218913.95, -309468.16, 146349.42},
          {-40023.880, 170470.89, -242699.48, 115605.82}};
      auto cubic = [&](const double* c) { return c[0] + c[1] * em + c[2] * emsq + c[3] * eoc; };
      const auto& g4 = em <= 0.65 ? g_low : g_high;
      const double g211 = cubic(g4[0]), g310 = cubic(g4[1]), g322 = cubic(g4[2]), g410 = cubic(g4[3]),
                   g422 = cubic(g4[4]);
      const double g520 = (em > 0.65 && em <= 0.715) ? cubic(g520_mid) : cubic(g4[5]);
      const auto& g5 = em < 0.7 ? g5_low : g5_high;
      const double g533 = cubic(g5[0]), g521 = cubic(g5[1]), g532 = cubic(g5[2]);
      const double sini2 = sinim * sinim;
      const double f220 = 0.75 * (1.0 + 2.0 * cosim + cosisq);
      const double f221 = 1.5 * sini2;
      const double f321 = 1.875 * sinim * (1.0 - 2.0 * cosim - 3.0 * cosisq);
      const double f322 = -1.875 * sinim * (1.0 + 2.0 * cosim - 3.0 * cosisq);
      const double f441 = 35.0 * sini2 * f220;
      const double f442 = 39.3750 * sini2 * sini2;
      const double f522 = 9.84375 * sinim *
                          (sini2 * (1.0 - 2.0 * cosim - 5.0 * cosisq) +
                           0.33333333 * (-2.0 + 4.0 * cosim + 6.0 * cosisq));
      const double f523 = sinim * (4.92187512 * sini2 * (-2.0 - 4.0 * cosim + 10.0 * cosisq) +
                                   6.56250012 * (1.0 + 2.0 * cosim - 3.0 * cosisq));
      const double f542 = 29.53125 * sinim *
                          (2.0 - 8.0 * cosim + cosisq * (-12.0 + 8.0 * cosim + 10.0 * cosisq));
      const double f543 = 29.53125 * sinim *
                          (-2.0 - 8.0 * cosim + cosisq * (12.0 + 8.0 * cosim - 10.0 * cosisq));
      const double xno2 = nm * nm;
      const double ainv2 = aonv * aonv;
      double temp1 = 3.0 * xno2 * ainv2;
      double temp = temp1 * root22;
      m.d2201 = temp * f220 * g201;
      m.d2211 = temp * f221 * g211;
      temp1 = temp1 * aonv;
      temp = temp1 * root32;
      m.d3210 = temp * f321 * g310;
      m.d3222 = temp * f322 * g322;
      temp1 = temp1 * aonv;
      temp = 2.0 * temp1 * root44;
      m.d4410 = temp * f441 * g410;
      m.d4422 = temp * f442 * g422;
      temp1 = temp1 * aonv;
      temp = temp1 * root52;
      m.d5220 = temp * f522 * g520;
      m.d5232 = temp * f523 * g532;
      temp = 2.0 * temp1 * root54;
      m.d5421 = temp * f542 * g521;
      m.d5433 = temp * f543 * g533;
      m.xlamo = std::fmod(m.mo + m.nodeo + m.nodeo - theta - theta, twopi);
      m.xfact = m.mdot + m.dmdt + 2.0 * (m.nodedot + m.dnodt - rptim) - m.no_unkozai;
      em = emo;
      emsq = emsqo;
    }
    if (m.irez == 1) {
      // One-day (synchronous) resonance.
      const double g200 = 1.0 + emsq * (-2.5 + 0.8125 * emsq);
      const double g310 = 1.0 + 2.0 * emsq;
      const double g300 = 1.0 + emsq * (-6.0 + 6.60937 * emsq);
      const double f220 = 0.75 * (1.0 + cosim) * (1.0 + cosim);
      const double f311 = 0.9375 * sinim * sinim * (1.0 + 3.0 * cosim) - 0.75 * (1.0 + cosim);
      double f330 = 1.0 + cosim;
      f330 = 1.875 * f330 * f330 * f330;
      m.del1 = 3.0 * nm * nm * aonv * aonv;
      m.del2 = 2.0 * m.del1 * f220 * g200 * q22;
      m.del3 = 3.0 * m.del1 * f330 * g300 * q33 * aonv;
      m.del1 = m.del1 * f311 * g310 * q31 * aonv;
      m.xlamo = std::fmod(m.mo + m.nodeo + m.argpo - theta, twopi);
      m.xfact = m.mdot + xpidot - rptim + m.dmdt + m.domdt + m.dnodt - m.no_unkozai;
    }
    nm = m.no_unkozai + dndt;
  }
}

/// Deep-space secular terms and resonance integration at t minutes (Spacetrack Report #3
/// section 10, "dspace"): Euler-Maclaurin steps of 720 min from epoch for the resonant mean
/// longitude and mean motion.
void dspace(const sgp4_model& m, double t, sgp4_resonance_state& rs, double& em, double& argpm,
            double& inclm, double& mm, double& nodem, double& nm) {
  const double fasx2 = 0.13130908, fasx4 = 2.8843198, fasx6 = 0.37448087, g22 = 5.7686396,
               g32 = 0.95240898, g44 = 1.8014998, g52 = 1.0508330, g54 = 4.4108898,
               rptim = 4.37526908801129966e-3, stepp = 720.0, stepn = -720.0, step2 = 259200.0;
  const double theta = std::fmod(m.gsto + t * rptim, twopi);
  deep_space_secular(m, t, em, inclm, argpm, nodem, mm);
  if (m.irez == 0) return;

  // Restart at epoch unless the cached integration lies between epoch and t.
  if (rs.atime == 0.0 || t * rs.atime <= 0.0 || std::fabs(t) < std::fabs(rs.atime)) {
    rs.atime = 0.0;
    rs.xni = m.no_unkozai;
    rs.xli = m.xlamo;
  }
  const double delt = t > 0.0 ? stepp : stepn;
  double xndt = 0.0, xldot = 0.0, xnddt = 0.0, ft = 0.0;
  for (;;) {
    if (m.irez != 2) {
      xndt = m.del1 * std::sin(rs.xli - fasx2) + m.del2 * std::sin(2.0 * (rs.xli - fasx4)) +
             m.del3 * std::sin(3.0 * (rs.xli - fasx6));
      xldot = rs.xni + m.xfact;
      xnddt = m.del1 * std::cos(rs.xli - fasx2) + 2.0 * m.del2 * std::cos(2.0 * (rs.xli - fasx4)) +
              3.0 * m.del3 * std::cos(3.0 * (rs.xli - fasx6));
      xnddt = xnddt * xldot;
    } else {
      const double xomi = m.argpo + m.argpdot * rs.atime;
      const double x2omi = xomi + xomi;
      const double x2li = rs.xli + rs.xli;
      xndt = m.d2201 * std::sin(x2omi + rs.xli - g22) + m.d2211 * std::sin(rs.xli - g22) +
             m.d3210 * std::sin(xomi + rs.xli - g32) + m.d3222 * std::sin(-xomi + rs.xli - g32) +
             m.d4410 * std::sin(x2omi + x2li - g44) + m.d4422 * std::sin(x2li - g44) +
             m.d5220 * std::sin(xomi + rs.xli - g52) + m.d5232 * std::sin(-xomi + rs.xli - g52) +
             m.d5421 * std::sin(xomi + x2li - g54) + m.d5433 * std::sin(-xomi + x2li - g54);
      xldot = rs.xni + m.xfact;
      xnddt = m.d2201 * std::cos(x2omi + rs.xli - g22) + m.d2211 * std::cos(rs.xli - g22) +
              m.d3210 * std::cos(xomi + rs.xli - g32) + m.d3222 * std::cos(-xomi + rs.xli - g32) +
              m.d5220 * std::cos(xomi + rs.xli - g52) + m.d5232 * std::cos(-xomi + rs.xli - g52) +
              2.0 * (m.d4410 * std::cos(x2omi + x2li - g44) + m.d4422 * std::cos(x2li - g44) +
                     m.d5421 * std::cos(xomi + x2li - g54) + m.d5433 * std::cos(-xomi + x2li - g54));
      xnddt = xnddt * xldot;
    }
    if (std::fabs(t - rs.atime) >= stepp) {
      rs.xli = rs.xli + xldot * delt + xndt * step2;
      rs.xni = rs.xni + xndt * delt + xnddt * step2;
      rs.atime = rs.atime + delt;
    } else {
      ft = t - rs.atime;
      break;
    }
  }
  nm = rs.xni + xndt * ft + xnddt * ft * ft * 0.5;
  const double xl = rs.xli + xldot * ft + xndt * ft * ft * 0.5;
  if (m.irez != 1)
    mm = xl - 2.0 * nodem + 2.0 * theta;
  else
    mm = xl - nodem - argpm + theta;
  const double dndt = nm - m.no_unkozai;
  nm = m.no_unkozai + dndt;
}

sgp4_result failed(sgp4_status s) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {s, vec3::Constant(nan), vec3::Constant(nan)};
}

[[noreturn]] void bad_element(const sgp4_elements& e, const char* what, double value,
                              const char* expected) {
  std::ostringstream os;
  os.precision(17);
  os << "SGP4 element set (catalogue number " << e.catalog_number << "): " << what << " = "
     << value << ", expected " << expected;
  throw invalid_input(os.str());
}

}  // namespace

sgp4_gravity_model parse_sgp4_gravity_model(std::string_view name) {
  if (const auto model = sgp4_gravity_model_names.find(ascii_lower(name))) return *model;
  return sgp4_gravity_model_names.parse(name, "SGP4 gravity model");  // throws, naming the value as written
}

sgp4_constants sgp4_gravity_constants(sgp4_gravity_model model) {
  // AIAA 2006-6753 table 1: mu [km^3/s^2], Re [km], J2, J3, J4; xke = 60 / sqrt(Re^3 / mu)
  // except for the historical set, which keeps the rounded xke of Spacetrack Report #3.
  struct row {
    double mu, radius, j2, j3, j4;
  };
  const row wgs72{398600.8, 6378.135, 0.001082616, -0.00000253881, -0.00000165597};
  const row wgs72_old{398600.79964, 6378.135, 0.001082616, -0.00000253881, -0.00000165597};
  const row wgs84{398600.5, 6378.137, 0.00108262998905, -0.00000253215306, -0.00000161098761};
  const row& r = model == sgp4_gravity_model::wgs84 ? wgs84 : model == sgp4_gravity_model::wgs72_old ? wgs72_old : wgs72;
  const double xke = model == sgp4_gravity_model::wgs72_old ? 0.0743669161
                                                              : 60.0 / std::sqrt(r.radius * r.radius * r.radius / r.mu);
  const sgp4_constants k{r.mu, r.radius, xke, 1.0 / xke, r.j2, r.j3, r.j4, r.j3 / r.j2};
  return k;
}

std::string_view to_string(sgp4_status status) {
  switch (status) {
    case sgp4_status::ok: return "ok";
    case sgp4_status::mean_eccentricity: return "mean eccentricity out of range [-0.001, 1)";
    case sgp4_status::mean_motion: return "mean motion not positive";
    case sgp4_status::perturbed_eccentricity: return "perturbed eccentricity out of range [0, 1]";
    case sgp4_status::semi_latus_rectum: return "semi-latus rectum negative";
    case sgp4_status::decayed: return "decayed (radius below one Earth radius)";
  }
  return "?";
}

epoch sgp4_epoch(const sgp4_elements& elements) {
  return epoch::from_julian_date(elements.epoch_jd, elements.epoch_jd_fraction, time_scale::utc);
}

void set_sgp4_epoch(sgp4_elements& elements, const epoch& t) {
  const julian_date jd = t.to_julian_date(time_scale::utc);
  const double d = jd.jd1 - 0.5;  // exact for ERFA's jd1
  const double whole = std::floor(d);
  double frac = (d - whole) + jd.jd2;
  const double carry = std::floor(frac);
  frac -= carry;
  elements.epoch_jd = whole + carry + 0.5;
  elements.epoch_jd_fraction = frac;
}

double sgp4_brouwer_mean_motion(double n_kozai, double eccentricity, double inclination,
                                const sgp4_constants& k) {
  const double eccsq = eccentricity * eccentricity;
  const double omeosq = 1.0 - eccsq;
  const double rteosq = std::sqrt(omeosq);
  const double cosio = std::cos(inclination);
  const double cosio2 = cosio * cosio;
  const double ak = std::pow(k.xke / n_kozai, x2o3);
  const double d1 = 0.75 * k.j2 * (3.0 * cosio2 - 1.0) / (rteosq * omeosq);
  double del = d1 / (ak * ak);
  const double adel = ak * (1.0 - del * del - del * (1.0 / 3.0 + 134.0 * del * del / 81.0));
  del = d1 / (adel * adel);
  return n_kozai / (1.0 + del);
}

sgp4_model sgp4_initialise(const sgp4_elements& el, sgp4_gravity_model gravity,
                           sgp4_opsmode opsmode) {
  const double fields[] = {el.epoch_jd, el.epoch_jd_fraction, el.mean_motion, el.eccentricity, el.inclination,
                           el.raan, el.arg_perigee, el.mean_anomaly, el.bstar};
  for (double f : fields)
    if (!std::isfinite(f)) bad_element(el, "an element", f, "a finite number");
  if (!(el.mean_motion > 0.0)) bad_element(el, "mean motion [rad/s]", el.mean_motion, "> 0");
  if (!(el.eccentricity >= 0.0 && el.eccentricity < 1.0))
    bad_element(el, "eccentricity", el.eccentricity, "in [0, 1)");
  if (!(el.inclination >= 0.0 && el.inclination <= pi))
    bad_element(el, "inclination [rad]", el.inclination, "in [0, pi]");

  sgp4_model m;
  m.k = sgp4_gravity_constants(gravity);
  m.opsmode = opsmode;
  m.catalog_number = el.catalog_number;
  m.epoch_jd = el.epoch_jd;
  m.epoch_jd_fraction = el.epoch_jd_fraction;
  m.epoch = (el.epoch_jd + el.epoch_jd_fraction) - 2433281.5;  // as twoline2rv passes it to sgp4init
  m.bstar = el.bstar;
  m.ecco = el.eccentricity;
  m.argpo = el.arg_perigee;
  m.inclo = el.inclination;
  m.mo = el.mean_anomaly;
  m.nodeo = el.raan;
  m.no_kozai = el.mean_motion * 60.0;  // rad/min
  const sgp4_constants& k = m.k;
  const double temp4 = 1.5e-12;

  const double ss = 78.0 / k.radius + 1.0;
  const double qzms2ttemp = (120.0 - 78.0) / k.radius;
  const double qzms2t = qzms2ttemp * qzms2ttemp * qzms2ttemp * qzms2ttemp;

  // initl: Brouwer mean motion and semi-major axis, auxiliary quantities, sidereal angle.
  const double eccsq = m.ecco * m.ecco;
  const double omeosq = 1.0 - eccsq;
  const double rteosq = std::sqrt(omeosq);
  const double cosio = std::cos(m.inclo);
  const double cosio2 = cosio * cosio;
  m.no_unkozai = sgp4_brouwer_mean_motion(m.no_kozai, m.ecco, m.inclo, k);
  const double ao = std::pow(k.xke / m.no_unkozai, x2o3);
  const double sinio = std::sin(m.inclo);
  const double po = ao * omeosq;
  const double con42 = 1.0 - 5.0 * cosio2;
  m.con41 = -con42 - cosio2 - cosio2;
  const double posq = po * po;
  const double rp = ao * (1.0 - m.ecco);
  m.gsto = opsmode == sgp4_opsmode::afspc ? gsto_afspc(m.epoch) : gmst_1982(m.epoch + 2433281.5);

  m.isimp = rp < (220.0 / k.radius + 1.0);
  double sfour = ss;
  double qzms24 = qzms2t;
  const double perige = (rp - 1.0) * k.radius;
  if (perige < 156.0) {
    // Perigee below 156 km: the density parameter s follows the perigee (Report #3 sec. 6).
    sfour = perige - 78.0;
    if (perige < 98.0) sfour = 20.0;
    const double qzms24temp = (120.0 - sfour) / k.radius;
    qzms24 = qzms24temp * qzms24temp * qzms24temp * qzms24temp;
    sfour = sfour / k.radius + 1.0;
  }
  const double pinvsq = 1.0 / posq;
  const double tsi = 1.0 / (ao - sfour);
  m.eta = ao * m.ecco * tsi;
  const double etasq = m.eta * m.eta;
  const double eeta = m.ecco * m.eta;
  const double psisq = std::fabs(1.0 - etasq);
  const double coef = qzms24 * std::pow(tsi, 4.0);
  const double coef1 = coef / std::pow(psisq, 3.5);
  const double cc2 = coef1 * m.no_unkozai *
                     (ao * (1.0 + 1.5 * etasq + eeta * (4.0 + etasq)) +
                      0.375 * k.j2 * tsi / psisq * m.con41 * (8.0 + 3.0 * etasq * (8.0 + etasq)));
  m.cc1 = m.bstar * cc2;
  double cc3 = 0.0;
  if (m.ecco > 1.0e-4) cc3 = -2.0 * coef * tsi * k.j3oj2 * m.no_unkozai * sinio / m.ecco;
  m.x1mth2 = 1.0 - cosio2;
  m.cc4 = 2.0 * m.no_unkozai * coef1 * ao * omeosq *
          (m.eta * (2.0 + 0.5 * etasq) + m.ecco * (0.5 + 2.0 * etasq) -
           k.j2 * tsi / (ao * psisq) *
               (-3.0 * m.con41 * (1.0 - 2.0 * eeta + etasq * (1.5 - 0.5 * eeta)) +
                0.75 * m.x1mth2 * (2.0 * etasq - eeta * (1.0 + etasq)) * std::cos(2.0 * m.argpo)));
  m.cc5 = 2.0 * coef1 * ao * omeosq * (1.0 + 2.75 * (etasq + eeta) + eeta * etasq);
  const double cosio4 = cosio2 * cosio2;
  const double temp1 = 1.5 * k.j2 * pinvsq * m.no_unkozai;
  const double temp2 = 0.5 * temp1 * k.j2 * pinvsq;
  const double temp3 = -0.46875 * k.j4 * pinvsq * pinvsq * m.no_unkozai;
  m.mdot = m.no_unkozai + 0.5 * temp1 * rteosq * m.con41 +
           0.0625 * temp2 * rteosq * (13.0 - 78.0 * cosio2 + 137.0 * cosio4);
  m.argpdot = -0.5 * temp1 * con42 + 0.0625 * temp2 * (7.0 - 114.0 * cosio2 + 395.0 * cosio4) +
              temp3 * (3.0 - 36.0 * cosio2 + 49.0 * cosio4);
  const double xhdot1 = -temp1 * cosio;
  m.nodedot = xhdot1 + (0.5 * temp2 * (4.0 - 19.0 * cosio2) + 2.0 * temp3 * (3.0 - 7.0 * cosio2)) *
                           cosio;
  const double xpidot = m.argpdot + m.nodedot;
  m.omgcof = m.bstar * cc3 * std::cos(m.argpo);
  m.xmcof = 0.0;
  if (m.ecco > 1.0e-4) m.xmcof = -x2o3 * coef * m.bstar / eeta;
  m.nodecf = 3.5 * omeosq * xhdot1 * m.cc1;
  m.t2cof = 1.5 * m.cc1;
  // Guard the division at i = 180 deg (AIAA 2006-6753).
  if (std::fabs(cosio + 1.0) > 1.5e-12)
    m.xlcof = -0.25 * k.j3oj2 * sinio * (3.0 + 5.0 * cosio) / (1.0 + cosio);
  else
    m.xlcof = -0.25 * k.j3oj2 * sinio * (3.0 + 5.0 * cosio) / temp4;
  m.aycof = -0.5 * k.j3oj2 * sinio;
  const double delmotemp = 1.0 + m.eta * std::cos(m.mo);
  m.delmo = delmotemp * delmotemp * delmotemp;
  m.sinmao = std::sin(m.mo);
  m.x7thm1 = 7.0 * cosio2 - 1.0;

  if ((2 * pi / m.no_unkozai) >= 225.0) {
    // Deep space (SDP4).
    m.deep_space = true;
    m.isimp = true;
    const double tc = 0.0;
    double inclm = m.inclo;
    const dscom_out c = dscom(m.epoch, m.ecco, m.argpo, tc, m.inclo, m.nodeo, m.no_unkozai, m);
    // (dpper at initialisation changes nothing: the periodics are referred to epoch.)
    double em = c.em, argpm = 0.0, nodem = 0.0, mm = 0.0, nm = c.nm;
    dsinit(m, c, 0.0, tc, xpidot, eccsq, em, argpm, inclm, mm, nm, nodem);
  }
  if (!m.isimp) {
    const double cc1sq = m.cc1 * m.cc1;
    m.d2 = 4.0 * ao * tsi * cc1sq;
    const double temp = m.d2 * tsi * m.cc1 / 3.0;
    m.d3 = (17.0 * ao + sfour) * temp;
    m.d4 = 0.5 * temp * ao * tsi * (221.0 * ao + 31.0 * sfour) * m.cc1;
    m.t3cof = m.d2 + 2.0 * cc1sq;
    m.t4cof = 0.25 * (3.0 * m.d3 + m.cc1 * (12.0 * m.d2 + 10.0 * cc1sq));
    m.t5cof = 0.2 * (3.0 * m.d4 + 12.0 * m.cc1 * m.d3 + 6.0 * m.d2 * m.d2 +
                     15.0 * cc1sq * (2.0 * m.d2 + cc1sq));
  }
  m.init_status = sgp4_propagate_minutes(m, 0.0).status;
  return m;
}

sgp4_result sgp4_propagate_minutes(const sgp4_model& m, double t,
                                   sgp4_resonance_state* resonance) {
  if (!std::isfinite(t)) {
    throw invalid_input("SGP4 (catalogue number " + std::to_string(m.catalog_number) + "): time since epoch " +
                        std::to_string(t) + " min: expected a finite number of minutes");
  }
  const sgp4_constants& k = m.k;
  const double temp4 = 1.5e-12;
  const double vkmpersec = k.radius * k.xke / 60.0;

  // Secular gravity and drag (Report #3 section 6).
  const double xmdf = m.mo + m.mdot * t;
  const double argpdf = m.argpo + m.argpdot * t;
  const double nodedf = m.nodeo + m.nodedot * t;
  double argpm = argpdf;
  double mm = xmdf;
  const double t2 = t * t;
  double nodem = nodedf + m.nodecf * t2;
  double tempa = 1.0 - m.cc1 * t;
  double tempe = m.bstar * m.cc4 * t;
  double templ = m.t2cof * t2;
  if (!m.isimp) {
    const double delomg = m.omgcof * t;
    const double delmtemp = 1.0 + m.eta * std::cos(xmdf);
    const double delm = m.xmcof * (delmtemp * delmtemp * delmtemp - m.delmo);
    const double temp = delomg + delm;
    mm = xmdf + temp;
    argpm = argpdf - temp;
    const double t3 = t2 * t;
    const double t4 = t3 * t;
    tempa = tempa - m.d2 * t2 - m.d3 * t3 - m.d4 * t4;
    tempe = tempe + m.bstar * m.cc5 * (std::sin(mm) - m.sinmao);
    templ = templ + m.t3cof * t3 + t4 * (m.t4cof + t * m.t5cof);
  }
  double nm = m.no_unkozai;
  double em = m.ecco;
  double inclm = m.inclo;
  if (m.deep_space) {
    sgp4_resonance_state local;
    dspace(m, t, resonance ? *resonance : local, em, argpm, inclm, mm, nodem, nm);
  }
  if (nm <= 0.0) return failed(sgp4_status::mean_motion);
  const double am = std::pow(k.xke / nm, x2o3) * tempa * tempa;
  nm = k.xke / std::pow(am, 1.5);
  em = em - tempe;
  if (em >= 1.0 || em < -0.001) return failed(sgp4_status::mean_eccentricity);
  if (em < 1.0e-6) em = 1.0e-6;
  mm = mm + m.no_unkozai * templ;
  double xlm = mm + argpm + nodem;
  nodem = std::fmod(nodem, twopi);
  argpm = std::fmod(argpm, twopi);
  xlm = std::fmod(xlm, twopi);
  mm = std::fmod(xlm - argpm - nodem, twopi);

  // Lunar-solar periodics (deep space).
  double ep = em, xincp = inclm, argpp = argpm, nodep = nodem, mp = mm;
  double sinip = std::sin(inclm), cosip = std::cos(inclm);
  double aycof = m.aycof, xlcof = m.xlcof, con41 = m.con41, x1mth2 = m.x1mth2, x7thm1 = m.x7thm1;
  if (m.deep_space) {
    dpper(m, t, ep, xincp, nodep, argpp, mp);
    if (xincp < 0.0) {
      xincp = -xincp;
      nodep = nodep + pi;
      argpp = argpp - pi;
    }
    if (ep < 0.0 || ep > 1.0) return failed(sgp4_status::perturbed_eccentricity);
    sinip = std::sin(xincp);
    cosip = std::cos(xincp);
    aycof = -0.5 * k.j3oj2 * sinip;
    if (std::fabs(cosip + 1.0) > 1.5e-12)
      xlcof = -0.25 * k.j3oj2 * sinip * (3.0 + 5.0 * cosip) / (1.0 + cosip);
    else
      xlcof = -0.25 * k.j3oj2 * sinip * (3.0 + 5.0 * cosip) / temp4;
  }

  // Long-period periodics (J3) and Kepler's equation in equinoctial form.
  const double axnl = ep * std::cos(argpp);
  double temp = 1.0 / (am * (1.0 - ep * ep));
  const double aynl = ep * std::sin(argpp) + temp * aycof;
  const double xl = mp + argpp + nodep + temp * xlcof * axnl;
  const double u = std::fmod(xl - nodep, twopi);
  double eo1 = u;
  double tem5 = 9999.9;
  double sineo1 = 0.0, coseo1 = 0.0;
  for (int ktr = 1; std::fabs(tem5) >= 1.0e-12 && ktr <= 10; ++ktr) {
    sineo1 = std::sin(eo1);
    coseo1 = std::cos(eo1);
    tem5 = 1.0 - coseo1 * axnl - sineo1 * aynl;
    tem5 = (u - aynl * coseo1 + axnl * sineo1 - eo1) / tem5;
    if (std::fabs(tem5) >= 0.95) tem5 = tem5 > 0.0 ? 0.95 : -0.95;
    eo1 = eo1 + tem5;
  }

  // Short-period periodics (J2) and the position and velocity.
  const double ecose = axnl * coseo1 + aynl * sineo1;
  const double esine = axnl * sineo1 - aynl * coseo1;
  const double el2 = axnl * axnl + aynl * aynl;
  const double pl = am * (1.0 - el2);
  if (pl < 0.0) return failed(sgp4_status::semi_latus_rectum);
  const double rl = am * (1.0 - ecose);
  const double rdotl = std::sqrt(am) * esine / rl;
  const double rvdotl = std::sqrt(pl) / rl;
  const double betal = std::sqrt(1.0 - el2);
  temp = esine / (1.0 + betal);
  const double sinu = am / rl * (sineo1 - aynl - axnl * temp);
  const double cosu = am / rl * (coseo1 - axnl + aynl * temp);
  double su = std::atan2(sinu, cosu);
  const double sin2u = (cosu + cosu) * sinu;
  const double cos2u = 1.0 - 2.0 * sinu * sinu;
  temp = 1.0 / pl;
  const double temp1 = 0.5 * k.j2 * temp;
  const double temp2 = temp1 * temp;
  if (m.deep_space) {
    const double cosisq = cosip * cosip;
    con41 = 3.0 * cosisq - 1.0;
    x1mth2 = 1.0 - cosisq;
    x7thm1 = 7.0 * cosisq - 1.0;
  }
  const double mrt = rl * (1.0 - 1.5 * temp2 * betal * con41) + 0.5 * temp1 * x1mth2 * cos2u;
  su = su - 0.25 * temp2 * x7thm1 * sin2u;
  const double xnode = nodep + 1.5 * temp2 * cosip * sin2u;
  const double xinc = xincp + 1.5 * temp2 * cosip * sinip * cos2u;
  const double mvt = rdotl - nm * temp1 * x1mth2 * sin2u / k.xke;
  const double rvdot = rvdotl + nm * temp1 * (x1mth2 * cos2u + 1.5 * con41) / k.xke;
  const double sinsu = std::sin(su), cossu = std::cos(su);
  const double snod = std::sin(xnode), cnod = std::cos(xnode);
  const double sini = std::sin(xinc), cosi = std::cos(xinc);
  const double xmx = -snod * cosi;
  const double xmy = cnod * cosi;
  const double ux = xmx * sinsu + cnod * cossu;
  const double uy = xmy * sinsu + snod * cossu;
  const double uz = sini * sinsu;
  const double vx = xmx * cossu - cnod * sinsu;
  const double vy = xmy * cossu - snod * sinsu;
  const double vz = sini * cossu;
  sgp4_result res;
  res.r_km = vec3((mrt * ux) * k.radius, (mrt * uy) * k.radius, (mrt * uz) * k.radius);
  res.v_km_s = vec3((mvt * ux + rvdot * vx) * vkmpersec, (mvt * uy + rvdot * vy) * vkmpersec,
                    (mvt * uz + rvdot * vz) * vkmpersec);
  if (mrt < 1.0) return failed(sgp4_status::decayed);
  return res;
}

sgp4_propagator::sgp4_propagator(const sgp4_elements& elements, sgp4_gravity_model gravity,
                                 sgp4_opsmode opsmode)
    : m_elements(elements),
      m_model(sgp4_initialise(elements, gravity, opsmode)),
      m_epoch(sgp4_epoch(elements)) {}

sgp4_state sgp4_propagator::state_after(double seconds) const {
  const sgp4_result r = sgp4_propagate_minutes(m_model, seconds / 60.0);
  sgp4_state s;
  s.status = r.status;
  s.teme.r = r.r_km * 1000.0;
  s.teme.v = r.v_km_s * 1000.0;
  return s;
}

sgp4_state sgp4_propagator::state_at(const epoch& t) const { return state_after(t - m_epoch); }

sgp4_frame_state sgp4_propagator::state_at(const epoch& t, frame_id frame, const eop_values& eop) const {
  const sgp4_state s = state_at(t);
  sgp4_frame_state out{s.status, frame, s.teme};
  if (s.status == sgp4_status::ok && frame != frame_id::teme) out.state = transform(s.teme, frame_id::teme, frame, t, eop);
  return out;
}

}  // namespace satforge
