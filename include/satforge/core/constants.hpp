#pragma once
/// @file constants.hpp  Physical and geodetic constants, SI units, each with its source.
namespace satforge::constants {

// --- WGS-84 (NIMA TR8350.2, 3rd ed., amendment 1, 2000, Table 3.1 and 3.4) -------------------
inline constexpr double wgs84_a = 6378137.0;                 ///< equatorial radius [m]
inline constexpr double wgs84_f = 1.0 / 298.257223563;       ///< flattening [-]
inline constexpr double wgs84_gm = 3.986004418e14;           ///< GM incl. atmosphere [m^3/s^2]
inline constexpr double wgs84_omega = 7.292115e-5;           ///< nominal Earth rotation rate [rad/s]

// --- WGS-72 (used by SGP4; Hoots & Roehrich 1980, Spacetrack Report #3) ----------------------
inline constexpr double wgs72_a = 6378135.0;                 ///< equatorial radius [m]
inline constexpr double wgs72_gm = 3.986008e14;              ///< GM [m^3/s^2]

// --- EGM96 (Lemoine et al. 1998, NASA/TP-1998-206861; ICGEM EGM96.gfc, tide free) -----------
inline constexpr double egm96_gm = 3.986004415e14;           ///< GM [m^3/s^2]
inline constexpr double egm96_radius = 6378136.3;            ///< reference radius [m]
/// Unnormalised zonal coefficients J_n = -C_n0 sqrt(2n+1), from the fully normalised C_n0 of
/// EGM96.gfc (C20 -0.484165371736e-3, C30 0.957254173792e-6, C40 0.539873863789e-6,
/// C50 0.685323475630e-7, C60 -0.149957994714e-6).
inline constexpr double egm96_j2 = 1.0826266835531513e-3;
inline constexpr double egm96_j3 = -2.5326564853322355e-6;
inline constexpr double egm96_j4 = -1.619621591367e-6;
inline constexpr double egm96_j5 = -2.2729608286869828e-7;
inline constexpr double egm96_j6 = 5.406812391070849e-7;

/// Mean Earth equatorial radius used as the default "Earth radius" of the analytic models [m]
/// (EGM96 reference radius).
inline constexpr double earth_radius = egm96_radius;
/// Default Earth GM for orbits [m^3/s^2] (EGM96, the field the propagator ships).
inline constexpr double earth_gm = egm96_gm;

// --- Earth rotation (IERS Conventions 2010, TN 36, section 1.2: nominal mean angular velocity) -
inline constexpr double earth_rotation_rate = 7.292115146706979e-5;  ///< [rad/s] (for LOD = 0)

// --- Astronomical constants ------------------------------------------------------------------
inline constexpr double au = 149597870700.0;                 ///< astronomical unit [m] (IAU 2012 B2)
inline constexpr double speed_of_light = 299792458.0;        ///< [m/s] (exact, SI)
inline constexpr double sun_gm = 1.32712440018e20;           ///< [m^3/s^2] (IERS Conventions 2010, Table 1.1; DE421)
inline constexpr double moon_gm = 4.902800066e12;            ///< [m^3/s^2] (JPL DE421, Folkner et al. 2008)
inline constexpr double sun_radius = 6.957e8;                ///< nominal solar radius [m] (IAU 2015 B3)
inline constexpr double moon_radius = 1.7374e6;              ///< mean lunar radius [m] (IAU WGCCRE 2009)
/// Total solar irradiance at 1 AU [W/m^2] (IAU 2015 Resolution B3 nominal value; Kopp & Lean 2011).
inline constexpr double solar_flux_1au = 1361.0;
/// Solar radiation pressure at 1 AU on a perfect absorber [N/m^2] = solar_flux_1au / c.
inline constexpr double solar_pressure_1au = solar_flux_1au / speed_of_light;

// --- Miscellaneous ---------------------------------------------------------------------------
inline constexpr double standard_gravity = 9.80665;          ///< g0 [m/s^2] (CGPM 1901)
inline constexpr double boltzmann = 1.380649e-23;            ///< k [J/K] (SI 2019, exact)
inline constexpr double avogadro = 6.02214076e23;            ///< N_A [1/mol] (SI 2019, exact)
inline constexpr double seconds_per_day = 86400.0;
inline constexpr double days_per_julian_century = 36525.0;
/// The Julian year, 365.25 days [s] (IAU: the unit "a" of astronomy).
inline constexpr double julian_year = 365.25 * seconds_per_day;
/// Julian date of J2000.0 (2000-01-01T12:00:00 TT).
inline constexpr double jd_j2000 = 2451545.0;
/// Offset of the Modified Julian Date: MJD = JD - 2400000.5.
inline constexpr double mjd_offset = 2400000.5;
/// TT - TAI [s] (IAU 1991 Resolution A4, exact).
inline constexpr double tt_minus_tai = 32.184;

}  // namespace satforge::constants
