#!/usr/bin/env python3
"""Writes editors/vscode/syntaxes/scn.tmLanguage.json and editors/vim/syntax/scn.vim (and
its ftdetect) from the words of dsl/'s source (tests/editors/scn_words.py). Run it after a
keyword, signal, command or unit is added to dsl/: `python3 editors/generate.py`; then give
the new keyword a line in runtime/lsp/vocabulary.cpp. CTest editors.grammar checks all three.
Which group a new keyword goes to (control, operator word, temporal; else setting) is
decided by the lists below."""
import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
os.chdir(ROOT)
import json, re
sys.path.insert(0, 'tests/editors')
import scn_words as w  # noqa: E402
kw=w.keywords('.'); sig=w.signals('.'); cmd=w.commands('.'); units=w.units('.')
control=['scenario','import','let','for','if','else','at','expect','sweep','in','from','to','step','broadcast']
words_op=['and','or','not','implies']
temporal=['always','eventually','until','during','by','within','after','before','between','fails','of','seeds','all','some','least','most','rms','max','min','mean']
other=[k for k in kw if k not in control+words_op+temporal]
def alt(ws): return '|'.join(sorted(set(ws), key=lambda s:(-len(s), s)))
plain_units=sorted([u for u in units if u!='%'], key=lambda s:(-len(s),s))
ualt='|'.join(re.escape(u) for u in plain_units)
unit_expr = r"(?:%|/?(?:" + ualt + r")(?:\^-?[0-9])?(?:/(?:" + ualt + r")(?:\^-?[0-9])?)*)(?![A-Za-z0-9_])"
g = {
 "$schema": "https://raw.githubusercontent.com/martinring/tmlanguage/master/tmlanguage.json",
 "name": "crazysim scenario",
 "scopeName": "source.scn",
 "fileTypes": ["scn"],
 "comment": "The crazysim scenario language (docs/scenario-language.md). Its word lists are checked against the front end's source by tests/editors/grammar_check.py (CTest editors.grammar): a keyword, signal, command or unit added to dsl/ must be added here.",
 "patterns": [
  {"include": "#comment"}, {"include": "#string"}, {"include": "#number"},
  {"include": "#unit-after-paren"}, {"include": "#command"}, {"include": "#declaration"},
  {"include": "#signal"}, {"include": "#keyword"}, {"include": "#constant"},
  {"include": "#call"}, {"include": "#operator"}
 ],
 "repository": {
  "comment": {"name": "comment.line.number-sign.scn", "match": "#.*$"},
  "string": {"name": "string.quoted.double.scn", "begin": "\"", "end": "\"|$",
             "patterns": [{"name": "constant.character.escape.scn", "match": "\\\\."}]},
  "number": {"match": r"(?<![A-Za-z0-9_])([0-9]+(?:\.[0-9]+)?(?:[eE][+-]?[0-9]+)?)(?:\s*(" + unit_expr + "))?",
             "captures": {"1": {"name": "constant.numeric.scn"}, "2": {"name": "keyword.other.unit.scn"}}},
  "unit-after-paren": {"match": r"(?<=\))\s*(" + unit_expr + ")",
             "captures": {"1": {"name": "keyword.other.unit.scn"}}},
  "command": {"match": r"(?<=\.)(" + alt(cmd) + r")\b", "captures": {"1": {"name": "entity.name.function.command.scn"}}},
  "declaration": {"match": r"\b(drone|fleet|let)\s+([A-Za-z_][A-Za-z0-9_]*)",
             "captures": {"1": {"name": "keyword.other.declaration.scn"}, "2": {"name": "variable.other.declaration.scn"}}},
  "signal": {"match": r"\b(" + alt(sig) + r")\b(?=\s*\()", "captures": {"1": {"name": "support.function.signal.scn"}}},
  "keyword": {"patterns": [
     {"name": "keyword.control.scn", "match": r"\b(?:" + alt(control) + r")\b"},
     {"name": "keyword.operator.word.scn", "match": r"\b(?:" + alt(words_op) + r")\b"},
     {"name": "keyword.other.temporal.scn", "match": r"\b(?:" + alt(temporal) + r")\b"},
     {"name": "keyword.other.setting.scn", "match": r"\b(?:" + alt(other) + r")\b"}]},
  "constant": {"name": "constant.language.scn", "match": r"\b(?:true|false|on|off)\b"},
  "call": {"match": r"\b([A-Za-z_][A-Za-z0-9_]*)(?=\s*\()", "captures": {"1": {"name": "entity.name.function.scn"}}},
  "operator": {"name": "keyword.operator.scn", "match": r"\.\.|<=|>=|==|!=|[-+*/^<>=%]"}
 }
}
with open('editors/vscode/syntaxes/scn.tmLanguage.json','w') as f:
    json.dump(g, f, indent=2); f.write('\n')
