#pragma once
// Board entries -> input objects. source_types() is this part's entry in the
// one registry of parts (hal/part_registry.hpp): each source type, its keys
// and its make. make_input_source() returns nullptr for a source type it does
// not know, and throws BoardError naming the entry's file:line for a type it
// knows with a bad option.
// Nothing is opened here: every source connects (and reconnects) in read(), so
// a board file can be checked on a machine without the hardware.
//
// Types and keys are listed in docs/BOARD_FILES.md. Every source type also
// accepts realtime=yes|no, which only the replay honours: the bridge sets it on
// whatever source the board names when run with --fast.
#include <memory>
#include <string>
#include <vector>

#include "glovebridge/hal/board.hpp"
#include "glovebridge/hal/glove_source.hpp"
#include "glovebridge/hal/inputs/button_led.hpp"
#include "glovebridge/hal/inputs/gpio_line.hpp"
#include "glovebridge/hal/inputs/iio_adc_source.hpp"
#include "glovebridge/hal/inputs/serial_layout.hpp"
#include "glovebridge/hal/part_registry.hpp"

namespace glovebridge::hal::inputs {

// Every glove source type of the Linux inputs (the context's board supplies an
// iio-adc source's adc lines).
const PartTypes<GloveSource>& source_types();

// For `iio-adc` this form needs channels=a,b,c,d,e on the source line; the
// Board form below takes them (and open=/fist=) from the board's adc lines.
std::unique_ptr<GloveSource> make_input_source(const BoardEntry& entry);
std::unique_ptr<GloveSource> make_input_source(const Board& board);
// `entry` may be a modified copy of the board's source entry (the bridge adds
// realtime=no for --fast); `board` supplies the adc lines.
std::unique_ptr<GloveSource> make_input_source(const Board& board, const BoardEntry& entry);

// The board's (first) source as a Linux glove input, for the tools that read a
// glove without the bridge (glovectl capture and calibrate-live, the probe):
// refused naming the line when its type is not one (a simulated source).
std::unique_ptr<GloveSource> require_input_source(const Board& board);

// `gpio button` / `gpio led`: check the entry (throws BoardError) and open the
// line (throws std::runtime_error when the chip or line is not there). Return
// nullptr for any other gpio role.
std::unique_ptr<Button> make_gpio_button(const BoardEntry& entry);
std::unique_ptr<StatusLed> make_gpio_led(const BoardEntry& entry);

// Checks an entry without opening anything: true if this part consumes it
// (source of a known type, gpio button/led, adc finger), throwing BoardError
// when it is malformed; false if it belongs to someone else (sinks, settings).
bool check_input_entry(const Board& board, const BoardEntry& entry);

// Exposed for tests: the serial layout a `5dt-serial` entry describes (the
// model's table row with any layout keys of the entry applied).
PacketLayout serial_layout_for(const BoardEntry& entry);
IioAdcOptions iio_options_for(const Board* board, const BoardEntry& entry);

}  // namespace glovebridge::hal::inputs
