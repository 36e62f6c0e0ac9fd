#pragma once
// The USB gadget a board's outputs ask for, for `glovebridge-gadget up
// --board FILE` (glovebridge-gadget.service makes the gadget as root before the
// unprivileged bridge starts): a HID function per glove when the board has a
// `sink hid-gadget` (its udc, vid, pid, serial and name), and the ACM serial
// ports its `sink opengloves device=/dev/ttyGSN` lines open.
#include "glovebridge/hal/board.hpp"
#include "glovebridge/hal/outputs/usb_gadget.hpp"

namespace glovebridge::hal::outputs {

// The kernel's limit (u_serial's MAX_U_SERIAL_PORTS): ttyGS0..ttyGS7.
inline constexpr int kMaxGadgetSerialPorts = 8;

// `base` with the board's functions: hands, hid, serial_ports, and the
// hid-gadget line's ids; its udc only when `base.udc` is empty. Throws
// BoardError naming FILE:LINE for a bad value, or the file when the board has
// nothing for a gadget to carry.
GadgetConfig gadget_config_from_board(const Board& board, GadgetConfig base);

}  // namespace glovebridge::hal::outputs
