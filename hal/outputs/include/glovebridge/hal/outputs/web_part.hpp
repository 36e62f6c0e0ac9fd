#pragma once
// `sink web` in the registry of parts: web_part.cpp in a build with
// libmicrohttpd, web_part_absent.cpp (which refuses the line with the reason)
// in one without, so no other file needs to know which build it is.
#include <string>
#include <vector>

#include "glovebridge/hal/part_registry.hpp"
#include "glovebridge/hal/pose_sink.hpp"

namespace glovebridge::hal::outputs {

// The keys of a `sink web` line (docs/WEB_VIEW.md).
inline const std::vector<std::string>& web_sink_keys() {
  static const std::vector<std::string> keys = {"listen",      "assets", "queue",     "clients",
                                                "connections", "token",  "recordings"};
  return keys;
}

PartType<PoseSink> web_sink_type();

}  // namespace glovebridge::hal::outputs
