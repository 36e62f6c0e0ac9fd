#pragma once
// Builds a pose sink from a board-file `sink` line. Types (docs/HID.md, CAN.md,
// OPENGLOVES.md list every option):
//   sink hid-gadget [manage=yes] [device=/dev/hidg0] [udc=] [vid=] [pid=] [serial=] [curl=yes]
//   sink hid-file   path=FILE | socket=PATH [curl=yes]
//   sink can        iface=can0 [base=0x300] [left_base=0x310] [extended=no] [fd=no] [brs=no]
//                   [fallback-log=FILE]
//   sink can-log    path=FILE [iface=can0] [base=0x300] [left_base=0x310] [extended=no] ...
//   sink opengloves device=/dev/ttyGS0 | pty=yes [link=PATH] [hand=the board's] [joints=yes]
//   sink json
//   sink web        [listen=HOST:PORT] [assets=DIR] [queue=] [clients=] [connections=] [token=]
#include <memory>

#include "glovebridge/core/hand.hpp"
#include "glovebridge/hal/board.hpp"
#include "glovebridge/hal/clock.hpp"
#include "glovebridge/hal/part_registry.hpp"
#include "glovebridge/hal/pose_sink.hpp"

namespace glovebridge::hal::outputs {

// Every sink and view type, in the one registry of parts (hal/part_registry.hpp):
// the wire sinks above, `sink json`, `view live` (the live view the bridge
// shows for a json line on a terminal) and `sink web` (docs/WEB_VIEW.md;
// refused with its reason in a build without libmicrohttpd).
const PartTypes<PoseSink>& sink_types();

// One sink from the list without a bridge (glovebridge-emit, tests):
// nullptr for a type the list does not know; throws BoardError naming entry.where() for a bad
// option or a device that cannot be set up. The sink keeps `clock` (its rate limits and
// timestamps), which must outlive it. `hands` are the board's gloves: a HID
// descriptor describes each of them, an OpenGloves port serves one of them.
std::unique_ptr<PoseSink> make_output_sink(const BoardEntry& entry, const Clock& clock,
                                           core::HandMask hands = core::kRightHand);

}  // namespace glovebridge::hal::outputs
