/// @file analysis_registry.cpp  Dispatch over analysis_parameters to each analysis's entry (see
/// analysis_registry.hpp). Every alternative needs a complete analysis_entry: a missing one fails
/// to compile here.
#include "satforge/analyses/analysis_registry.hpp"

#include <type_traits>
#include <utility>

#include "satforge/analyses/actuator_sizing_analysis.hpp"
#include "satforge/analyses/design_analysis.hpp"
#include "satforge/analyses/disturbance_torques_analysis.hpp"
#include "satforge/analyses/environment_analyses.hpp"
#include "satforge/analyses/lifetime_analysis.hpp"
#include "satforge/analyses/propagate_analysis.hpp"

namespace satforge {
namespace {

template <class T, class = void>
struct has_request : std::false_type {};
template <class T>
struct has_request<T, std::void_t<decltype(analysis_entry<T>::request(std::declval<const T&>(),
                                                                      std::declval<const case_settings&>(),
                                                                      std::declval<std::vector<double>&>()))>>
    : std::true_type {};

template <class T, class = void>
struct has_events : std::false_type {};
template <class T>
struct has_events<T, std::void_t<decltype(analysis_entry<T>::events(std::declval<const T&>(),
                                                                    std::declval<const case_settings&>(),
                                                                    std::declval<std::vector<event_settings>&>()))>>
    : std::true_type {};

template <std::size_t... I>
constexpr std::array<analysis_info, analysis_count> make_table(std::index_sequence<I...>) {
  return {analysis_entry<std::variant_alternative_t<I, analysis_parameters>>::info...};
}
constexpr std::array<analysis_info, analysis_count> table = make_table(std::make_index_sequence<analysis_count>{});

template <std::size_t... I>
analysis_parameters make_default(std::size_t index, std::index_sequence<I...>) {
  analysis_parameters out;
  ((index == I ? (out = std::variant_alternative_t<I, analysis_parameters>{}, 0) : 0), ...);
  return out;
}

}  // namespace

const std::array<analysis_info, analysis_count>& analysis_table() { return table; }

std::string analysis_names_text() {
  std::string out;
  for (const analysis_info& a : table) out += (out.empty() ? "" : ", ") + std::string(a.name);
  return out;
}

std::optional<std::size_t> analysis_index(std::string_view name) {
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (table[i].name == name) return i;
  }
  return std::nullopt;
}

std::string_view analysis_name(const analysis_parameters& parameters) { return table[parameters.index()].name; }

std::string_view analysis_settings::type() const { return analysis_name(parameters); }

const analysis_info& analysis_info_of(const analysis_parameters& parameters) { return table[parameters.index()]; }

analysis_parameters default_analysis_parameters(std::size_t index) {
  return make_default(index, std::make_index_sequence<analysis_count>{});
}

void validate_analysis(const analysis_settings& analysis, std::size_t index, const case_settings& settings) {
  const analysis_check check{settings, index, analysis.where,
                             "analyses[" + std::to_string(index) + "]." + std::string(analysis_name(analysis.parameters))};
  std::visit([&](const auto& p) { analysis_entry<std::decay_t<decltype(p)>>::validate(p, check); }, analysis.parameters);
}

void request_analysis_times(const analysis_settings& analysis, const case_settings& settings, std::vector<double>& times) {
  std::visit(
      [&](const auto& p) {
        using settings_type = std::decay_t<decltype(p)>;
        if constexpr (has_request<settings_type>::value) analysis_entry<settings_type>::request(p, settings, times);
      },
      analysis.parameters);
}

void request_analysis_events(const analysis_settings& analysis, const case_settings& settings,
                             std::vector<event_settings>& events) {
  std::visit(
      [&](const auto& p) {
        using settings_type = std::decay_t<decltype(p)>;
        if constexpr (has_events<settings_type>::value) analysis_entry<settings_type>::events(p, settings, events);
      },
      analysis.parameters);
}

report_section run_analysis(const analysis_settings& analysis, analysis_context& context) {
  return std::visit([&](const auto& p) { return analysis_entry<std::decay_t<decltype(p)>>::run(p, context); },
                    analysis.parameters);
}

}  // namespace satforge
