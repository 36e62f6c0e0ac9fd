// libFuzzer target: the serial framer with every built-in layout. The first
// byte picks the layout and the chunk size, the rest is the byte stream.
#include <cstddef>
#include <cstdint>

#include "glovebridge/hal/inputs/serial_framer.hpp"
#include "glovebridge/hal/inputs/serial_layout.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace glovebridge::hal;
  using namespace glovebridge::hal::inputs;
  if (size < 1) return 0;
  static const char* kLayouts[] = {"dg5", "dg5-wireless", "dg16"};
  const PacketLayout* layout = find_layout(kLayouts[data[0] % 3]);
  if (layout == nullptr) return 0;
  SerialFramer framer(*layout);
  const std::size_t chunk = 1 + (data[0] >> 2);
  RawFrame f;
  for (std::size_t i = 1; i < size; i += chunk) {
    const std::size_t n = i + chunk <= size ? chunk : size - i;
    framer.push(data + i, n);
    while (framer.next(f)) {
      for (auto c : f.counts)
        if (c > 4095) __builtin_trap();  // every count is 12-bit
    }
  }
  return 0;
}
