#pragma once
// Boards are data (boards/*.board): one line per device, in the spirit of
// ArduPilot's hwdef.dat. See docs/BOARD_FILES.md for the format.
//
//   board NAME
//   description free text to the end of the line
//   source TYPE key=value ...      one glove source per hand (two at most;
//                                  with two, each says hand=left / hand=right)
//   sink TYPE key=value ...        any number of pose sinks
//   gpio ROLE key=value ...        button, led
//   adc FINGER key=value ...       thumb index middle ring little
//   set key=value ...              board-wide settings
//
// The parser checks the shape of every line; each factory then checks the keys
// of the entries it consumes and names the entry's line when it refuses one.
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "glovebridge/core/hand.hpp"

namespace glovebridge::hal {

class BoardError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct BoardEntry {
  std::string keyword;  // source, sink, gpio, adc, set
  std::string type;     // e.g. "5dt-usb-hidraw", "hid-gadget", "button", "thumb"
  std::map<std::string, std::string> options;
  std::string file;
  int line = 0;

  // "boards/rpi4.board:7" for messages (FILE alone for line 0: a command line's).
  std::string where() const;
  // The one refusal: throws BoardError "FILE:LINE: KEYWORD TYPE: why".
  [[noreturn]] void refuse(const std::string& why) const;

  // Option accessors. A missing key gives `fallback` (not range checked: it is
  // the code's own default); a present one that does not parse or lies outside
  // its range is refused (refuse() above), never clipped or wrapped.
  std::optional<std::string> get(const std::string& key) const;
  std::string get_or(const std::string& key, const std::string& fallback) const;
  std::string require(const std::string& key) const;
  // `yes` or `no`: the one true/false spelling of board files.
  bool get_bool(const std::string& key, bool fallback) const;
  // A decimal or 0x-hex integer in [min, max].
  long get_int(const std::string& key, long fallback, long min, long max) const;
  // Integers separated by `sep` (`0x55,0xAA`; `0-12` with '-'), each as
  // get_int's in [min, max]. The key is required: ask only when it is given.
  std::vector<long> get_int_list(const std::string& key, long min, long max, char sep = ',') const;
  // A decimal or 0x-hex integer in [0, max] (seeds and the like, up to 2^64 - 1).
  std::uint64_t get_unsigned(const std::string& key, std::uint64_t fallback,
                             std::uint64_t max) const;
  // A finite number in [min, max] (nan and inf are refused).
  double get_double(const std::string& key, double fallback, double min, double max) const;
  // Throws naming the first key not in `allowed`.
  void check_keys(const std::vector<std::string>& allowed) const;
};

struct Board {
  std::string name;
  std::string description;
  std::string file;
  std::vector<BoardEntry> entries;

  const BoardEntry& source() const;  // the first source entry (the only one on one-hand boards)
  std::vector<const BoardEntry*> sources() const;  // one per hand, in file order
  std::vector<const BoardEntry*> all(const std::string& keyword) const;
  const BoardEntry* find(const std::string& keyword, const std::string& type) const;
  // Value of `set key=value`, if any.
  std::optional<std::string> setting(const std::string& key) const;
  // The `set` line that gives `key` (for its FILE:LINE), nullptr when none does.
  const BoardEntry* setting_entry(const std::string& key) const;
};

// A source line's hand: its hand= (left or right, checked by parse_board),
// right when it has none.
core::Hand source_hand(const BoardEntry& source);

// Parses board text; `file` is used in messages only.
Board parse_board(const std::string& text, const std::string& file);
Board load_board(const std::string& path);

}  // namespace glovebridge::hal
