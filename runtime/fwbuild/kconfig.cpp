#include "runtime/fwbuild/kconfig.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

namespace crazysim::rt::fwbuild {

namespace fs = std::filesystem;

namespace {

struct Expr;
using E = std::shared_ptr<Expr>;
struct Expr {
  enum Kind { Sym, Not, And, Or, Eq, Neq } kind;
  std::string name;  // Sym: a symbol's name or a constant ("y", "1.2", a quoted text)
  E a, b;
};
E leaf(std::string n) { return std::make_shared<Expr>(Expr{Expr::Sym, std::move(n), {}, {}}); }
E op(Expr::Kind k, E a, E b = {}) { return std::make_shared<Expr>(Expr{k, "", a, b}); }
E both(E a, E b) { return !a ? b : !b ? a : op(Expr::And, a, b); }

struct Prop {
  E value, cond;
  std::string hi;  // range: value is the low end
};

enum class Type { Unknown, Bool, Int, Hex, String };

struct Symbol {
  std::string name;
  Type type = Type::Unknown;
  bool is_choice = false;
  std::vector<E> prompts;  // each prompt's whole condition
  std::vector<Prop> defaults, ranges;
  int choice = -1;                   // index of the choice this is a member of
  std::vector<std::string> members;  // a choice's members, in order
  bool user_set = false;
  std::string user;
  int state = 0;  // 0 not computed, 1 computing, 2 done
  std::string val;
  bool written = false;
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

int indent_of(const std::string& l) {
  int n = 0;
  for (char c : l) {
    if (c == ' ')
      ++n;
    else if (c == '\t')
      n = (n / 8 + 1) * 8;
    else
      break;
  }
  return n;
}

// Tokens of an expression or an attribute's rest: words, "quoted" (kept with a leading
// quote mark so a constant stays a constant), and the operators.
std::vector<std::string> tokens(const std::string& s) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < s.size();) {
    const char c = s[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    if (c == '#') break;
    if (c == '"' || c == '\'') {
      std::string t(1, '"');
      for (++i; i < s.size() && s[i] != c; ++i) {
        if (s[i] == '\\' && i + 1 < s.size()) ++i;
        t += s[i];
      }
      ++i;
      out.push_back(t);
    } else if ((c == '&' || c == '|') && i + 1 < s.size() && s[i + 1] == c) {
      out.push_back(std::string(2, c));
      i += 2;
    } else if (c == '!' && i + 1 < s.size() && s[i + 1] == '=') {
      out.push_back("!=");
      i += 2;
    } else if (c == '!' || c == '(' || c == ')' || c == '=') {
      out.push_back(std::string(1, c));
      ++i;
    } else {
      std::size_t j = i;
      while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j])) &&
             std::string("!()=&|\"'#").find(s[j]) == std::string::npos) {
        ++j;
      }
      if (j == i) ++j;  // a lone & or |: a token of its own (a bad condition), not none
      out.push_back(s.substr(i, j - i));
      i = j;
    }
  }
  return out;
}

// expr: or := and ('||' and)*; and := unary ('&&' unary)*; unary := '!' unary | '(' or ')'
// | atom [('=' | '!=') atom]. Stops at `if` or the end.
struct ExprParser {
  const std::vector<std::string>& t;
  std::size_t i;
  bool bad = false;
  bool at(const char* s) const { return i < t.size() && t[i] == s; }
  E atom() {
    if (i >= t.size() || t[i] == "if") {
      bad = true;
      return leaf("n");
    }
    std::string n = t[i++];
    if (n[0] == '"') n = n.substr(1);
    return leaf(n);
  }
  E unary() {
    if (at("!")) {
      ++i;
      return op(Expr::Not, unary());
    }
    if (at("(")) {
      ++i;
      E e = orx();
      if (at(")"))
        ++i;
      else
        bad = true;
      return e;
    }
    E a = atom();
    if (at("=") || at("!=")) {
      const bool eq = t[i++] == "=";
      return op(eq ? Expr::Eq : Expr::Neq, a, atom());
    }
    return a;
  }
  E andx() {
    E e = unary();
    while (at("&&")) {
      ++i;
      e = op(Expr::And, e, unary());
    }
    return e;
  }
  E orx() {
    E e = andx();
    while (at("||")) {
      ++i;
      e = op(Expr::Or, e, andx());
    }
    return e;
  }
};

