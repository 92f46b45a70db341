" crazysim scenario files (editors/vim/syntax/scn.vim)
au BufRead,BufNewFile *.scn setfiletype scn
