// A build without libmicrohttpd: `sink web` (and --view web) is a known type
// that this build cannot make, refused with what it needs.
#include "glovebridge/hal/outputs/web_part.hpp"

namespace glovebridge::hal::outputs {

PartType<PoseSink> web_sink_type() {
  return {"sink", "web", web_sink_keys(),
          [](const BoardEntry& e, const PartContext&) -> std::unique_ptr<PoseSink> {
            e.refuse("this build has no web view (it needs libmicrohttpd-dev at build time)");
          }};
}

}  // namespace glovebridge::hal::outputs
