#!/usr/bin/env python3
"""CTest editors.grammar: the editors' files know every word of the language.

The keyword, signal, command and unit lists are read from the front end's source
(tests/editors/scn_words.py), never written here. Then:
- the TextMate grammar (editors/vscode/syntaxes/scn.tmLanguage.json) is run, by a small
  TextMate tokenizer below (first-match-wins, begin/end rules, captures, includes), over a
  line for each word: every keyword is scoped keyword.*, every signal before `(`
  support.function.*, every command after `.` entity.name.function.*, every unit after a
  number and after `)` keyword.other.unit.*; words inside strings and comments and names
  that only start like a keyword are not keywords; and over every line of every .scn file of
  the repository: each keyword the line holds outside strings and comments (not a command
  after `.`, not a signal or call before `(`, not a unit) is scoped keyword.*;
- the Vim syntax file lists every keyword, signal, command and unit (and, when a `vim` is
  installed, Vim itself highlights each keyword with a scn group);
- the language server's vocabulary (runtime/lsp/vocabulary.cpp) explains every keyword and
  signal;
- the VS Code manifest declares the language, the grammar and its scope.
Usage: grammar_check.py SOURCE_DIR
"""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import scn_words  # noqa: E402

failures = []


def fail(msg):
    failures.append(msg)


# ---- a small TextMate tokenizer ---------------------------------------------------------
class Grammar:
    def __init__(self, data):
        self.repo = data.get("repository", {})
        self.top = data["patterns"]
        self.cache = {}

    def expand(self, patterns):
        out = []
        for p in patterns:
            if "include" in p:
                inc = p["include"]
                if inc == "$self" or inc == "$base":
                    out.extend(self.expand(self.top))
                elif inc.startswith("#"):
                    rule = self.repo[inc[1:]]
                    out.extend(self.expand([rule]))
                else:
                    raise SystemExit("include %s not supported" % inc)
            elif "match" in p or "begin" in p:
                out.append(p)
            elif "patterns" in p:
                out.extend(self.expand(p["patterns"]))
        return out

    def rx(self, pattern):
        if pattern not in self.cache:
            self.cache[pattern] = re.compile(pattern)
        return self.cache[pattern]

    def tokenize_line(self, line, stack):
        """Scopes per character of `line`; `stack` (begin/end rules open) is updated."""
        scopes = [[] for _ in line]

        def paint(a, b, name):
            for i in range(a, b):
                scopes[i].append(name)

        def paint_captures(m, caps):
            for k, v in caps.items():
                g = int(k)
                if g <= (m.re.groups or 0) and m.start(g) >= 0 and "name" in v:
                    paint(m.start(g), m.end(g), v["name"])

        pos = 0
        guard = 0
        while pos <= len(line):
            guard += 1
            if guard > 10 * (len(line) + 10):
                raise SystemExit("the tokenizer does not advance on: " + line)
            if stack:
                rule = stack[-1]
                candidates = [("end", rule)] + [("p", p) for p in self.expand(rule.get("patterns", []))]
            else:
                candidates = [("p", p) for p in self.expand(self.top)]
            best = None
            for kind, p in candidates:
                pat = p["end"] if kind == "end" else p.get("match", p.get("begin"))
                m = self.rx(pat).search(line, pos)
                if m and (best is None or m.start() < best[2].start()):
                    best = (kind, p, m)
            if best is None:
                if stack:  # the rule stays open past this line
                    paint(pos, len(line), stack[-1].get("name", ""))
                break
            kind, p, m = best
            inner = [r.get("name") for r in stack if r.get("name")]
            for i in range(pos, m.start()):
                scopes[i].extend(inner)
            if kind == "end":
                paint(m.start(), m.end(), p.get("name", "")) if p.get("name") else None
                for i in range(m.start(), m.end()):
                    scopes[i].extend(inner)
                stack.pop()
            elif "match" in p:
                for i in range(m.start(), m.end()):
                    scopes[i].extend(inner)
                if p.get("name"):
                    paint(m.start(), m.end(), p["name"])
                paint_captures(m, p.get("captures", {}))
            else:  # begin
                for i in range(m.start(), m.end()):
                    scopes[i].extend(inner)
                if p.get("name"):
                    paint(m.start(), m.end(), p["name"])
                paint_captures(m, p.get("beginCaptures", p.get("captures", {})))
                stack.append(p)
            if m.end() == m.start():
                if m.start() >= len(line):
                    break
                pos = m.end() + 1
            else:
                pos = m.end()
            if pos >= len(line) and not stack:
                break
        return scopes


def span_has(scopes, a, b, prefix):
    return all(any(s.startswith(prefix) for s in scopes[i]) for i in range(a, b))


def span_has_none(scopes, a, b, prefix):
    return all(not any(s.startswith(prefix) for s in scopes[i]) for i in range(a, b))


