"""A scenario's `stored` lines seen through cflib: the drone boots with the values in its
persistent storage (persistent_get_state: stored, with the value and the firmware's
default), they are live (a plain param read), persistent_clear empties the storage but
keeps the live value (as the real firmware until a reboot), and a drone without `stored`
lines has nothing stored."""
import math
import threading

import cflib_harness as h

args = h.parse_args()
h.import_cflib(args.vendor)

import cflib.crtp  # noqa: E402
from cflib.crazyflie import Crazyflie  # noqa: E402
from cflib.crazyflie.syncCrazyflie import SyncCrazyflie  # noqa: E402

SCENARIO = """scenario "persistent params preloaded for cflib"
duration 120 s
seed 1
drone cf1 at (0, 0, 0) m {
  stored "pm.lowVoltage" = 3.4
  stored "posCtlPid.thrustBase" = 38000
}
drone cf2 at (1, 0, 0) m
expect intact: not crashed([cf1, cf2])
"""

c = h.Checks()
cflib.crtp.init_drivers()
server = h.Server(args.crazysim, args.out, 'stored_params', SCENARIO)
links = []


def fresh_value(cf, name):
    """The param read from the drone now (a READ request), not cflib's cached copy."""
    done = threading.Event()
    out = []

    def cb(full_name, value):
        out.append(value)
        done.set()
    group, short = name.split('.')
    cf.param.add_update_callback(group=group, name=short, cb=cb)
    cf.param.request_param_update(name)
    done.wait(5)
    cf.param.remove_update_callback(group=group, name=short, cb=cb)
    return float(out[-1]) if out else None


def state(cf, name):
    r = h.call(cf.param.persistent_get_state, name)
    return r[1] if r is not None and len(r) == 2 else None


def connect(k):
    scf = SyncCrazyflie(server.uri(k), cf=Crazyflie(rw_cache=h.cache_dir(args.out)))
    scf.open_link()
    links.append(scf)
    c.check(h.wait_for(lambda: scf.cf.param.is_updated, 10), f'drone {k}: every param read')
    return scf.cf


try:
    cf = connect(0)
    s = state(cf, 'pm.lowVoltage')
    c.check(s is not None and s.is_stored, f'pm.lowVoltage is stored: {s}')
    c.check(s is not None and s.stored_value is not None
            and math.isclose(s.stored_value, 3.4, rel_tol=1e-6),
            f'pm.lowVoltage stored value 3.4: {s}')
    c.check(s is not None and math.isclose(s.default_value, 3.2, rel_tol=1e-6),
            f'pm.lowVoltage default is the firmware\'s 3.2: {s}')
    s = state(cf, 'posCtlPid.thrustBase')
    c.check(s is not None and s.is_stored and s.stored_value == 38000
            and s.default_value == 36000,
            f'posCtlPid.thrustBase (uint16) stored 38000, default 36000: {s}')

    # Live: the value cflib read on connect and a read now.
    cached = float(cf.param.get_value('pm.lowVoltage'))
    c.check(math.isclose(cached, 3.4, rel_tol=1e-6), f'pm.lowVoltage read on connect: {cached}')
    v = fresh_value(cf, 'pm.lowVoltage')
    c.check(v is not None and math.isclose(v, 3.4, rel_tol=1e-6), f'pm.lowVoltage read: {v}')
    v = fresh_value(cf, 'posCtlPid.thrustBase')
    c.check(v == 38000, f'posCtlPid.thrustBase read: {v}')

    # Cleared: nothing stored, the default unchanged, the live value kept until a reboot.
    r = h.call(cf.param.persistent_clear, 'pm.lowVoltage')
    c.check(r == ['pm.lowVoltage', True], f'persistent_clear: {r}')
    s = state(cf, 'pm.lowVoltage')
    c.check(s is not None and not s.is_stored and s.stored_value is None
            and math.isclose(s.default_value, 3.2, rel_tol=1e-6),
            f'pm.lowVoltage cleared, default 3.2: {s}')
    v = fresh_value(cf, 'pm.lowVoltage')
    c.check(v is not None and math.isclose(v, 3.4, rel_tol=1e-6),
            f'pm.lowVoltage still 3.4 after the clear: {v}')
    s = state(cf, 'posCtlPid.thrustBase')
    c.check(s is not None and s.is_stored, f'posCtlPid.thrustBase still stored: {s}')

    # The storage is the drone's own: the other drone has nothing stored.
    cf2 = connect(1)
    s = state(cf2, 'pm.lowVoltage')
    c.check(s is not None and not s.is_stored, f'drone 2: pm.lowVoltage not stored: {s}')
    v = fresh_value(cf2, 'pm.lowVoltage')
    c.check(v is not None and math.isclose(v, 3.2, rel_tol=1e-6), f'drone 2: 3.2: {v}')
except Exception as e:
    c.check(False, f'exception: {e!r}')
    raise
finally:
    for scf in links:
        try:
            scf.close_link()
        except Exception:
            pass
    c.finish(server)
