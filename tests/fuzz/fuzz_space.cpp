// libFuzzer target: the space file decoder. The input is a whole space file; when it has
// the header, its size and checksum fields are rewritten to match the payload, so mutations
// reach the field checks instead of stopping at the checksum. Any bytes must give a valid
// space or a one-line error, within the decoder's size limits.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "core/space/space_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  if (bytes.size() >= manimo::kSpaceFileHeaderBytes && bytes.compare(0, 12, "MANIMO-SPACE") == 0)
    bytes = manimo::space_file_with_payload(bytes.substr(manimo::kSpaceFileHeaderBytes));
  auto s = manimo::decode_space(bytes, "fuzz.space");
  if (!s) {
    if (s.error().empty() || s.error().find('\n') != std::string::npos) std::abort();
    return 0;
  }
  if (!manimo::validate_space(*s)) std::abort();
  return 0;
}
