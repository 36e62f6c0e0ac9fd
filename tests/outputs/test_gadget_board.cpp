// The gadget a board asks for (glovebridge-gadget up --board): which functions,
// which ids, how many serial ports, and the refusals, each naming its place.
#include <gtest/gtest.h>

#include <string>

#include "glovebridge/hal/outputs/gadget_board.hpp"

namespace glovebridge::hal::outputs {
namespace {

GadgetConfig from(const std::string& text, GadgetConfig base = {}) {
  return gadget_config_from_board(parse_board(text, "t.board"), base);
}

std::string refusal(const std::string& text) {
  try {
    from(text);
  } catch (const BoardError& e) {
    return e.what();
  }
  return "";
}

TEST(GadgetBoard, ShippedRpi4IsOneHidFunctionOnItsUdc) {
  const GadgetConfig c =
      gadget_config_from_board(load_board(GLOVEBRIDGE_BOARDS_DIR "/rpi4.board"), {});
  EXPECT_TRUE(c.hid);
  EXPECT_EQ(c.hands, core::kRightHand);
  EXPECT_EQ(c.udc, "fe980000.usb");
  EXPECT_EQ(c.serial_ports, 0);
}

TEST(GadgetBoard, OpenGlovesOnTtyGsAddsSerialPortsUpToTheOneNamed) {
  const std::string head = "board t\nsource sim-synthetic\nsink hid-gadget udc=dummy_udc.0\n";
  EXPECT_EQ(from(head + "sink opengloves device=/dev/ttyGS0\n").serial_ports, 1);
  EXPECT_EQ(from(head + "sink opengloves device=/dev/ttyGS2\n").serial_ports, 3);
  // A UART or a USB adapter is no gadget function.
  EXPECT_EQ(from(head + "sink opengloves device=/dev/ttyUSB0\n").serial_ports, 0);
  EXPECT_EQ(from(head + "sink opengloves device=/dev/ttyGS\n").serial_ports, 0);
  EXPECT_EQ(from(head + "sink opengloves pty=yes\n").serial_ports, 0);
  EXPECT_EQ(refusal(head + "sink opengloves device=/dev/ttyGS8\n"),
            "t.board:4: sink opengloves: device=/dev/ttyGS8: a USB gadget has ttyGS0 to ttyGS7");
}

TEST(GadgetBoard, SerialOnlyBoardHasNoHidFunction) {
  const GadgetConfig c =
      from("board t\nsource sim-synthetic\nsink opengloves device=/dev/ttyGS0\n");
  EXPECT_FALSE(c.hid);
  EXPECT_EQ(c.serial_ports, 1);
  EXPECT_EQ(c.udc, "");
}

TEST(GadgetBoard, TwoGlovesAndTheHidLinesIds) {
  GadgetConfig base;
  base.udc = "from-the-command-line";
  const GadgetConfig c = from(
      "board t\nsource sim-synthetic hand=right\nsource sim-synthetic hand=left\n"
      "sink hid-gadget udc=fe980000.usb vid=0x1234 pid=0x5678 serial=s1 name=g2\n"
      "sink opengloves device=/dev/ttyGS0 hand=right\nsink opengloves device=/dev/ttyGS1 "
      "hand=left\n",
      base);
  EXPECT_EQ(c.hands, core::kBothHands);
  EXPECT_EQ(c.udc, "from-the-command-line");
  EXPECT_EQ(c.vendor_id, 0x1234);
  EXPECT_EQ(c.product_id, 0x5678);
  EXPECT_EQ(c.serial, "s1");
  EXPECT_EQ(c.name, "g2");
  EXPECT_EQ(c.serial_ports, 2);
  EXPECT_EQ(refusal("board t\nsource sim-synthetic\nsink hid-gadget vid=0x10000\n"),
            "t.board:3: sink hid-gadget: vid=0x10000 is out of range 0..65535");
}

TEST(GadgetBoard, NothingForAGadgetIsRefusedNamingTheFile) {
  EXPECT_EQ(refusal("board t\nsource sim-synthetic\nsink json\n"),
            "t.board: no sink hid-gadget and no sink opengloves device=/dev/ttyGSN: nothing for "
            "the USB gadget to carry");
}

}  // namespace
}  // namespace glovebridge::hal::outputs