bool mentions(const E& e, const std::set<std::string>& names) {
  if (!e) return false;
  if (e->kind == Expr::Sym) return names.count(e->name) > 0;
  return mentions(e->a, names) || mentions(e->b, names);
}

}  // namespace

struct Kconfig::Impl {
  std::vector<Symbol> syms;
  std::map<std::string, int> index;
  std::map<std::string, std::vector<std::pair<std::string, E>>> selected_by;
  std::vector<std::string>* errors = nullptr;
  int choices = 0;

  Symbol& get(const std::string& name) {
    auto it = index.find(name);
    if (it != index.end()) return syms[it->second];
    index[name] = static_cast<int>(syms.size());
    syms.push_back(Symbol{});
    syms.back().name = name;
    return syms.back();
  }
  Symbol* find(const std::string& name) {
    auto it = index.find(name);
    return it == index.end() ? nullptr : &syms[it->second];
  }
  void reset_values() {
    for (auto& s : syms) s.state = 0;
  }

  // --- evaluation ---
  int tri(const E& e) {
    if (!e) return 2;
    switch (e->kind) {
      case Expr::Sym: {
        if (e->name == "y" || e->name == "m") return 2;
        Symbol* s = find(e->name);
        if (!s) return 0;
        if (s->is_choice) return visible(*s);
        return s->type == Type::Bool && value(*s) == "y" ? 2 : 0;
      }
      case Expr::Not:
        return 2 - tri(e->a);
      case Expr::And:
        return std::min(tri(e->a), tri(e->b));
      case Expr::Or:
        return std::max(tri(e->a), tri(e->b));
      case Expr::Eq:
        return text(e->a) == text(e->b) ? 2 : 0;
      case Expr::Neq:
        return text(e->a) != text(e->b) ? 2 : 0;
    }
    return 0;
  }
  std::string text(const E& e) {
    if (e->kind != Expr::Sym) return tri(e) ? "y" : "n";
    Symbol* s = find(e->name);
    return s && !s->is_choice ? value(*s) : e->name;
  }
  int visible(const Symbol& s) {
    int v = 0;
    for (const auto& p : s.prompts) v = std::max(v, tri(p));
    return v;
  }
  const Prop* first_applicable(const std::vector<Prop>& props) {
    for (const auto& p : props) {
      if (tri(p.cond)) return &p;
    }
    return nullptr;
  }
  int reverse(const Symbol& s) {
    int v = 0;
    auto it = selected_by.find(s.name);
    if (it == selected_by.end()) return 0;
    for (const auto& [by, cond] : it->second) v = std::max(v, std::min(tri(leaf(by)), tri(cond)));
    return v;
  }
  std::string chosen(Symbol& c) {
    std::vector<std::string> shown;
    for (const auto& m : c.members) {
      if (visible(*find(m))) shown.push_back(m);
    }
    auto shown_has = [&](const std::string& n) {
      return std::find(shown.begin(), shown.end(), n) != shown.end();
    };
    for (const auto& m : c.members) {
      const Symbol& s = *find(m);
      if (s.user_set && s.user == "y" && shown_has(m)) return m;
    }
    for (const auto& d : c.defaults) {
      if (tri(d.cond) && d.value->kind == Expr::Sym && shown_has(d.value->name)) {
        return d.value->name;
      }
    }
    return shown.empty() ? "" : shown.front();
  }
  std::string value(Symbol& s) {
    if (s.state == 2) return s.val;
    if (s.state == 1) {
      if (errors) errors->push_back("Kconfig: dependency loop through " + s.name);
      return "";
    }
    s.state = 1;
    s.written = false;
    std::string v;
    const int vis = s.is_choice ? 0 : visible(s);
    if (s.type == Type::Bool) {
      int t = 0;
      if (s.choice >= 0) {
        Symbol& c = syms[s.choice];
        t = vis && chosen(c) == s.name ? 2 : 0;
        s.written = vis > 0;
      } else if (vis && s.user_set) {
        t = s.user == "n" ? 0 : vis;
        s.written = true;
      } else if (const Prop* d = first_applicable(s.defaults)) {
        t = tri(d->value);
        s.written = true;
      }
      const int r = reverse(s);
      if (r) s.written = true;
      v = std::max(t, r) ? "y" : "n";
    } else if (s.type != Type::Unknown) {
      if (vis && s.user_set) {
        v = s.user;
        s.written = true;
      } else if (const Prop* d = first_applicable(s.defaults)) {
        v = text(d->value);
        s.written = true;
      } else if (vis) {
        s.written = true;
      }
      if ((s.type == Type::Int || s.type == Type::Hex) && !v.empty()) {
        if (const Prop* r = first_applicable(s.ranges)) {
          const int base = s.type == Type::Hex ? 16 : 10;
          try {
            const long long x = std::stoll(v, nullptr, base);
            const std::string lo = text(r->value);
            Symbol* his = find(r->hi);
            const std::string hi = his ? value(*his) : r->hi;
            if (x < std::stoll(lo, nullptr, 0)) v = lo;
            if (x > std::stoll(hi, nullptr, 0)) v = hi;
          } catch (...) {
          }
        }
      }
    }
    s.val = v;
    s.state = 2;
    return v;
  }
};

