#pragma once
/// @file ephemeris_settings.hpp  Which ephemeris gives the Sun and the Moon to a propagation (its
/// third-body and SRP terms, the Harris-Priester bulge of its drag, its eclipse events): the
/// shipped DE421 extract, the analytic series, or a user's JPL SPK file. Plain settings, built by
/// the case loader (`forces.ephemeris`), Python (`propagate_numerical(ephemeris=...)`) or C++;
/// make_environment (propagation/numerical_propagator.hpp) turns them into Sun and Moon functions.
#include <string>

#include "satforge/core/input_location.hpp"
#include "satforge/core/name_table.hpp"

namespace satforge {

/// Source of the Sun and Moon positions.
enum class ephemeris_source {
  de421,     ///< the shipped JPL DE421 extract (1999-12-28 to 2050), at TDB from a fast series (< 1e-5 s)
  analytic,  ///< Montenbruck & Gill low-precision series (Sun ~1 arcmin, Moon ~5 arcmin)
  /// A JPL SPK file (ephemeris_settings::file) in the shipped extract's format (jpl_ephemeris.hpp:
  /// DAF, type 2 Chebyshev segments from which the geocentric Sun and Moon follow, e.g. Sun->SSB,
  /// EMB->SSB, Earth->EMB, Moon->EMB); for instance a DE440 extract written by tools/trim_spk.py.
  file,
};

/// The ephemerides named by a word (forces.ephemeris, Python's ephemeris=); a file is given by path.
inline constexpr name_table<ephemeris_source, 2> named_ephemeris_names{
    {{{ephemeris_source::de421, "de421"}, {ephemeris_source::analytic, "analytic"}}}, "a known ephemeris"};

/// The ephemeris of a propagation.
struct ephemeris_settings {
  ephemeris_source source = ephemeris_source::de421;
  std::string file;      ///< source::file: the SPK file's path (a case file's: relative to it, resolved)
  input_location where;  ///< where the setting was written (case files), for run-time errors
};

/// The Python and command-line form: "de421", "analytic", or else the path of an SPK file.
ephemeris_settings ephemeris_from_text(const std::string& text);

/// The inverse of ephemeris_from_text: "de421", "analytic" or the SPK file's path.
std::string ephemeris_text(const ephemeris_settings& settings);

/// One line for reports: "JPL DE421 (shipped extract data/ephemeris/de421_2000_2050.bsp)",
/// "analytic series (Montenbruck & Gill sec. 3.3.2)" or "JPL SPK file <path>".
std::string describe_ephemeris(const ephemeris_settings& settings);

}  // namespace satforge
