#include "dsl/scenario.h"

namespace crazysim::dsl {

bool signal_is_bool(SignalKind k) {
  switch (k) {
    case SignalKind::Landed:
    case SignalKind::Crashed:
    case SignalKind::Flying:
    case SignalKind::Inside:
    case SignalKind::Outside:
      return true;
    default:
      return false;
  }
}

}  // namespace crazysim::dsl
