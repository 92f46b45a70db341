// Includes downwards (fine) and a folder that is no module.
#pragma once

#include <vector>

#include "runtime/ghost/c.h"
#include "runtime/low/a.h"
