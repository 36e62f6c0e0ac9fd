#pragma once
// The web view's access token (issue 27, must-hold 2). Listening beyond
// loopback needs one: every page, stream and action is refused without it.
// A browser brings it once in the address (/?token=...), the server answers
// with a cookie (HttpOnly, SameSite=Strict) that the page's own requests
// (its scripts, the event stream) then carry.
#include <string>
#include <string_view>

namespace glovebridge::hal::outputs {

// 128 random bits from the kernel (getrandom), as 32 hex digits.
std::string new_access_token();

// a == b in a time that depends on the lengths only, not on where they differ.
bool same_secret(std::string_view a, std::string_view b);

// The token a board file or option may set: 16..128 of [A-Za-z0-9_-]
// (it goes in URLs and a cookie unescaped). Empty if fine, else the reason.
std::string token_problem(std::string_view token);

inline constexpr const char* kTokenCookie = "glovebridge_token";

}  // namespace glovebridge::hal::outputs
