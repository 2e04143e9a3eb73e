// Text from input (file names, file contents, arguments) made safe to echo on
// a terminal in a one-line message.
#pragma once
#include <cstddef>
#include <string>
#include <string_view>

namespace pv {

// Control characters (C0, DEL, C1), bytes that are not valid UTF-8 and
// U+2028/U+2029 become \xNN escapes; printable ASCII and valid UTF-8 are kept.
// At most max_len bytes of the input are shown, then "...". Idempotent: an
// escaped text escapes to itself (a backslash is kept as it is).
std::string quote_input(std::string_view text, std::size_t max_len = 200);

}  // namespace pv
