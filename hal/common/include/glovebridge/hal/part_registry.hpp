#pragma once
// One registry of parts. Every glove source, pose sink and view says, in one
// place beside its code, the board line it is made from (keyword and type), the
// keys that line may take, and how it is made from the line and what the
// bridge knows (PartContext). A factory is then one loop over the types a build
// has (make_part); a part that needs a library registers only where that
// library is, so no factory needs an #ifdef.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "glovebridge/core/hand.hpp"
#include "glovebridge/hal/board.hpp"
#include "glovebridge/hal/clock.hpp"

namespace glovebridge::hal {

class BoardActions;  // board_actions.hpp

// What a part may need besides its own line.
struct PartContext {
  const Clock* clock = nullptr;             // parts keep it: it outlives them
  core::HandMask hands = core::kRightHand;  // the board's gloves
  std::vector<std::string> motion_names;    // the running model's motions, in its order
  const Board* board = nullptr;             // the whole board (its name, a source's adc lines)
  // What a remote control (the web page) may ask of the board's I/O: the
  // button's calibration (board_actions.hpp); none when nothing serves it.
  std::shared_ptr<BoardActions> actions;
};

template <class Part>
struct PartType {
  std::string keyword;            // "source", "sink" or "view"
  std::string type;               // the line's type: "5dt-serial", "can", "json"
  std::vector<std::string> keys;  // every key the line may take (checked before make)
  // Refuses a bad value with entry.refuse() (FILE:LINE: KEYWORD TYPE: why).
  std::function<std::unique_ptr<Part>(const BoardEntry&, const PartContext&)> make;
};

template <class Part>
using PartTypes = std::vector<PartType<Part>>;

// The type of `entry` among `types`, or nullptr.
template <class Part>
const PartType<Part>* find_part(const PartTypes<Part>& types, const BoardEntry& entry) {
  for (const auto& t : types)
    if (t.keyword == entry.keyword && t.type == entry.type) return &t;
  return nullptr;
}

// Makes `entry` (its keys checked first); a type no part knows is refused with
// the entry's FILE:LINE.
template <class Part>
std::unique_ptr<Part> make_part(const PartTypes<Part>& types, const BoardEntry& entry,
                                const PartContext& context) {
  const PartType<Part>* t = find_part(types, entry);
  if (!t)
    throw BoardError(entry.where() + ": " + entry.keyword + " type '" + entry.type +
                     "' is not known to this build");
  entry.check_keys(t->keys);
  return t->make(entry, context);
}

// The same, but nullptr for a type `types` does not know (a caller that asks
// several lists, or checks only the lines that are its own).
template <class Part>
std::unique_ptr<Part> make_known_part(const PartTypes<Part>& types, const BoardEntry& entry,
                                      const PartContext& context) {
  if (!find_part(types, entry)) return nullptr;
  return make_part(types, entry, context);
}

// `more` after `types` (one build's list from its modules' lists).
template <class Part>
PartTypes<Part> join_parts(PartTypes<Part> types, const PartTypes<Part>& more) {
  types.insert(types.end(), more.begin(), more.end());
  return types;
}

}  // namespace glovebridge::hal
