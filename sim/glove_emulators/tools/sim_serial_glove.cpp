// glovebridge-sim-serial-glove: a 5DT serial glove on a PTY, moving its fingers
// open and closed, until SIGINT/SIGTERM or --duration-s. Prints one JSON line
// {"event":"ready","path":...} once the link exists, so a script can wait for it.
#include <CLI/CLI.hpp>
#include <atomic>
#include <iostream>
#include <random>
#include <thread>

#include "glovebridge/hal/cli_range.hpp"
#include "glovebridge/hal/clock.hpp"
#include "glovebridge/hal/stop_signal.hpp"
#include "glovebridge/sim/serial_glove_pty.hpp"
#include "glovebridge/sim/usb_reports.hpp"

int main(int argc, char** argv) {
  CLI::App app{"a simulated 5DT serial glove on a pseudo-terminal"};
  std::string model = "dg5", link = "/tmp/glovebridge-glove", checksum = "sum";
  double rate = 75, duration = 0, noise = 0;
  bool left = false;
  app.add_option("--model", model, "dg5, dg5-pad, dg5-wireless or dg16")->capture_default_str();
  app.add_option("--link", link, "symlink to the PTY slave (point the board's device= here)")
      ->capture_default_str();
  // Ranges: a rate of 0 or nan made the packet period infinite (undefined
  // when converted to microseconds).
  app.add_option("--rate", rate, "packets per second when streaming")
      ->check(glovebridge::hal::finite_in(0.1, 10000))
      ->capture_default_str();
  app.add_option("--checksum", checksum, "sum or xor")
      ->check(CLI::IsMember({"sum", "xor"}))
      ->capture_default_str();
  app.add_option("--noise", noise, "probability per packet of a burst of random bytes")
      ->check(glovebridge::hal::finite_in(0, 1))
      ->capture_default_str();
  app.add_option("--duration-s", duration, "stop after this long (0 = until a signal)")
      ->check(glovebridge::hal::finite_in(0, 1e7))
      ->capture_default_str();
  app.add_flag("--left", left, "a left-hand glove");
  CLI11_PARSE(app, argc, argv);
  const std::atomic<bool>* stop = glovebridge::hal::stop_on_signals();
  try {
    glovebridge::sim::SerialGloveOptions o;
    o.model = glovebridge::sim::parse_serial_model(model);
    o.link = link;
    o.rate_hz = rate;
    o.right_hand = !left;
    o.checksum = checksum == "xor" ? glovebridge::sim::SerialChecksum::xor8
                                   : glovebridge::sim::SerialChecksum::sum8;
    glovebridge::sim::SerialGlovePty glove(o);
    std::cout << "{\"event\":\"ready\",\"path\":\"" << glove.path() << "\",\"slave\":\""
              << glove.slave_path() << "\"}" << std::endl;
    const glovebridge::hal::MonotonicClock clock;
    const std::uint64_t start = clock.now_us();
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(0, 1);
    std::uint64_t sent = 0;
    while (!*stop) {
      const std::uint64_t now = clock.now_us();
      const double t = static_cast<double>(now - start) / 1e6;
      if (duration > 0 && t >= duration) break;
      // 8-bit for the DG5 family, 12-bit words for the DG16.
      auto c = o.model == glovebridge::sim::SerialModel::dg16
                   ? glovebridge::sim::synthetic_counts(t)
                   : glovebridge::sim::synthetic_counts(t, 2.0, 30, 220);
      glove.set_values(c);
      glove.pump(now);
      if (noise > 0 && glove.packets_sent() != sent && u(rng) < noise) {
        std::vector<std::uint8_t> junk(1 + rng() % 12);
        for (auto& b : junk) b = static_cast<std::uint8_t>(rng());
        glove.write_raw(junk);
      }
      sent = glove.packets_sent();
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    std::cout << "{\"event\":\"end\",\"packets\":" << glove.packets_sent() << "}" << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "glovebridge-sim-serial-glove: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
