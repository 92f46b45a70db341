#include "runtime/lsp/framing.h"

#include <cctype>
#include <vector>

namespace crazysim::rt::lsp {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(const std::string& s) {
  std::size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  std::size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

}  // namespace

Frame read_frame(std::istream& in) {
  Frame f;
  std::vector<std::string> headers;
  std::string line;
  std::size_t header_bytes = 0;
  bool any = false;
  // Header lines up to an empty one (lines end in \r\n; a bare \n is taken too).
  while (true) {
    line.clear();
    int c;
    while ((c = in.get()) != std::char_traits<char>::eof() && c != '\n') {
      line += static_cast<char>(c);
      if (++header_bytes > kMaxHeaderBytes) {
        // Skip to the end of this line and report the block as bad.
        while ((c = in.get()) != std::char_traits<char>::eof() && c != '\n') {
        }
        f.kind = Frame::Kind::Bad;
        f.error = "a header block longer than 8 KiB";
        return f;
      }
    }
    // The end of the stream, between messages or inside a header block: nothing to answer.
    if (c == std::char_traits<char>::eof()) {
      f.kind = Frame::Kind::End;
      return f;
    }
    ++header_bytes;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) {
      if (!any) continue;  // blank lines between messages
      break;
    }
    any = true;
    headers.push_back(line);
  }
  long long length = -1;
  for (const auto& h : headers) {
    std::size_t colon = h.find(':');
    if (colon == std::string::npos) continue;
    if (lower(trim(h.substr(0, colon))) != "content-length") continue;
    std::string v = trim(h.substr(colon + 1));
    if (v.empty() || v.size() > 12 || v.find_first_not_of("0123456789") != std::string::npos) {
      f.kind = Frame::Kind::Bad;
      f.error = "Content-Length is not a number: `" + v.substr(0, 40) + "`";
      return f;
    }
    length = std::stoll(v);
  }
  if (length < 0) {
    f.kind = Frame::Kind::Bad;
    f.error = "no Content-Length header";
    return f;
  }
  if (static_cast<unsigned long long>(length) > kMaxBodyBytes) {
    f.kind = Frame::Kind::Bad;
    f.error = "a message of " + std::to_string(length) + " bytes (at most 64 MiB)";
    return f;
  }
  f.body.resize(static_cast<std::size_t>(length));
  in.read(f.body.data(), length);
  if (in.gcount() != length) {
    f.kind = Frame::Kind::End;
    f.body.clear();
    return f;
  }
  f.kind = Frame::Kind::Body;
  return f;
}

void write_frame(std::ostream& out, const std::string& body) {
  out << "Content-Length: " << body.size() << "\r\n\r\n" << body;
  out.flush();
}

}  // namespace crazysim::rt::lsp
