#pragma once
/// @file did_you_mean.hpp  (internal to src/io) Suggestions for misspelt names in messages: the
/// core helpers (core/name_table.hpp) under the io_detail names the readers use.
#include "satforge/core/name_table.hpp"

namespace satforge::io_detail {

using satforge::closest_name;
using satforge::did_you_mean;
using satforge::edit_distance;
using satforge::join_names;

}  // namespace satforge::io_detail
