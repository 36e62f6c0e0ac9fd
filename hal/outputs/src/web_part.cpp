#include "glovebridge/hal/outputs/web_part.hpp"

#include "glovebridge/hal/outputs/web_sink.hpp"

namespace glovebridge::hal::outputs {

PartType<PoseSink> web_sink_type() {
  return {"sink", "web", web_sink_keys(),
          [](const BoardEntry& e, const PartContext& c) -> std::unique_ptr<PoseSink> {
            const std::string title = c.board ? "glovebridge " + c.board->name : "glovebridge";
            WebServerOptions opt = web_options(e);
            opt.board = c.actions;
            if (opt.recordings_dir.empty()) opt.recordings_dir = default_recordings_dir();
            return std::make_unique<WebSink>(std::move(opt), c.motion_names, title);
          }};
}

}  // namespace glovebridge::hal::outputs
