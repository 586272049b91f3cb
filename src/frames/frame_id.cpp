/// @file frame_id.cpp  Names of the reference frames (frame_id.hpp).
#include "satforge/frames/frame_id.hpp"

#include <string>

#include "satforge/core/errors.hpp"

namespace satforge {

frame_id parse_frame_id(std::string_view name) {
  if (const auto frame = frame_id_names.find(ascii_lower(name))) return *frame;
  throw invalid_input("unknown reference frame '" + std::string(name) + "'" + did_you_mean(name, frame_id_names.names()) +
                      ", expected " + frame_id_names.one_of());
}

}  // namespace satforge
