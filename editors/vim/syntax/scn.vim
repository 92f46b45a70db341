" Vim syntax file for crazysim scenario files (.scn; docs/scenario-language.md).
" Its word lists are checked against the front end's source (dsl/) by
" tests/editors/grammar_check.py (CTest editors.grammar): a keyword, signal, command or
" unit added to dsl/ must be added here.
if exists("b:current_syntax")
  finish
endif

syn case match

" Words that are also signals, commands or units are matches, not keywords, so that the
" signal, command and unit matches below can win where those apply.
syn keyword scnControl at broadcast else expect for from if import in let scenario step
syn keyword scnControl sweep to
syn keyword scnOperatorWord and implies not or
syn keyword scnTemporal after all always before between by during eventually fails least max
syn keyword scnTemporal mean most of rms seeds some until within
syn match scnTemporal "\<\%(min\)\>"
syn keyword scnSetting app bandwidth capacity charge config controller deck downlink_latency
syn keyword scnSetting drone drones_per_radio duration estimator firmware fleet gravity
syn keyword scnSetting ground gusts mass mocap model noise obstacle outage positioning radio
syn keyword scnSetting rate retries retry_interval room seed send sensor_noise stored
syn keyword scnSetting uplink_latency wind world
syn match scnSetting "\<\%(battery\|latency\|loss\|param\|set\|yaw\)\>"
syn keyword scnConstant true false on off

" Signals before a `(`, commands after a `.`.
syn match scnSignal "\<\%(altitude\|speed\|vertical_speed\|horizontal_speed\|acceleration\|tilt\|yaw\|tracking_error\|estimator_error\|battery\|touchdown_speed\|latency\|loss\|distance\|distance_to\|clearance\|log\|param\|separation\|horizontal_separation\|vertical_separation\|landed\|crashed\|flying\|inside\|outside\)\>\ze\s*("
syn match scnCommand "\.\zs\%(takeoff\|land\|go_to\|stop\|hover\|velocity\|follow\|set\|fault\|kill\|battery\|radio_outage\)\>"

syn match scnNumber "\<\d\+\%(\.\d\+\)\=\%([eE][+-]\=\d\+\)\="
" A unit after a number or a `)`: `2 m/s`, `(0, 0, 1) m`, `0.2 /s`, `90 %`.
syn match scnUnit "\%(\%(\d\|)\)\s*\)\@<=\%(%\|/\=\%(packets\|deg\|kHz\|mAh\|min\|rad\|Ah\|Hz\|cm\|kg\|km\|mA\|mV\|mm\|ms\|us\|V\|g\|m\|s\)\%(^-\=\d\)\=\%(/\%(packets\|deg\|kHz\|mAh\|min\|rad\|Ah\|Hz\|cm\|kg\|km\|mA\|mV\|mm\|ms\|us\|V\|g\|m\|s\)\%(^-\=\d\)\=\)*\>\)"

syn match scnEscape "\\." contained
syn region scnString start=+"+ skip=+\\.+ end=+"+ end=+$+ oneline contains=scnEscape
syn match scnComment "#.*$" contains=@Spell

hi def link scnControl Statement
hi def link scnOperatorWord Operator
hi def link scnTemporal Keyword
hi def link scnSetting Type
hi def link scnConstant Constant
hi def link scnSignal Function
hi def link scnCommand Function
hi def link scnNumber Number
hi def link scnUnit Special
hi def link scnString String
hi def link scnEscape SpecialChar
hi def link scnComment Comment

let b:current_syntax = "scn"
