"""The words of the scenario language, read mechanically from the front end's source (dsl/):
the keywords the parser and the evaluator compare names with, the signals of
expectations, the commands of timelines and the unit names. The editors' grammars and the
language server's vocabulary are checked against these lists (grammar_check.py), so a
keyword added to dsl/ fails the check until every editor file knows it."""
import re
from pathlib import Path


def _read(src, rel):
    return Path(src, rel).read_text(encoding="utf-8")


def keywords(src):
    parser = _read(src, "dsl/parser.cpp")
    words = set(re.findall(r'(?:==|at_word\()\s*"([a-z_]+)"', parser))
    for m in re.finditer(r"std::set<std::string> \w+ = \{([^}]*)\}", parser):
        words |= set(re.findall(r'"([a-z_]+)"', m.group(1)))
    evaluator = _read(src, "dsl/evaluator.cpp")
    m = re.search(r"keys_for\(Context ctx\) \{(.*?)switch", evaluator, re.S)
    if not m:
        raise SystemExit("dsl/evaluator.cpp: keys_for() not found: update tests/editors/scn_words.py")
    words |= set(re.findall(r'"([a-z_]+)"', m.group(1)))
    if len(words) < 60:
        raise SystemExit("only %d keywords found in dsl/: the extraction is broken" % len(words))
    return sorted(words)


def signals(src):
    text = _read(src, "dsl/evaluator_expect.cpp")
    found = re.findall(r'\{"([a-z_]+)", SignalKind::', text)
    if len(found) < 20:
        raise SystemExit("dsl/evaluator_expect.cpp: the signal table was not found")
    return found


def commands(src):
    text = _read(src, "dsl/evaluator_commands.cpp")
    found = re.findall(r'\{"([a-z_]+)", &CommandEvaluator::build_', text)
    if len(found) < 8:
        raise SystemExit("dsl/evaluator_commands.cpp: the command table was not found")
    return found


def units(src):
    text = _read(src, "dsl/units.cpp")
    m = re.search(r"unit_table\(\) \{(.*?)\};", text, re.S)
    found = re.findall(r'\{"([^"]+)", \{Dim::', m.group(1)) if m else []
    if len(found) < 15:
        raise SystemExit("dsl/units.cpp: the unit table was not found")
    return found
