/* Test app: does not compile (an undeclared name on line 5). */
#include "app.h"

void appMain() {
  int x = undeclared_name + 1;
  (void)x;
}