Kconfig::Kconfig() : impl_(std::make_unique<Impl>()) { impl_->errors = &errors_; }
Kconfig::~Kconfig() = default;
Kconfig::Kconfig(Kconfig&& o) noexcept
    : impl_(std::move(o.impl_)), errors_(std::move(o.errors_)), unknown_(std::move(o.unknown_)) {
  impl_->errors = &errors_;
}
Kconfig& Kconfig::operator=(Kconfig&& o) noexcept {
  impl_ = std::move(o.impl_);
  errors_ = std::move(o.errors_);
  unknown_ = std::move(o.unknown_);
  impl_->errors = &errors_;
  return *this;
}

namespace {

// `source` nested deeper than this is an error (deeper is a cycle spelled differently).
constexpr std::size_t kMaxSourceDepth = 64;

std::string read_text(const fs::path& p, bool* ok) {
  std::ifstream in(p, std::ios::binary);
  *ok = static_cast<bool>(in);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// One file's parser; blocks (menu, if, choice) and the entry being read are its state.
struct Parser {
  Kconfig::Impl& k;
  std::vector<std::string>& errors;
  std::string root;
  // The `source` lines being read, outermost first: a file that sources itself (directly
  // or through others) is an error, not an endless recursion.
  std::vector<std::string> sourcing;
  Parser(Kconfig::Impl& impl, std::vector<std::string>& errs, std::string dir)
      : k(impl), errors(errs), root(std::move(dir)) {}
  struct Block {
    enum Kind { Menu, If, Choice } kind;
    E dep;  // what everything inside depends on
    int choice = -1;
    std::vector<std::pair<std::string, E>> defined;  // a choice's entries, with own deps
  };
  std::vector<Block> blocks;
  // The entry being read: a symbol (sym >= 0), a menu (menu_block) or nothing.
  int sym = -1;
  int menu_block = -1;
  E local_dep;
  struct Raw {
    enum Kind { Prompt, Default, Range, Select } kind;
    E value, cond;
    std::string a, b;
  };
  std::vector<Raw> raw;

  E enclosing() const {
    E d;
    for (const auto& b : blocks) d = both(d, b.dep);
    return d;
  }
  void close_entry() {
    if (sym >= 0) {
      Symbol& s = k.syms[sym];
      const E dep = both(enclosing(), local_dep);
      for (auto& r : raw) {
        const E c = both(dep, r.cond);
        if (r.kind == Raw::Prompt) s.prompts.push_back(c);
        if (r.kind == Raw::Default) s.defaults.push_back({r.value, c, ""});
        if (r.kind == Raw::Range) s.ranges.push_back({sym_or_const(r.a), c, r.b});
        if (r.kind == Raw::Select) k.selected_by[r.a].push_back({s.name, c});
      }
      if (!blocks.empty() && blocks.back().kind == Block::Choice && !s.is_choice) {
        blocks.back().defined.push_back({s.name, local_dep});
      }
    }
    sym = -1;
    menu_block = -1;
    local_dep = nullptr;
    raw.clear();
  }
  static E sym_or_const(const std::string& t) { return leaf(t[0] == '"' ? t.substr(1) : t); }

  // `"prompt" [if expr]` or `expr [if expr]` after an attribute keyword.
  void value_and_cond(const std::vector<std::string>& t, std::size_t from, E* value, E* cond,
                      bool* bad) {
    ExprParser p{t, from};
    *value = p.orx();
    if (p.at("if")) {
      ++p.i;
      *cond = p.orx();
    }
    *bad = p.bad || p.i != t.size();
  }

  void parse(const std::string& text, const std::string& file) {
    std::istringstream in(text);
    std::string line, next;
    int n = 0;
    int help_indent = -1;  // inside help text: -1 no, 0 not yet known
    bool in_help = false;
    auto err = [&](const std::string& m) {
      errors.push_back(file + ":" + std::to_string(n) + ": " + m);
    };
    while (std::getline(in, line)) {
      ++n;
      while (!line.empty() && line.back() == '\\' && std::getline(in, next)) {
        line.pop_back();
        line += next;
        ++n;
      }
      if (in_help) {
        if (trim(line).empty()) continue;
        const int ind = indent_of(line);
        if (help_indent < 0) help_indent = ind;
        if (ind >= help_indent && ind > 0) continue;
        in_help = false;
      }
      const std::vector<std::string> t = tokens(line);
      if (t.empty()) continue;
      const std::string& kw = t[0];
      E value, cond;
      bool bad = false;
      if (kw == "config" || kw == "menuconfig") {
        close_entry();
        if (t.size() != 2) {
          err("`" + kw + "` takes one name");
          continue;
        }
        k.get(t[1]);
        sym = k.index[t[1]];
      } else if (kw == "choice") {
        close_entry();
        const std::string name = "<choice " + std::to_string(k.choices++) + ">";
        Symbol& c = k.get(name);
        c.is_choice = true;
        c.type = Type::Bool;
        sym = k.index[name];
        // The choice's own attributes depend on what encloses it, not on itself: its
        // block's condition is set once its first member starts (below).
        blocks.push_back({Block::Choice, nullptr, sym, {}});
      } else if (kw == "endchoice") {
        close_entry();
        if (blocks.empty() || blocks.back().kind != Block::Choice) {
          err("stray endchoice");
          continue;
        }
        Block b = blocks.back();
        blocks.pop_back();
        Symbol& c = k.syms[b.choice];
        std::set<std::string> members;
        for (const auto& [name, dep] : b.defined) {
          // An entry that depends on an earlier member is that member's sub-entry, as in
          // kconfig's menu tree: not a member of the choice.
          if (mentions(dep, members)) continue;
          members.insert(name);
          c.members.push_back(name);
          k.get(name).choice = b.choice;
        }
      } else if (kw == "menu") {
        close_entry();
        blocks.push_back({Block::Menu, nullptr, -1, {}});
        menu_block = static_cast<int>(blocks.size()) - 1;
      } else if (kw == "endmenu" || kw == "endif") {
        close_entry();
        const auto want = kw == "endmenu" ? Block::Menu : Block::If;
        if (blocks.empty() || blocks.back().kind != want) {
          err("stray " + kw);
          continue;
        }
        blocks.pop_back();
      } else if (kw == "if") {
        close_entry();
        ExprParser p{t, 1};
        E e = p.orx();
        if (p.bad) err("bad condition");
        blocks.push_back({Block::If, e, -1, {}});
      } else if (kw == "source") {
        close_entry();
        if (t.size() != 2) {
          err("`source` takes one path");
          continue;
        }
        std::string path = t[1][0] == '"' ? t[1].substr(1) : t[1];
        const std::string key = (fs::path(root) / path).lexically_normal().string();
        if (std::find(sourcing.begin(), sourcing.end(), key) != sourcing.end() ||
            sourcing.size() >= kMaxSourceDepth) {
          err("`source " + path + "` would read a file already being read (a cycle)");
          continue;
        }
        bool ok = false;
        const std::string body = read_text(fs::path(root) / path, &ok);
        if (!ok) {
          err("cannot read " + path);
          continue;
        }
        Parser sub{k, errors, root};
        sub.sourcing = sourcing;
        sub.sourcing.push_back(key);
        sub.blocks = blocks;
        sub.parse(body, path);
        sub.close_entry();
      } else if (kw == "mainmenu" || kw == "comment") {
        close_entry();
      } else if (kw == "help" || kw == "---help---") {
        in_help = true;
        help_indent = -1;
      } else if (kw == "depends" || kw == "visible") {
        std::size_t from = 1;
        if (t.size() > 1 && (t[1] == "on" || t[1] == "if")) from = 2;
        ExprParser p{t, from};
        E e = p.orx();
        if (p.bad || p.i != t.size()) err("bad condition");
        if (menu_block >= 0) {
          blocks[menu_block].dep = both(blocks[menu_block].dep, e);
        } else if (sym >= 0) {
          local_dep = both(local_dep, e);
        } else {
          err("`" + kw + "` outside an entry");
        }
      } else if (kw == "bool" || kw == "boolean" || kw == "tristate" || kw == "int" ||
                 kw == "hex" || kw == "string" || kw == "def_bool" || kw == "def_tristate") {
        if (sym < 0) {
          if (menu_block < 0) err("`" + kw + "` outside an entry");
          continue;
        }
        Symbol& s = k.syms[sym];
        s.type = kw == "int"      ? Type::Int
                 : kw == "hex"    ? Type::Hex
                 : kw == "string" ? Type::String
                                  : Type::Bool;
        if (t.size() > 1) {
          value_and_cond(t, 1, &value, &cond, &bad);
          if (bad) err("bad " + kw);
          const bool is_def = kw.rfind("def_", 0) == 0;
          raw.push_back({is_def ? Raw::Default : Raw::Prompt, value, cond, "", ""});
        }
      } else if (kw == "prompt") {
        value_and_cond(t, 1, &value, &cond, &bad);
        if (bad) err("bad prompt");
        raw.push_back({Raw::Prompt, value, cond, "", ""});
      } else if (kw == "default") {
        value_and_cond(t, 1, &value, &cond, &bad);
        if (bad) err("bad default");
        raw.push_back({Raw::Default, value, cond, "", ""});
      } else if (kw == "select" || kw == "imply") {
        if (t.size() < 2) {
          err("`" + kw + "` takes a name");
          continue;
        }
        if (kw == "imply") continue;  // a weak default: not used by the firmware
        ExprParser p{t, 2};
        if (p.at("if")) {
          ++p.i;
          cond = p.orx();
        }
        raw.push_back({Raw::Select, nullptr, cond, t[1], ""});
      } else if (kw == "range") {
        if (t.size() < 3) {
          err("`range` takes two ends");
          continue;
        }
        ExprParser p{t, 3};
        if (p.at("if")) {
          ++p.i;
          cond = p.orx();
        }
        raw.push_back({Raw::Range, nullptr, cond, t[1], t[2][0] == '"' ? t[2].substr(1) : t[2]});
      } else if (kw == "option" || kw == "optional" || kw == "modules" || kw == "transitional") {
        // Not used by the values the firmware needs.
      } else {
        err("unknown Kconfig keyword `" + kw + "`");
      }
      if (kw == "config" || kw == "menuconfig") {
        // Children of a choice depend on the choice being visible.
        for (auto& b : blocks) {
          if (b.kind == Block::Choice && !b.dep) b.dep = leaf(k.syms[b.choice].name);
        }
      }
    }
    if (in_help) in_help = false;
  }
};

}  // namespace

void Kconfig::parse_text(const std::string& text, const std::string& name) {
  Parser p{*impl_, errors_, "."};
  p.parse(text, name);
  p.close_entry();
  if (!p.blocks.empty()) errors_.push_back(name + ": a menu, if or choice is not closed");
  impl_->reset_values();
}

void Kconfig::parse_file(const std::string& root, const std::string& file) {
  bool ok = false;
  const std::string text = read_text(fs::path(root) / file, &ok);
  if (!ok) {
    errors_.push_back(file + ": cannot read it");
    return;
  }
  Parser p{*impl_, errors_, root};
  p.sourcing.push_back((fs::path(root) / file).lexically_normal().string());
  p.parse(text, file);
  p.close_entry();
  if (!p.blocks.empty()) errors_.push_back(file + ": a menu, if or choice is not closed");
  impl_->reset_values();
}

bool Kconfig::set_user_value(const std::string& line_in) {
  std::string line = trim(line_in);
  std::string name, v;
  static const std::string kNotSet = " is not set";
  if (line.rfind("# ", 0) == 0 && line.size() > kNotSet.size() &&
      line.compare(line.size() - kNotSet.size(), kNotSet.size(), kNotSet) == 0) {
    name = trim(line.substr(2, line.size() - 2 - kNotSet.size()));
    v = "n";
  } else {
    const auto eq = line.find('=');
    if (line.empty() || line[0] == '#' || eq == std::string::npos) return false;
    name = trim(line.substr(0, eq));
    v = trim(line.substr(eq + 1));
    if (v.size() >= 2 && v.front() == '"' && v.back() == '"') {
      std::string u;
      for (std::size_t i = 1; i + 1 < v.size(); ++i) {
        if (v[i] == '\\' && i + 2 < v.size()) ++i;
        u += v[i];
      }
      v = u;
    }
  }
  if (name.rfind("CONFIG_", 0) == 0) name = name.substr(7);
  Symbol* s = impl_->find(name);
  if (!s || s->is_choice) {
    unknown_.push_back(name);
    return false;
  }
  s->user_set = true;
  s->user = v == "m" ? "y" : v;
  impl_->reset_values();
  return true;
}

void Kconfig::read_config_text(const std::string& text, const std::string&) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) set_user_value(line);
}