vim_units = '\\|'.join(plain_units)
sig_alt = '\\|'.join(sig); cmd_alt = '\\|'.join(cmd)
dual = set(kw) & (set(sig) | set(units) | set(cmd))
def wrap(words, group):
    out=[]; line=''
    for x in sorted(w for w in words if w not in dual):
        if len(line)+len(x)+1 > 70:
            out.append('syn keyword %s %s' % (group, line.strip())); line=''
        line += ' ' + x
    if line: out.append('syn keyword %s %s' % (group, line.strip()))
    d = sorted(w for w in words if w in dual)
    if d: out.append('syn match %s "\\<\\%%(%s\\)\\>"' % (group, '\\|'.join(d)))
    return '\n'.join(out)
BS='\\'
unit_pat = (r'\%(\%(\d\|)\)\s*\)\@<=\%(%\|/\=\%(' + vim_units + r'\)\%(^-\=\d\)\=\%(/\%(' + vim_units + r'\)\%(^-\=\d\)\=\)*\>\)')
parts = [
'" Vim syntax file for crazysim scenario files (.scn; docs/scenario-language.md).',
'" Its word lists are checked against the front end\'s source (dsl/) by',
'" tests/editors/grammar_check.py (CTest editors.grammar): a keyword, signal, command or',
'" unit added to dsl/ must be added here.',
'if exists("b:current_syntax")', '  finish', 'endif', '', 'syn case match', '',
'" Words that are also signals, commands or units are matches, not keywords, so that the',
'" signal, command and unit matches below can win where those apply.',
wrap(control, 'scnControl'), wrap(words_op, 'scnOperatorWord'), wrap(temporal, 'scnTemporal'),
wrap(other, 'scnSetting'), 'syn keyword scnConstant true false on off', '',
'" Signals before a `(`, commands after a `.`.',
'syn match scnSignal "\\<\\%(' + sig_alt + '\\)\\>\\ze\\s*("',
'syn match scnCommand "\\.\\zs\\%(' + cmd_alt + '\\)\\>"', '',
'syn match scnNumber "\\<\\d\\+\\%(\\.\\d\\+\\)\\=\\%([eE][+-]\\=\\d\\+\\)\\="',
'" A unit after a number or a `)`: `2 m/s`, `(0, 0, 1) m`, `0.2 /s`, `90 %`.',
'syn match scnUnit "' + unit_pat + '"', '',
'syn match scnEscape "\\\\." contained',
'syn region scnString start=+"+ skip=+\\\\.+ end=+"+ end=+$+ oneline contains=scnEscape',
'syn match scnComment "#.*$" contains=@Spell', '',
'hi def link scnControl Statement', 'hi def link scnOperatorWord Operator',
'hi def link scnTemporal Keyword', 'hi def link scnSetting Type',
'hi def link scnConstant Constant', 'hi def link scnSignal Function',
'hi def link scnCommand Function', 'hi def link scnNumber Number', 'hi def link scnUnit Special',
'hi def link scnString String', 'hi def link scnEscape SpecialChar', 'hi def link scnComment Comment',
'', 'let b:current_syntax = "scn"', '']
open('editors/vim/syntax/scn.vim','w').write('\n'.join(parts))
open('editors/vim/ftdetect/scn.vim','w').write('" crazysim scenario files (editors/vim/syntax/scn.vim)\nau BufRead,BufNewFile *.scn setfiletype scn\n')