def check_word(g, line, word, prefix, nth=0):
    stack = []
    scopes = g.tokenize_line(line, stack)
    starts = [m.start() for m in re.finditer(r"(?<![A-Za-z0-9_])" + re.escape(word) + r"(?![A-Za-z0-9_])", line)]
    if len(starts) <= nth:
        fail("test line %r lacks %r" % (line, word))
        return
    a = starts[nth]
    if not span_has(scopes, a, a + len(word), prefix):
        got = sorted(set(s for i in range(a, a + len(word)) for s in scopes[i]))
        fail("grammar: `%s` in %r is not %s* (scopes %s)" % (word, line, prefix, got))


def main():
    src = Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    keywords = scn_words.keywords(src)
    signals = scn_words.signals(src)
    commands = scn_words.commands(src)
    units = scn_words.units(src)
    print("from dsl/: %d keywords, %d signals, %d commands, %d units"
          % (len(keywords), len(signals), len(commands), len(units)))

    # ---- TextMate -----------------------------------------------------------------------
    gpath = src / "editors/vscode/syntaxes/scn.tmLanguage.json"
    data = json.loads(gpath.read_text(encoding="utf-8"))
    g = Grammar(data)
    for k in keywords:
        check_word(g, "%s x" % k, k, "keyword")
        check_word(g, "  let y = 1; %s x" % k, k, "keyword")
    for s in signals:
        check_word(g, "expect %s(cf1) >= 1 m" % s, s, "support.function")
    for c in commands:
        check_word(g, "at 1 s: cf1.%s(x)" % c, c, "entity.name.function")
    for u in units:
        check_word(g, "let v = 2 %s" % u, u, "keyword.other.unit") if u != "%" else None
        if u == "%":
            stack = []
            sc = g.tokenize_line("loss 90 %", stack)
            if not span_has(sc, 8, 9, "keyword.other.unit"):
                fail("grammar: `%` after a number is not a unit")
        else:
            check_word(g, "drone cf1 at (0, 0, 0) %s" % u, u, "keyword.other.unit")
            check_word(g, "let a = 9.81 %s/s^2" % u, u, "keyword.other.unit")
    for line, word, prefix in [("let r = 0.2 /s", "s", "keyword.other.unit"),
                               ("sweep seed in 1..10", "10", "constant.numeric"),
                               ("duration 12.5 s", "12.5", "constant.numeric"),
                               ('scenario "drone at"', "drone", "string.quoted"),
                               ("# drone at 1 s", "drone", "comment.line"),
                               ('app "x" # expect', "expect", "comment.line")]:
        check_word(g, line, word, prefix)
    for line, word in [('scenario "drone at"', "drone"), ("# expect", "expect"),
                       ("let drones_x = landed_ok", "drones_x"), ("let q = cf1", "cf1"),
                       ("let q = expected", "expected")]:
        stack = []
        sc = g.tokenize_line(line, stack)
        a = line.index(word)
        if not span_has_none(sc, a, a + len(word), "keyword"):
            fail("grammar: `%s` in %r is scoped as a keyword" % (word, line))
    if g.tokenize_line('"open', []) is None:
        fail("grammar: an unclosed string")

    # Every keyword of every repository scenario, as the lexer would see it.
    kwset = set(keywords)
    checked = files = 0
    for path in sorted(src.rglob("*.scn")):
        if "build" in path.relative_to(src).parts[:1] or "hostile" in path.parts:
            continue
        files += 1
        for n, line in enumerate(path.read_text(encoding="utf-8", errors="replace").split("\n"), 1):
            stack = []
            sc = g.tokenize_line(line, stack)
            if stack:
                fail("%s:%d: a grammar rule stays open past the end of the line" % (path, n))
            for m in re.finditer(r"[A-Za-z_][A-Za-z0-9_]*", line):
                w, a, b = m.group(), m.start(), m.end()
                if w not in kwset or (a > 0 and (line[a - 1].isalnum() or line[a - 1] == "_")):
                    continue
                if any(s.startswith(("string", "comment")) for s in sc[a]):
                    continue
                if a > 0 and line[a - 1] == ".":
                    continue
                if re.match(r"\s*\(", line[b:]) or any(s.startswith("keyword.other.unit") for s in sc[a]):
                    continue
                checked += 1
                if not span_has(sc, a, b, "keyword"):
                    fail("%s:%d:%d: `%s` is not highlighted as a keyword" % (path, n, a + 1, w))
    print("grammar: %d keyword uses in %d repository scenarios highlighted" % (checked, files))
    if files < 100 or checked < 1000:
        fail("too few scenarios or keywords seen (%d files, %d keywords)" % (files, checked))

    # ---- Vim ----------------------------------------------------------------------------
    vim_text = (src / "editors/vim/syntax/scn.vim").read_text(encoding="utf-8")
    vim_keywords = set()
    for m in re.finditer(r"^syn keyword \w+ (.*)$", vim_text, re.M):
        vim_keywords |= set(m.group(1).split())
    for m in re.finditer(r'^syn match scn(?:Control|OperatorWord|Temporal|Setting) "(.*)"$',
                         vim_text, re.M):
        vim_keywords |= set(re.findall(r"[a-z_]+", m.group(1)))
    for k in keywords:
        if k not in vim_keywords:
            fail("vim: keyword `%s` is in no `syn keyword` list" % k)
    sig_m = re.search(r'^syn match scnSignal "(.*)"$', vim_text, re.M)
    cmd_m = re.search(r'^syn match scnCommand "(.*)"$', vim_text, re.M)
    unit_m = re.search(r'^syn match scnUnit "(.*)"$', vim_text, re.M)
    for name, m, words in [("signal", sig_m, signals), ("command", cmd_m, commands),
                           ("unit", unit_m, [u for u in units if u != "%"])]:
        alts = set(re.findall(r"[A-Za-z_]+", m.group(1))) if m else set()
        for x in words:
            if x not in alts:
                fail("vim: %s `%s` is not in the scn%s match" % (name, x, name.capitalize()))
    vim = shutil.which("vim")
    if vim:
        check_with_vim(vim, src, keywords, units)
    else:
        print("vim: not installed; the syntax file's lists were checked, not Vim's highlighting")

    # ---- the language server's vocabulary ------------------------------------------------
    voc = (src / "runtime/lsp/vocabulary.cpp").read_text(encoding="utf-8")

    def table(fn):
        m = re.search(r"const std::vector<Word>& %s\(\) \{(.*?)\n  \};" % fn, voc, re.S)
        return set(re.findall(r'\{"([a-z_]+)",', m.group(1))) if m else set()

    for k in keywords:
        if k not in table("keywords"):
            fail("runtime/lsp/vocabulary.cpp: keyword `%s` has no entry in keywords()" % k)
    for s in signals:
        if s not in table("signals"):
            fail("runtime/lsp/vocabulary.cpp: signal `%s` has no entry in signals()" % s)

    # ---- the VS Code manifest -----------------------------------------------------------
    pkg = json.loads((src / "editors/vscode/package.json").read_text(encoding="utf-8"))
    langs = pkg["contributes"]["languages"]
    if not any(l["id"] == "scn" and ".scn" in l["extensions"] for l in langs):
        fail("package.json: no language scn for .scn files")
    for gr in pkg["contributes"]["grammars"]:
        if gr["scopeName"] != data["scopeName"] or not (src / "editors/vscode" / gr["path"]).exists():
            fail("package.json: grammar %s does not name %s" % (gr, gpath))
    for lang in langs:
        if not (src / "editors/vscode" / lang["configuration"]).exists():
            fail("package.json: %s is missing" % lang["configuration"])
    json.loads((src / "editors/vscode/language-configuration.json").read_text(encoding="utf-8"))

    if failures:
        for f in failures:
            print("FAIL: " + f)
        print("%d failures" % len(failures))
        return 1
    print("editors: OK")
    return 0


