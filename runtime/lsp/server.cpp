#include "runtime/lsp/server.h"

#include <stdexcept>

#include "runtime/lsp/features.h"
#include "runtime/lsp/framing.h"

namespace crazysim::rt::lsp {

namespace {

using json = nlohmann::json;

// JSON-RPC and LSP error codes.
constexpr int kParseError = -32700, kInvalidRequest = -32600, kMethodNotFound = -32601,
              kInvalidParams = -32602, kInternalError = -32603, kServerNotInitialized = -32002,
              kRequestFailed = -32803, kInvalidRequestAfterShutdown = -32600;

// Thrown by a handler for an answer with an error.
struct RpcError {
  int code;
  std::string message;
};

json error_response(const json& id, int code, const std::string& message) {
  return {{"jsonrpc", "2.0"}, {"id", id}, {"error", {{"code", code}, {"message", message}}}};
}

Position position(const json& params) {
  const json& p = params.at("position");
  Position pos;
  pos.line = p.at("line").get<int>();
  pos.character = p.at("character").get<int>();
  if (pos.line < 0 || pos.character < 0) throw RpcError{kInvalidParams, "a negative position"};
  return pos;
}

}  // namespace

json Server::bad_frame(const std::string& why) const {
  return error_response(nullptr, kParseError, "unreadable message: " + why);
}

std::vector<json> Server::handle(const std::string& body) {
  json msg = json::parse(body, nullptr, false);
  if (msg.is_discarded()) return {error_response(nullptr, kParseError, "the message is not JSON")};
  if (msg.is_array()) {
    // A JSON-RPC batch: each element on its own (LSP clients do not send them).
    if (msg.empty()) return {error_response(nullptr, kInvalidRequest, "an empty batch")};
    std::vector<json> out;
    for (const auto& m : msg)
      for (auto& r : dispatch(m)) out.push_back(std::move(r));
    return out;
  }
  return dispatch(msg);
}

std::vector<json> Server::dispatch(const json& msg) {
  if (!msg.is_object() || !msg.contains("method") || !msg["method"].is_string()) {
    json id = msg.is_object() && msg.contains("id") ? msg["id"] : json(nullptr);
    if (msg.is_object() && (msg.contains("result") || msg.contains("error")))
      return {};  // a response to a request of ours: we send none
    if (!id.is_null() && !id.is_string() && !id.is_number_integer()) id = nullptr;
    return {error_response(id, kInvalidRequest, "not a JSON-RPC request: no \"method\" string")};
  }
  const std::string method = msg["method"];
  // No params and `"params": null` (as some clients send with shutdown and exit) are alike.
  const json params =
      msg.contains("params") && !msg["params"].is_null() ? msg["params"] : json::object();
  const bool is_request = msg.contains("id");
  if (is_request) {
    const json& id = msg["id"];
    if (!id.is_string() && !id.is_number_integer())
      return {error_response(nullptr, kInvalidRequest, "the id must be an integer or a string")};
    try {
      if (!params.is_object() && !params.is_array())
        throw RpcError{kInvalidParams, "params must be an object"};
      if (!initialized_ && method != "initialize")
        throw RpcError{kServerNotInitialized, "the server is not initialized"};
      if (shutdown_) throw RpcError{kInvalidRequestAfterShutdown, "the server is shut down"};
      json result = request(method, params);
      return {{{"jsonrpc", "2.0"}, {"id", id}, {"result", result}}};
    } catch (const RpcError& e) {
      return {error_response(id, e.code, e.message)};
    } catch (const json::exception& e) {
      return {error_response(id, kInvalidParams, std::string("invalid params: ") + e.what())};
    } catch (const std::exception& e) {
      return {error_response(id, kInternalError, std::string("internal error: ") + e.what())};
    }
  }
  // A notification: never answered, errors included (but publishDiagnostics).
  try {
    if (!params.is_object()) return {};
    if (!initialized_ && method != "exit") return {};
    return notification(method, params);
  } catch (const std::exception&) {
    return {};
  } catch (const RpcError&) {
    return {};
  }
}

json Server::request(const std::string& method, const json& params) {
  if (method == "initialize") {
    initialized_ = true;
    return {{"capabilities",
             {{"textDocumentSync", {{"openClose", true}, {"change", 1}}},
              {"hoverProvider", true},
              {"completionProvider",
               {{"triggerCharacters", json::array({".", "\"", " "})}, {"resolveProvider", false}}},
              {"definitionProvider", true},
              {"documentFormattingProvider", true},
              {"positionEncoding", "utf-16"}}},
            {"serverInfo", {{"name", "crazysim"}, {"version", CRAZYSIM_VERSION}}}};
  }
  if (method == "shutdown") {
    shutdown_ = true;
    return nullptr;
  }
  if (method == "textDocument/hover") return hover(document(params), position(params));
  if (method == "textDocument/completion")
    return {{"isIncomplete", false}, {"items", completion(document(params), position(params))}};
  if (method == "textDocument/definition") return definition(document(params), position(params));
  if (method == "textDocument/formatting") {
    std::string error;
    json edits = formatting(document(params), error);
    if (!error.empty()) throw RpcError{kRequestFailed, error};
    return edits;
  }
  throw RpcError{kMethodNotFound, "unknown method `" + method + "`"};
}

std::vector<json> Server::notification(const std::string& method, const json& params) {
  if (method == "exit") {
    exited_ = true;
    return {};
  }
  if (method == "textDocument/didOpen") {
    const json& td = params.at("textDocument");
    const std::string uri = td.at("uri").get<std::string>();
    auto doc =
        std::make_unique<Document>(uri, td.at("text").get<std::string>(), td.value("version", 0LL));
    json out = publish(*doc, nullptr);
    docs_[uri] = std::move(doc);
    return {out};
  }
  if (method == "textDocument/didChange") {
    const json& td = params.at("textDocument");
    const std::string uri = td.at("uri").get<std::string>();
    const json& changes = params.at("contentChanges");
    if (!changes.is_array() || changes.empty()) return {};
    // Full sync: the last change holds the whole text.
    const json& last = changes.back();
    if (last.contains("range")) return {};  // incremental changes were not offered
    auto doc = std::make_unique<Document>(uri, last.at("text").get<std::string>(),
                                          td.value("version", 0LL));
    auto before = docs_.find(uri);
    json out = publish(*doc, before == docs_.end() ? nullptr : before->second.get());
    docs_[uri] = std::move(doc);
    return {out};
  }
  if (method == "textDocument/didClose") {
    const std::string uri = params.at("textDocument").at("uri").get<std::string>();
    docs_.erase(uri);
    return {{{"jsonrpc", "2.0"},
             {"method", "textDocument/publishDiagnostics"},
             {"params", {{"uri", uri}, {"diagnostics", json::array()}}}}};
  }
  return {};  // initialized, $/cancelRequest, didSave, ...: nothing to do
}

json Server::publish(Document& doc, const Document* before) const {
  json found = diagnostics(doc);
  // While the file has errors, completion offers the drones of its last version without.
  if (before && doc.drones.empty()) doc.drones = before->drones;
  return {{"jsonrpc", "2.0"},
          {"method", "textDocument/publishDiagnostics"},
          {"params", {{"uri", doc.uri}, {"version", doc.version}, {"diagnostics", found}}}};
}

const Document& Server::document(const json& params) const {
  const std::string uri = params.at("textDocument").at("uri").get<std::string>();
  auto it = docs_.find(uri);
  if (it == docs_.end()) throw RpcError{kInvalidParams, "the document " + uri + " is not open"};
  return *it->second;
}

int serve(std::istream& in, std::ostream& out) {
  Server server;
  auto send = [&out](const json& m) {
    write_frame(out, m.dump(-1, ' ', false, json::error_handler_t::replace));
  };
  while (!server.exited()) {
    Frame f = read_frame(in);
    if (f.kind == Frame::Kind::End) break;
    if (f.kind == Frame::Kind::Bad) {
      send(server.bad_frame(f.error));
      continue;
    }
    for (const auto& m : server.handle(f.body)) send(m);
  }
  return server.exited() ? server.exit_code() : 1;
}

}  // namespace crazysim::rt::lsp
