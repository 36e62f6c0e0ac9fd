#include "glovebridge/hal/stop_signal.hpp"

#include <csignal>

namespace glovebridge::hal {
namespace {

std::atomic<bool> g_stop{false};
void on_stop(int) { g_stop = true; }

}  // namespace

const std::atomic<bool>* stop_on_signals() {
  std::signal(SIGINT, on_stop);
  std::signal(SIGTERM, on_stop);
  return &g_stop;
}

}  // namespace glovebridge::hal
