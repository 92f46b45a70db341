// Includes upwards.
#pragma once

#include "runtime/high/b.h"
