#pragma once
// What the web page receives (docs/WEB_VIEW.md): one `meta` object when a
// viewer connects, then one frame object per pose, both single-line JSON.
//   meta:  {"title":"...","joints":["thumb_cmc",...15],"motions":["grip",...]}
//   frame: {"seq":12,"t":0.16,"a":[15 angles, degrees],"r":[ratios],"s":status}
#include <string>
#include <vector>

#include "glovebridge/hal/pose.hpp"

namespace glovebridge::hal::outputs {

// Appends v as a JSON string (quoted, escaped): names and messages from
// files and programs stay valid JSON whatever they hold.
void append_json_string(std::string& s, const std::string& v);

std::string web_meta_json(const std::string& title, const std::vector<std::string>& motions);
std::string web_frame_json(const hal::Pose& pose);

}  // namespace glovebridge::hal::outputs
