/* Refers to a function nothing defines: loading it must name the symbol. */
int crazysim_test_no_such_function(int);
int call_missing(int x) { return crazysim_test_no_such_function(x); }
