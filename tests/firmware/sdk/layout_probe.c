/* The SDK's layouts as a C compiler sees them (an app's view); compared with the firmware's
 * in layout_test.cpp. */
#include <stddef.h>

#include "controller.h"
#include "stabilizer_types.h"

#define SIZE(T) sizeof(T),
#define FIELD(T, M) offsetof(T, M),
const size_t crazysim_sdk_layout_c[] = {
#include "layout_fields.h"
};
const size_t crazysim_sdk_layout_c_count = sizeof(crazysim_sdk_layout_c) / sizeof(size_t);
