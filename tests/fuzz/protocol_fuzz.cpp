// libFuzzer harness of the protocol decoder: one client text frame per input. A refusal is a ProtocolError; anything
// else escaping (a crash, a sanitizer report, another exception) is a finding. A message that decodes must encode and
// decode again to the same type (the encoder writes only what the decoder accepts); a refusal must encode as the error
// reply the server sends for it.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string_view>

#include "marops/protocol/client_messages.hpp"
#include "marops/protocol/protocol.hpp"
#include "marops/protocol/server_messages.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace p = marops::protocol;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  p::DecodedMessage decoded;
  try {
    decoded = p::decode_client_message(text);
  } catch (const p::ProtocolError& e) {
    (void)p::encode_error(e);  // the reply to the refused frame
    return 0;                  // refused with an error code: the documented outcome for a bad frame
  }
  const std::string again = p::encode(decoded.message, decoded.id);
  try {
    const p::DecodedMessage redecoded = p::decode_client_message(again);
    if (redecoded.message.index() != decoded.message.index()) {
      std::cerr << "re-decoded as another type: " << again << "\n";
      std::abort();
    }
  } catch (const p::ProtocolError& e) {
    std::cerr << "the encoding of an accepted message is refused: " << again << ": " << e.what() << "\n";
    std::abort();
  }
  return 0;
}
