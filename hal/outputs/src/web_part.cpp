#include "glovebridge/hal/outputs/web_part.hpp"

#include "glovebridge/hal/outputs/web_sink.hpp"

namespace glovebridge::hal::outputs {

PartType<PoseSink> web_sink_type() {
  return {"sink", "web", web_sink_keys(),
          [](const BoardEntry& e, const PartContext& c) -> std::unique_ptr<PoseSink> {
            const std::string title = c.board ? "glovebridge " + c.board->name : "glovebridge";
            return std::make_unique<WebSink>(web_options(e), c.motion_names, title);
          }};
}

}  // namespace glovebridge::hal::outputs
