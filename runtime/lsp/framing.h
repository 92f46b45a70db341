// The base protocol of the Language Server Protocol: `Content-Length: N` headers, an empty
// line, N bytes of JSON. Reading never throws and never trusts the peer: a header block
// longer than 8 KiB, one without a valid Content-Length, or a body over 64 MiB is a Bad
// frame (the reader resynchronises on the next header block).
#pragma once

#include <cstddef>
#include <istream>
#include <ostream>
#include <string>

namespace crazysim::rt::lsp {

constexpr std::size_t kMaxHeaderBytes = 8 * 1024;
constexpr std::size_t kMaxBodyBytes = 64 * 1024 * 1024;

struct Frame {
  enum class Kind { Body, Bad, End } kind = Kind::End;
  std::string body;   // Body: the JSON text
  std::string error;  // Bad: why
};

// The next frame of `in`; End at the end of the stream (also in the middle of a frame).
Frame read_frame(std::istream& in);
// Writes `body` with its header and flushes.
void write_frame(std::ostream& out, const std::string& body);

}  // namespace crazysim::rt::lsp
