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

// An action (a POST) must come from the page itself, never from another
// site's page in the same browser (which could reach a loopback bridge, or
// make the browser send its cookie): refused when its Origin is not
// http://HOST (HOST: the request's own Host header), when Sec-Fetch-Site says
// another site, or, with no token to check (loopback), when Host is not a
// loopback name (a rebound DNS name). A program sends no Origin. Any of the
// three may be null (absent). Empty when fine, else the reason.
std::string cross_origin_problem(const char* origin, const char* host, const char* fetch_site,
                                 bool token_checked);

inline constexpr const char* kTokenCookie = "glovebridge_token";

}  // namespace glovebridge::hal::outputs
