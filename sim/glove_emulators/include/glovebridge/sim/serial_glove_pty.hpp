#pragma once
// A 5DT serial glove on a pseudo-terminal. The glove source opens the PTY's
// slave (through a symlink, like udev's /dev/serial/by-id links) exactly as it
// opens a USB-serial adapter, so the real termios code, framer and command
// handshake run against it. The emulator writes packets with its own encoder
// (not the framer's table) so that a wrong table shows up as a failing test.
//
// Models: dg5 (wired: answers A -> 'U', G -> 32-byte "BR" info block, C -> one
// packet, D -> stream), dg5 with the extra 0x55 byte, dg5-wireless (10-byte
// stream, ignores commands), dg16 ("<D" 36-byte stream with an occasional "<I"
// info packet).
#include <array>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace glovebridge::sim {

enum class SerialModel { dg5, dg5_pad, dg5_wireless, dg16 };
enum class SerialChecksum { sum8, xor8 };

struct SerialGloveOptions {
  SerialModel model = SerialModel::dg5;
  std::string link;        // symlink to create for the slave; "" = none
  bool right_hand = true;  // a left DG5 sends little..thumb (set_values() stays thumb..little)
  std::string name = "glovebridge-emu";  // goes into the info block (max 15 chars)
  SerialChecksum checksum = SerialChecksum::sum8;
  double rate_hz = 75.0;
  int info_every = 0;  // dg16: an "<I" packet every N data packets (0 = only at start)
};

// Parses "dg5", "dg5-pad", "dg5-wireless", "dg16"; throws std::invalid_argument.
SerialModel parse_serial_model(const std::string& s);

class SerialGlovePty {
 public:
  explicit SerialGlovePty(SerialGloveOptions options);  // throws std::system_error
  ~SerialGlovePty();
  SerialGlovePty(const SerialGlovePty&) = delete;
  SerialGlovePty& operator=(const SerialGlovePty&) = delete;

  // What the source should open: the link if one was asked for, else the slave.
  std::string path() const;
  std::string slave_path() const;

  // Sensor values in the model's own resolution (8-bit for dg5*, 12-bit words
  // for dg16), thumb..little; dg16's other sensors are derived from them.
  void set_values(const std::array<std::uint16_t, 5>& v);

  // Answers commands that arrived and sends the packets due by `now_us`.
  void pump(std::uint64_t now_us);
  // Runs pump() on a thread every millisecond until stop() / destruction.
  void start();
  void stop();

  // The bytes of one packet of this model holding `v` (corrupt: checksum off by one).
  std::vector<std::uint8_t> packet(const std::array<std::uint16_t, 5>& v,
                                   bool corrupt = false) const;
  void write_raw(const std::vector<std::uint8_t>& bytes);

  void unplug();  // closes the PTY: the source sees a hang-up; the link is removed
  void replug();  // a new PTY behind the same link (made again)

  bool streaming() const { return streaming_; }
  std::uint64_t packets_sent() const { return sent_; }
  std::string commands_seen() const;  // every command byte received, in order

 private:
  void open_pty();
  void close_pty();
  void remove_link();
  void write_locked(const std::vector<std::uint8_t>& b);
  std::vector<std::uint8_t> info_block() const;

  SerialGloveOptions opt_;
  mutable std::mutex mu_;
  int master_ = -1;
  int slave_keep_ = -1;  // held open so the line stays up between source opens
  std::string slave_;
  std::array<std::uint16_t, 5> values_{};
  std::atomic<bool> streaming_{false};
  std::uint64_t next_due_us_ = 0;
  std::atomic<std::uint64_t> sent_{0};
  std::string commands_;
  std::thread thread_;
  std::atomic<bool> run_{false};
};

}  // namespace glovebridge::sim
