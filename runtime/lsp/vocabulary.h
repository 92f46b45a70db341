// What the language server says about the words of the scenario language: keywords,
// signals, commands, units, and the firmware's params and logs (their TOC, as
// docs/firmware-toc.md lists it). tests/editors/grammar_check.py checks that every keyword
// the parser and the evaluator know (read from dsl/ mechanically) has an entry here.
#pragma once

#include <string>
#include <vector>

namespace crazysim::rt::lsp {

struct Word {
  std::string name;
  std::string doc;  // one or two sentences, Markdown
};

// The keywords of the language (settings, clauses, formula words), with their meaning.
const std::vector<Word>& keywords();
// The signals an expectation reads (`altitude(cf1)`), with their unit and meaning.
const std::vector<Word>& signals();
// The commands of a timeline (`cf1.takeoff(...)`): the evaluator's own list.
std::vector<std::string> command_names();
// The unit names (`m`, `ms`, `deg`, ...): the front end's own list.
std::vector<std::string> unit_names();
// "`mm`: a length; 1 mm = 0.001 m", or "" when `name` is no unit.
std::string unit_doc(const std::string& name);

// A firmware param or log variable of the simulated Crazyflie's TOC.
struct TocEntry {
  bool param = false;
  std::string name;                                     // group.name
  std::string type;                                     // uint8_t, float, ...
  std::string unit, description, flags, default_value;  // params: flags and default
};
// Every param, then every log variable, in TOC order (built once, on first use).
const std::vector<TocEntry>& toc();
// The entry of "group.name" (a param first, then a log), or nullptr.
const TocEntry* find_toc(const std::string& name);
// Its hover text: name, type, default, flags, unit and description.
std::string toc_doc(const TocEntry& e);

// A keyword's or signal's entry, or nullptr.
const Word* find_keyword(const std::string& name);
const Word* find_signal(const std::string& name);

}  // namespace crazysim::rt::lsp
