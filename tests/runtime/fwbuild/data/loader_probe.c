/* A small shared object for tests/runtime/fwbuild/module_loader_test.cpp, linked as the
 * firmware module is (-fPIC, -Bsymbolic): globals in .data and .bss, a table of pointers
 * (relocated), a constructor, calls into libc and libm, a static function. */
#include <math.h>
#include <stdio.h>
#include <string.h>

int probe_data = 42;
int probe_bss;
int probe_constructed;
static const char *const names[] = {"alpha", "beta"};
const char *const *probe_names = names;

__attribute__((constructor)) static void construct(void) { probe_constructed = 7; }

static __attribute__((noinline)) int add_in_private(int a, int b) { return a + b * 3; }

int probe_add(int a, int b) { return add_in_private(a, b); }
int probe_bump(void) { return ++probe_bss; }
float probe_sqrt(float x) { return sqrtf(x); }
int probe_format(char *out, int size, int v) { return snprintf(out, (size_t)size, "v=%d", v); }
size_t probe_strlen(const char *s) { return strlen(s); }
void *probe_private_function(void) { return (void *)&add_in_private; }
