/// @file ephemeris_settings.cpp  The ephemeris choice as text (ephemeris_settings.hpp).
#include "satforge/bodies/ephemeris_settings.hpp"

namespace satforge {

ephemeris_settings ephemeris_from_text(const std::string& text) {
  ephemeris_settings s;
  if (const auto named = named_ephemeris_names.find(text)) {
    s.source = *named;
    return s;
  }
  s.source = ephemeris_source::file;
  s.file = text;
  return s;
}

std::string ephemeris_text(const ephemeris_settings& settings) {
  return settings.source == ephemeris_source::file ? settings.file : std::string(named_ephemeris_names.to_string(settings.source));
}

std::string describe_ephemeris(const ephemeris_settings& settings) {
  switch (settings.source) {
    case ephemeris_source::de421: return "JPL DE421 (shipped extract data/ephemeris/de421_2000_2050.bsp)";
    case ephemeris_source::analytic: return "analytic series (Montenbruck & Gill sec. 3.3.2)";
    case ephemeris_source::file: return "JPL SPK file " + settings.file;
  }
  return "?";
}

}  // namespace satforge
