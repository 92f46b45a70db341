#include "runtime/cli/run_filter.h"

#include <algorithm>
#include <cctype>

namespace crazysim::cli {

struct RunFilter::Node {
  enum class Kind { Word, Not, And, Or } kind = Kind::Word;
  std::string word;  // lower case
  std::shared_ptr<const Node> a, b;
};

namespace {

using NodePtr = std::shared_ptr<const RunFilter::Node>;
using Kind = RunFilter::Node::Kind;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::vector<std::string> tokenize(const std::string& text) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (c == '(' || c == ')') {
      out.emplace_back(1, c);
      ++i;
    } else {
      std::size_t j = i;
      while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j])) &&
             text[j] != '(' && text[j] != ')')
        ++j;
      out.push_back(text.substr(i, j - i));
      i = j;
    }
  }
  return out;
}

// expr := and ("or" and)*; and := not ("and" not)*; not := "not" not | "(" expr ")" | WORD
struct Parser {
  std::vector<std::string> tokens;
  std::size_t at = 0;
  std::string error;

  bool done() const { return at >= tokens.size(); }
  bool next_is(const char* t) const { return !done() && lower(tokens[at]) == t; }
  NodePtr node(Kind k, NodePtr a, NodePtr b = nullptr) {
    auto n = std::make_shared<RunFilter::Node>();
    n->kind = k;
    n->a = std::move(a);
    n->b = std::move(b);
    return n;
  }
  NodePtr fail(const std::string& message) {
    if (error.empty()) error = message;
    return nullptr;
  }
  NodePtr expr() {
    NodePtr left = conj();
    while (left && next_is("or")) {
      ++at;
      NodePtr right = conj();
      if (!right) return nullptr;
      left = node(Kind::Or, left, right);
    }
    return left;
  }
  NodePtr conj() {
    NodePtr left = negation();
    while (left && next_is("and")) {
      ++at;
      NodePtr right = negation();
      if (!right) return nullptr;
      left = node(Kind::And, left, right);
    }
    return left;
  }
  NodePtr negation() {
    if (done())
      return fail(at == 0 ? "the expression is empty" : "it ends after '" + tokens[at - 1] + "'");
    if (next_is("not")) {
      ++at;
      NodePtr inner = negation();
      return inner ? node(Kind::Not, inner) : nullptr;
    }
    const std::string& t = tokens[at];
    if (t == "(") {
      ++at;
      NodePtr inner = expr();
      if (!inner) return nullptr;
      if (done() || tokens[at] != ")") return fail("')' expected");
      ++at;
      return inner;
    }
    if (t == ")" || next_is("and") || next_is("or"))
      return fail("a word expected where '" + t + "' is");
    ++at;
    auto n = std::make_shared<RunFilter::Node>();
    n->word = lower(t);
    return n;
  }
};

bool eval(const RunFilter::Node& n, const std::vector<std::string>& texts) {
  switch (n.kind) {
    case Kind::Word:
      return std::any_of(texts.begin(), texts.end(), [&n](const std::string& t) {
        return t.find(n.word) != std::string::npos;
      });
    case Kind::Not:
      return !eval(*n.a, texts);
    case Kind::And:
      return eval(*n.a, texts) && eval(*n.b, texts);
    case Kind::Or:
      return eval(*n.a, texts) || eval(*n.b, texts);
  }
  return false;
}

}  // namespace

std::optional<RunFilter> RunFilter::parse(const std::string& expression, std::string* error) {
  Parser p;
  p.tokens = tokenize(expression);
  NodePtr root = p.expr();
  if (root && !p.done()) root = p.fail("unexpected '" + p.tokens[p.at] + "'");
  if (!root) {
    if (error) *error = "-k '" + expression + "': " + p.error;
    return std::nullopt;
  }
  RunFilter f;
  f.root_ = std::move(root);
  return f;
}

bool RunFilter::matches(const RunNames& run) const {
  std::vector<std::string> texts;
  texts.reserve(run.texts.size());
  for (const auto& t : run.texts) texts.push_back(lower(t));
  return eval(*root_, texts);
}

}  // namespace crazysim::cli
