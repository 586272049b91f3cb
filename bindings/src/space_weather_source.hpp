#pragma once
/// @file space_weather_source.hpp  satforge.atmosphere.SpaceWeather as C++ sees it (bound in
/// bind_atmosphere.cpp, also taken by propagate_numerical in bind_numerical.cpp and given by
/// EnvironmentSettings.space_weather in bind_settings.cpp).
#include <memory>
#include <mutex>
#include <utility>

#include "satforge/atmosphere/atmosphere_factory.hpp"

namespace satforge::python {

/// A space-weather source from Python: its settings and the provider built from them once (none
/// for JB2008's own indices, space_weather_settings::source::jb2008, which only jb2008 reads).
class space_weather_source {
 public:
  space_weather_settings settings;

  /// `read_now`: build the provider (read the file) here, so that a bad file is an error where
  /// the source is made; else on first use (settings that were already checked, e.g. a case's).
  explicit space_weather_source(space_weather_settings s, bool read_now = true) : settings(std::move(s)) {
    if (read_now) (void)provider();
  }
  /// The provider (null for a JB2008 source), built once (thread-safe).
  const std::shared_ptr<const space_weather_provider>& provider() const {
    std::call_once(m_built, [this] {
      if (settings.kind != space_weather_settings::source::jb2008) m_provider = make_space_weather(settings);
    });
    return m_provider;
  }
  /// The F10.7/Ap provider; for a JB2008 source the invalid_input of make_space_weather.
  const space_weather_provider& cssi() const {
    if (!provider()) (void)make_space_weather(settings);
    return *provider();
  }

 private:
  mutable std::once_flag m_built;
  mutable std::shared_ptr<const space_weather_provider> m_provider;
};

}  // namespace satforge::python
