// The language features of `crazysim lsp`, one file each: diagnostics.cpp, hover.cpp,
// completion.cpp, definition.cpp, formatting.cpp. Each takes an open document and returns
// the LSP result as JSON (the protocol's shapes: Diagnostic[], Hover | null,
// CompletionItem[], Location | null, TextEdit[]).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "runtime/lsp/document.h"
#include "runtime/lsp/text_position.h"

namespace crazysim::rt::lsp {

// The front end's own diagnostics of the whole file (lexer, parser and evaluator, imports
// included), as `crazysim check --syntax` prints them, mapped to LSP ranges. Sets
// `doc.drones` when the file has no error.
nlohmann::json diagnostics(Document& doc);
// What the word under the cursor means: a keyword, a signal, a unit, a `let`, a drone, a
// param or log variable of the firmware's TOC; null when nothing is known.
nlohmann::json hover(const Document& doc, Position at);
// Keywords, signals, drone and `let` names of the file, units after a number, commands
// after `.`, params and log names inside a string.
nlohmann::json completion(const Document& doc, Position at);
// Where a name is defined (`let`, `for`, `sweep`, `drone`, `fleet`, in the file or in the
// files it imports), or the file an `import` names; null when it is not known.
nlohmann::json definition(const Document& doc, Position at);
// The edits that lay the file out as `crazysim fmt` does; nullopt-like: `error` is set
// (and the result empty) when the file does not parse.
nlohmann::json formatting(const Document& doc, std::string& error);

// A JSON range from two positions.
nlohmann::json range_json(Position a, Position b);

}  // namespace crazysim::rt::lsp
