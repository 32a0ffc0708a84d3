#pragma once
/// UTF-8 validation: input that is not text (NUL bytes, invalid UTF-8) is an error, never a header.
#include <cstddef>
#include <string_view>

namespace rotkit::io {

/// Length of the well-formed UTF-8 sequence at the start of text (1 to 4), or 0 when the bytes
/// there are not well-formed UTF-8 or are a NUL byte. Precondition: text not empty.
size_t utf8_sequence_length(std::string_view text);

/// True when text is well-formed UTF-8 with no NUL byte.
bool is_text(std::string_view text);

}  // namespace rotkit::io
