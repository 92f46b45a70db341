// `crazysim completion bash|zsh` and `crazysim manpage`: the shell completions and the
// manual page, generated from the command line's own definition (every subcommand, option
// and description the help text shows), so that they cannot drift from the program. The
// build writes them once (runtime/CMakeLists.txt) and the package installs them.
#include <cstdio>
#include <string>
#include <vector>

#include "runtime/cli/commands.h"

namespace crazysim::cli {
namespace {

// A subcommand with its path from the root ("firmware diff").
struct Node {
  std::string path;
  const CLI::App* app;
};

void collect(const CLI::App* app, const std::string& path, std::vector<Node>& out) {
  out.push_back({path, app});
  for (const CLI::App* sub : app->get_subcommands({})) {
    if (sub->get_group().empty()) continue;  // hidden
    collect(sub, path.empty() ? sub->get_name() : path + " " + sub->get_name(), out);
  }
}

std::vector<std::string> subcommand_names(const CLI::App* app) {
  std::vector<std::string> out;
  for (const CLI::App* sub : app->get_subcommands({}))
    if (!sub->get_group().empty()) out.push_back(sub->get_name());
  return out;
}

// The words a positional takes when it is one of a set (CLI::IsMember: its type name reads
// "TEXT:{bash,zsh}"), to complete as a subcommand is.
std::vector<std::string> positional_choices(const CLI::App* app) {
  std::vector<std::string> out;
  for (const CLI::Option* o : app->get_options()) {
    if (!o->get_positional() || !o->get_lnames().empty() || !o->get_snames().empty()) continue;
    const std::string type = o->get_type_name();
    const auto open = type.find('{'), close = type.rfind('}');
    if (open == std::string::npos || close == std::string::npos || close < open) continue;
    std::string item;
    for (char c : type.substr(open + 1, close - open - 1)) {
      if (c == ',') {
        if (!item.empty()) out.push_back(item);
        item.clear();
      } else if (c != ' ') {
        item += c;
      }
    }
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

// Every spelling of the app's named options (-j, --jobs, --help ...).
std::vector<std::string> option_names(const CLI::App* app) {
  std::vector<std::string> out;
  for (const CLI::Option* o : app->get_options()) {
    if (o->get_positional() && o->get_lnames().empty() && o->get_snames().empty()) continue;
    if (o->get_group().empty()) continue;
    for (const auto& s : o->get_snames()) out.push_back("-" + s);
    for (const auto& l : o->get_lnames()) out.push_back("--" + l);
  }
  return out;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : " ") + x;
  return s;
}

// roff: a backslash is \e, a hyphen in a name \-, a line may not start with . or '.
std::string roff(const std::string& text, bool hyphens = false) {
  std::string out;
  for (char c : text) {
    if (c == '\\')
      out += "\\e";
    else if (c == '-' && hyphens)
      out += "\\-";
    else
      out += c;
  }
  std::string lines, line;
  for (std::size_t i = 0; i <= out.size(); ++i) {
    if (i == out.size() || out[i] == '\n') {
      if (!line.empty() && (line[0] == '.' || line[0] == '\'')) line = "\\&" + line;
      lines += line;
      if (i < out.size()) lines += "\n";
      line.clear();
    } else {
      line += out[i];
    }
  }
  return lines;
}

std::string synopsis(const Node& n) {
  std::string s = "crazysim" + (n.path.empty() ? "" : " " + n.path);
  if (!subcommand_names(n.app).empty()) s += " SUBCOMMAND";
  if (!option_names(n.app).empty()) s += " [OPTIONS]";
  for (const CLI::Option* o : n.app->get_options())
    if (o->get_positional() && o->get_lnames().empty() && o->get_snames().empty())
      s += " " + o->get_name(true) + (o->get_items_expected_max() > 1 ? "..." : "");
  return s;
}

std::string man_page(const CLI::App& root) {
  std::vector<Node> nodes;
  collect(&root, "", nodes);
  std::string m;
  m += ".TH CRAZYSIM 1 \"\" \"crazysim " + std::string(CRAZYSIM_VERSION) + "\" \"User Commands\"\n";
  m += ".SH NAME\ncrazysim \\- lock-stepped, deterministic simulator for Crazyflie fleets\n";
  m += ".SH SYNOPSIS\n.B crazysim\n.I SUBCOMMAND\n[\\fIOPTIONS\\fR] [\\fIFILE\\fR...]\n";
  m += ".SH DESCRIPTION\n" +
       roff(
           "crazysim flies scenario files (.scn) that declare Crazyflie drones, the radio "
           "between them and a ground station, the plan they fly and what must hold; "
           "`crazysim check` flies them lock-stepped and deterministic, faster than real "
           "time, and answers pass or fail for every expectation with its margin. "
           "`crazysim serve` lets the stock cflib, cfclient and Crazyswarm2 fly the "
           "simulated drones over UDP. Every subcommand's options follow; `crazysim "
           "SUBCOMMAND --help` prints the same.") +
       "\n";
  m += ".SH SUBCOMMANDS\n";
  for (const Node& n : nodes) {
    if (n.path.empty()) continue;
    m += ".SS \"" + roff(synopsis(n), true) + "\"\n";
    m += roff(n.app->get_description()) + "\n";
    for (const CLI::Option* o : n.app->get_options()) {
      if (o->get_group().empty()) continue;
      std::string names;
      for (const auto& s : o->get_snames()) names += (names.empty() ? "" : ", ") + ("-" + s);
      for (const auto& l : o->get_lnames()) names += (names.empty() ? "" : ", ") + ("--" + l);
      if (names.empty()) names = o->get_name(true);
      const std::string type = o->get_type_name();
      m += ".TP\n\\fB" + roff(names, true) + "\\fR";
      if (!type.empty() && o->get_items_expected_max() > 0) m += " \\fI" + roff(type) + "\\fR";
      m += "\n" + roff(o->get_description().empty() ? "(no description)" : o->get_description()) +
           "\n";
    }
  }
  m += ".SH EXIT STATUS\n";
  m += ".TP\n0\nevery expectation holds (or the command succeeded)\n";
  m += ".TP\n1\nan expectation fails\n";
  m += ".TP\n2\nthe input has errors (a scenario's diagnostics give file, line and column)\n";
  m += ".TP\n3\nan internal error, or a drone's app or firmware fault ended a run\n";
  m += ".TP\n5\nnothing was judged (no expectation; `--allow-empty` makes it a pass)\n";
  m += ".TP\n130, 143\nstopped by SIGINT or SIGTERM (the reports written so far are marked "
       "incomplete)\n";
  m += ".SH FILES\n.TP\n~/.cache/crazysim\nbuilt apps and firmware checkouts "
       "(CRAZYSIM_CACHE_DIR overrides)\n";
  m += ".SH SEE ALSO\n" +
       roff(
           "The documentation installed with the package (docs/ in the source tree): the "
           "scenario language, verification, clients, the firmware in the loop.") +
       "\n";
  return m;
}

// The subcommand paths and, per path, its subcommands and options, as shell case arms.
struct Table {
  std::vector<std::string> paths;       // "", "check", "firmware diff"
  std::vector<std::string> subs, opts;  // per path
};

Table table(const CLI::App& root) {
  std::vector<Node> nodes;
  collect(&root, "", nodes);
  Table t;
  for (const Node& n : nodes) {
    t.paths.push_back(n.path);
    std::vector<std::string> words = subcommand_names(n.app);
    if (words.empty()) words = positional_choices(n.app);
    t.subs.push_back(join(words));
    t.opts.push_back(join(option_names(n.app)));
  }
  return t;
}

// The arms of both shells' `case` that walks the typed words to the subcommand they name
// (bash and zsh share the syntax of `case`).
std::string path_arms(const Table& t) {
  std::string s;
  for (const auto& p : t.paths)
    if (!p.empty()) s += "      \"" + p + "\") cmdpath=\"" + p + "\" ;;\n";
  return s;
}

std::string bash_completion(const CLI::App& root) {
  const Table t = table(root);
  std::string s =
      "# bash completion for crazysim (generated by `crazysim completion bash`)\n"
      "_crazysim() {\n"
      "  local cur=\"${COMP_WORDS[COMP_CWORD]}\" cmdpath=\"\" w i\n"
      "  for ((i = 1; i < COMP_CWORD; i++)); do\n"
      "    w=\"${COMP_WORDS[i]}\"\n"
      "    case \"$w\" in -*) continue ;; esac\n"
      "    case \"${cmdpath:+$cmdpath }$w\" in\n";
  s += path_arms(t);
  s += "    esac\n"
       "  done\n"
       "  local subs=\"\" opts=\"\"\n"
       "  case \"$cmdpath\" in\n";
  for (std::size_t i = 0; i < t.paths.size(); ++i)
    s += "    \"" + t.paths[i] + "\") subs=\"" + t.subs[i] + "\"; opts=\"" + t.opts[i] + "\" ;;\n";
  s += "  esac\n"
       "  if [[ \"$cur\" == -* ]]; then\n"
       "    COMPREPLY=($(compgen -W \"$opts\" -- \"$cur\"))\n"
       "  elif [[ -n \"$subs\" ]]; then\n"
       "    COMPREPLY=($(compgen -W \"$subs\" -- \"$cur\"))\n"
       "  else\n"
       "    COMPREPLY=($(compgen -f -- \"$cur\"))\n"
       "  fi\n"
       "}\n"
       "complete -o filenames -F _crazysim crazysim\n";
  return s;
}

std::string zsh_completion(const CLI::App& root) {
  const Table t = table(root);
  std::string s =
      "#compdef crazysim\n"
      "# zsh completion for crazysim (generated by `crazysim completion zsh`)\n"
      "_crazysim() {\n"
      "  local cmdpath=\"\" w i\n"
      "  for ((i = 2; i < CURRENT; i++)); do\n"
      "    w=${words[i]}\n"
      "    [[ $w == -* ]] && continue\n"
      "    case \"${cmdpath:+$cmdpath }$w\" in\n";
  s += path_arms(t);
  s += "    esac\n"
       "  done\n"
       "  local -a subs opts\n"
       "  case \"$cmdpath\" in\n";
  for (std::size_t i = 0; i < t.paths.size(); ++i)
    s += "    \"" + t.paths[i] + "\") subs=(" + t.subs[i] + "); opts=(" + t.opts[i] + ") ;;\n";
  s += "  esac\n"
       "  if [[ ${words[CURRENT]} == -* ]]; then\n"
       "    compadd -- $opts\n"
       "  elif (( ${#subs} )); then\n"
       "    compadd -- $subs\n"
       "  else\n"
       "    _files\n"
       "  fi\n"
       "}\n"
       "_crazysim \"$@\"\n";
  return s;
}

}  // namespace

void add_help_formats_commands(CLI::App& app, Runner& run) {
  auto shell = std::make_shared<std::string>();
  auto* completion =
      app.add_subcommand("completion",
                         "Print a shell completion script: bash (source it, or install it as "
                         "/usr/share/bash-completion/completions/crazysim) or zsh (as _crazysim "
                         "in a folder of $fpath)");
  completion->add_option("SHELL", *shell, "bash or zsh")
      ->required()
      ->check(CLI::IsMember({"bash", "zsh"}));
  const CLI::App* root = &app;
  completion->callback([&run, shell, root] {
    run = [shell, root] {
      const std::string text = *shell == "bash" ? bash_completion(*root) : zsh_completion(*root);
      std::fputs(text.c_str(), stdout);
      return 0;
    };
  });
  auto* manpage = app.add_subcommand("manpage", "Print the manual page (roff), crazysim(1)");
  manpage->group("");  // for the build and packagers: not in the help's list
  manpage->callback([&run, root] {
    run = [root] {
      std::fputs(man_page(*root).c_str(), stdout);
      return 0;
    };
  });
}

}  // namespace crazysim::cli
