#pragma once
// The live-glove commands' one stop: SIGINT and SIGTERM set a flag that their
// loops (capture_frames, run_calibration) look at, so they end cleanly.
#include <atomic>

namespace glovebridge::glovectl {

// Installs the handlers; the flag they set.
const std::atomic<bool>* stop_on_signals();

}  // namespace glovebridge::glovectl
