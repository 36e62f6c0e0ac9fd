#pragma once
// The hand's names, one list for every layer (board files' adc lines, model
// files and joint CSV columns, calibration tables, prints). The core itself
// needs only the counts (capacity.hpp); the names are constants, no code.
// Flat joint index = finger * kSlots + slot; slot 0 = joint 3 (MCP; thumb
// CMC), slot 1 = joint 2 (PIP; thumb MCP), slot 2 = joint 1 (DIP; thumb IP).
#include <array>
#include <cstdint>

#include "glovebridge/core/capacity.hpp"

namespace glovebridge::core {

// Which hand a glove is on. One bridge serves up to two (docs/BOARD_FILES.md):
// every output says which hand a pose belongs to (the JSON `hand` key, HID
// report ids, CAN base ids, one OpenGloves port per hand).
enum class Hand : std::uint8_t { right = 0, left = 1 };
inline constexpr int kMaxHands = 2;
inline constexpr std::array<const char*, kMaxHands> kHandNames = {"right", "left"};
inline constexpr const char* hand_name(Hand h) { return kHandNames[static_cast<int>(h)]; }
// A set of hands (a board's, a descriptor's): bit 0 right, bit 1 left.
using HandMask = std::uint8_t;
inline constexpr HandMask kRightHand = 1, kLeftHand = 2, kBothHands = 3;
constexpr HandMask hand_bit(Hand h) { return h == Hand::left ? kLeftHand : kRightHand; }

inline constexpr std::array<const char*, kFingers> kFingerNames = {"thumb", "index", "middle",
                                                                   "ring", "little"};

// The joint CSV column names, in flat order.
inline constexpr std::array<const char*, kJoints> kJointNames = {
    "thumb_cmc", "thumb_mcp",  "thumb_ip",   "index_mcp",  "index_pip",
    "index_dip", "middle_mcp", "middle_pip", "middle_dip", "ring_mcp",
    "ring_pip",  "ring_dip",   "little_mcp", "little_pip", "little_dip"};

}  // namespace glovebridge::core
