#pragma once
// The main loop's side of the board's page (hal/board_actions.hpp): the
// page's requests run on the board's BoardIo as the button's presses would,
// and the calibration's state is published back as JSON. Kept out of the
// loop's body (main.cpp).
#include <cstdint>
#include <string>
#include <vector>

#include "board_io.hpp"
#include "glovebridge/hal/board_actions.hpp"

namespace glovebridge::bridge {

// Runs the page's requests on `io`, in the order they were posted; false
// when there were none.
bool run_page_requests(hal::BoardActions& actions, BoardIo& io, std::uint64_t now_us);

std::string calibration_state_json(const BoardIo::State& st,
                                   const std::vector<AppliedCalibration>& applied);

}  // namespace glovebridge::bridge
