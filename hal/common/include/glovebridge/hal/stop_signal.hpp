#pragma once
// The programs' one stop (glovectl's live commands, the probe, the emitter, the
// simulator tools): SIGINT and SIGTERM set a flag that their loops look at, so
// they end cleanly and destructors run (a managed gadget is removed, a fake
// sysfs folder deleted). The bridge keeps its own, as it also reloads on SIGHUP.
#include <atomic>

namespace glovebridge::hal {

// Installs the handlers; the flag they set.
const std::atomic<bool>* stop_on_signals();

}  // namespace glovebridge::hal
