#pragma once
/// @file event_reader.hpp  (internal to src/io) `propagation.events:` of a case file ->
/// event_settings (the schema is cases/README.md, "propagation.events").
#include <vector>

#include "satforge/propagation/event_settings.hpp"
#include "yaml_value.hpp"

namespace satforge::io_detail {

/// Reads a list of events: names (`ascending_node`, `umbra`, ...) or maps with one of `event`,
/// `altitude`, `date`, `at`, `manoeuvre` and optionally `direction`, `stop`, `name`. Types,
/// units and names are checked here (errors at the value's file:line:column, with a "did you
/// mean" for names); the values themselves by validate_event (case_settings::validate()).
std::vector<event_settings> read_events(const yaml_value& v);

}  // namespace satforge::io_detail
