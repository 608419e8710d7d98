#pragma once
// Standard base64 (RFC 4648, with padding): the interactive report embeds animation.glb in a
// script file, because a page opened from disk may not fetch() the file beside it.
#include <string>
#include <string_view>

namespace report {

std::string base64(std::string_view bytes);

}  // namespace report
