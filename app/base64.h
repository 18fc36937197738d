#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace srsplan::app {

/** Standard base64 (RFC 4648 section 4: A-Z a-z 0-9 + /, '=' padding, no line breaks) of `size`
 *  bytes at `data`. */
std::string Base64Encode(const void* data, std::size_t size);

/** Decodes standard base64 as Base64Encode writes it. Throws std::invalid_argument on a character
 *  outside the alphabet or a length that is not a multiple of 4. */
std::vector<std::uint8_t> Base64Decode(std::string_view text);

/** Base64 of the values as little-endian IEEE 754 float32, the layout of a JavaScript Float32Array
 *  on every platform a browser runs on. */
std::string Float32Base64(const std::vector<double>& values);

}  // namespace srsplan::app