std::string Kconfig::value(const std::string& name) {
  Symbol* s = impl_->find(name);
  return s && !s->is_choice ? impl_->value(*s) : "";
}

std::vector<std::pair<std::string, std::string>> Kconfig::resolved() {
  std::vector<std::pair<std::string, std::string>> out;
  for (auto& s : impl_->syms) {
    if (s.is_choice || s.type == Type::Unknown) continue;
    const std::string v = impl_->value(s);
    if (!s.written) continue;
    if (s.type == Type::Bool && v != "y") continue;
    if ((s.type == Type::Int || s.type == Type::Hex) && v.empty()) continue;
    out.push_back({s.name, v});
  }
  return out;
}

std::string Kconfig::autoconf_header() {
  std::string out =
      "/* Generated by crazysim's Kconfig evaluator (runtime/fwbuild/kconfig.h) from the\n"
      " * checkout's Kconfig and the chosen defconfig: the CONFIG_ macros of the real build's\n"
      " * include/generated/autoconf.h. */\n";
  for (const auto& [name, v] : resolved()) {
    const Symbol& s = *impl_->find(name);
    std::string text = v;
    if (s.type == Type::Bool) {
      text = "1";
    } else if (s.type == Type::Hex) {
      if (text.rfind("0x", 0) != 0 && text.rfind("0X", 0) != 0) text = "0x" + text;
    } else if (s.type == Type::String) {
      text = "\"";
      for (char c : v) {
        if (c == '"' || c == '\\') text += '\\';
        text += c;
      }
      text += "\"";
    }
    out += "#define CONFIG_" + name + " " + text + "\n";
  }
  return out;
}

std::map<std::string, std::string> Kconfig::config_map() {
  std::map<std::string, std::string> out;
  for (const auto& [name, v] : resolved()) {
    const Symbol& s = *impl_->find(name);
    out["CONFIG_" + name] = s.type == Type::String ? "\"" + v + "\"" : v;
  }
  return out;
}

}  // namespace crazysim::rt::fwbuild
