// `crazysim lsp`: a Language Server for scenario files over stdio (JSON-RPC 2.0 in the
// LSP's Content-Length frames). Full text sync; diagnostics published on open and change;
// hover, completion, definition, formatting (features.h). Every malformed message gets a
// JSON-RPC error (parse error, invalid request, invalid params, method not found), never
// a crash; requests before `initialize` get ServerNotInitialized.
#pragma once

#include <istream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "runtime/lsp/document.h"

namespace crazysim::rt::lsp {

class Server {
 public:
  // Handles one message (a frame's JSON text); returns the messages to send, in order.
  std::vector<nlohmann::json> handle(const std::string& body);
  // The answer to a frame that could not be read (framing.h): a parse error.
  nlohmann::json bad_frame(const std::string& why) const;
  bool exited() const { return exited_; }
  // 0 after `shutdown` then `exit`, 1 after `exit` alone (as the LSP says).
  int exit_code() const { return shutdown_ ? 0 : 1; }

 private:
  std::vector<nlohmann::json> dispatch(const nlohmann::json& msg);
  nlohmann::json request(const std::string& method, const nlohmann::json& params);
  std::vector<nlohmann::json> notification(const std::string& method, const nlohmann::json& params);
  // The diagnostics notification of `doc` (and its drones, else those of `before`).
  nlohmann::json publish(Document& doc, const Document* before) const;
  const Document& document(const nlohmann::json& params) const;

  std::map<std::string, std::unique_ptr<Document>> docs_;
  bool initialized_ = false, shutdown_ = false, exited_ = false;
};

// Reads frames from `in` and answers on `out` until `exit` or the end of `in`; returns the
// exit code (0 after shutdown and exit; 1 otherwise).
int serve(std::istream& in, std::ostream& out);

}  // namespace crazysim::rt::lsp