def check_with_vim(vim, src, keywords, units):
    """Vim itself: the syntax group at each keyword and unit of a sample buffer."""
    lines = ["%s x" % k for k in keywords] + ["let v = 2 %s" % u for u in units if u != "%"]
    with tempfile.TemporaryDirectory() as d:
        sample = Path(d, "sample.scn")
        sample.write_text("\n".join(lines) + "\n")
        out = Path(d, "groups.txt")
        script = Path(d, "check.vim")
        script.write_text(
            "set nocompatible\n"
            "execute 'set runtimepath^=' . fnameescape('%s')\n"
            "filetype on\nsyntax on\n"
            "execute 'edit ' . fnameescape('%s')\n"
            "let r = []\n"
            "for l in range(1, line('$'))\n"
            "  let t = getline(l)\n"
            "  let c = t =~# '^let v = 2 ' ? 11 : 1\n"
            "  call add(r, synIDattr(synID(l, c, 1), 'name'))\n"
            "endfor\n"
            "call writefile([&filetype] + r, '%s')\nqa!\n" % (src / "editors/vim", sample, out))
        try:
            subprocess.run([vim, "-Nu", "NONE", "-i", "NONE", "-es", "-S", str(script)],
                           timeout=60, check=False, stdin=subprocess.DEVNULL,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        except subprocess.TimeoutExpired:
            fail("vim: timed out")
            return
        if not out.exists():
            fail("vim: no result (the script did not run)")
            return
        got = out.read_text().split("\n")
        if got[0] != "scn":
            fail("vim: ftdetect did not set filetype scn (got %r)" % got[0])
        for line, group in zip(lines, got[1:]):
            want = "scnUnit" if line.startswith("let v = 2 ") else "scn"
            if not group.startswith(want) or group in ("scnUnit",) and want == "scn":
                fail("vim: %r highlights as %r" % (line, group))
        print("vim: %s highlights %d keywords and %d units" % (vim, len(keywords), len(units) - 1))


if __name__ == "__main__":
    sys.exit(main())
