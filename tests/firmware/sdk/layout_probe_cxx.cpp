// The SDK's layouts as a C++ compiler sees them (a C++ app's view).
#include <cstddef>

#include "controller.h"
#include "stabilizer_types.h"

#define SIZE(T) sizeof(T),
#define FIELD(T, M) offsetof(T, M),
extern const std::size_t crazysim_sdk_layout_cxx[] = {
#include "layout_fields.h"
};
extern const std::size_t crazysim_sdk_layout_cxx_count =
    sizeof(crazysim_sdk_layout_cxx) / sizeof(std::size_t);
