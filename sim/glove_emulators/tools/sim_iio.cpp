// glovebridge-sim-iio: a sysfs-shaped IIO ADC folder whose five channels follow
// a synthetic open/close motion, for iio-adc boards run on a PC. Point the
// board's sysfs= at --root.
#include <CLI/CLI.hpp>
#include <atomic>
#include <iostream>
#include <thread>

#include "glovebridge/hal/clock.hpp"
#include "glovebridge/hal/stop_signal.hpp"
#include "glovebridge/sim/iio_tree.hpp"
#include "glovebridge/sim/usb_reports.hpp"

int main(int argc, char** argv) {
  CLI::App app{"a simulated IIO ADC with five flex sensors"};
  std::string root = "/tmp/glovebridge-sysfs", name = "mcp3008";
  int index = 0, bits = 10;
  double rate = 200, duration = 0;
  app.add_option("--root", root, "sysfs root to create")->capture_default_str();
  app.add_option("--name", name, "IIO device name")->capture_default_str();
  app.add_option("--index", index, "N of iio:deviceN")->capture_default_str();
  app.add_option("--bits", bits, "ADC resolution")->capture_default_str();
  app.add_option("--rate", rate, "updates per second")->capture_default_str();
  app.add_option("--duration-s", duration, "stop after this long (0 = until a signal)")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  const std::atomic<bool>* stop = glovebridge::hal::stop_on_signals();
  try {
    glovebridge::sim::FakeIioDevice dev(root, index, name, 8);
    std::cout << "{\"event\":\"ready\",\"dir\":\"" << dev.dir() << "\"}" << std::endl;
    const glovebridge::hal::MonotonicClock clock;
    const std::uint64_t start = clock.now_us();
    const int full = (1 << bits) - 1;
    while (!*stop) {
      const double t = static_cast<double>(clock.now_us() - start) / 1e6;
      if (duration > 0 && t >= duration) break;
      // A divider that reads lower when bent, over 20-80 % of the ADC range.
      auto c = glovebridge::sim::synthetic_counts(t, 2.0, full / 5, full * 4 / 5);
      for (int k = 0; k < 5; ++k) dev.set(k, full - c[static_cast<std::size_t>(k)]);
      std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>(1e6 / rate)));
    }
    dev.remove();
  } catch (const std::exception& e) {
    std::cerr << "glovebridge-sim-iio: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
