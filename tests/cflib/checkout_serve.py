"""The stock cflib against `crazysim serve` with a drone on the vendored crazyflie-firmware
release (`firmware "DIR"`): it connects and downloads the firmware's own TOC (names only a
checkout has, from the simulated drivers), reads and writes a param, reads persistent params as the firmware stores them (a
`stored` line of the scenario, cflib's persistent_get_state, persistent_store and
get_default_value), streams a log block, and flies the release's high-level commander (take
off, land) and cflib's MotionCommander (take off, a move, land), positioned by motion
capture."""
import os
import subprocess
import time

import cflib_harness as h

args = h.parse_args()
h.import_cflib(args.vendor)
checkout = os.path.join(args.vendor, 'crazyflie-firmware')
if not os.path.isfile(os.path.join(checkout, 'Kconfig')):
    print(f'skip: no vendored crazyflie-firmware under {args.vendor}')
    raise SystemExit(h.SKIP)

import cflib.crtp  # noqa: E402
from cflib.crazyflie import Crazyflie  # noqa: E402
from cflib.crazyflie.log import LogConfig  # noqa: E402
from cflib.positioning.motion_commander import MotionCommander  # noqa: E402
from cflib.crazyflie.syncCrazyflie import SyncCrazyflie  # noqa: E402

# Built before the server starts (a cold build takes longer than a client waits).
built = subprocess.run([args.crazysim, 'firmware', 'build', checkout], capture_output=True,
                       text=True, timeout=600)
if built.returncode != 0:
    print(built.stdout + built.stderr)
    raise SystemExit(1)

SCENARIO = f"""scenario "a drone on the release for cflib"
duration 120 s
seed 1
mocap {{ rate 100 Hz; noise 0.5 mm; latency 5 ms }}
drone cf1 at (0, 0, 0) m {{
  firmware "{checkout}"
  stored "pm.lowVoltage" = 3.4
}}
expect intact: not crashed(cf1)
"""

c = h.Checks()
cflib.crtp.init_drivers()
server = h.Server(args.crazysim, args.out, 'checkout_serve', SCENARIO)
scf = None

try:
    time.sleep(1.0)  # the drone boots before the server's first tick
    scf = SyncCrazyflie(server.uri(0), cf=Crazyflie(rw_cache=h.cache_dir(args.out)))
    scf.open_link()
    cf = scf.cf
    c.check(h.wait_for(lambda: cf.param.is_updated, 20), 'every param read on connect')
    toc = cf.param.toc.toc
    names = {f'{g}.{n}' for g in toc for n in toc[g]}
    c.check('motorPowerSet.m1' in names and 'imu_sensors.imuPhi' in names,
            f'the firmware\'s own TOC, its drivers\' params included ({len(names)} params)')
    c.check(int(cf.param.get_value('system.selftestPassed')) == 1, 'its self test passed')
    seen = []
    cf.param.add_update_callback(group='posCtlPid', name='zKp',
                                 cb=lambda nm, val: seen.append(float(val)))
    cf.param.set_value('posCtlPid.zKp', 2.5)
    c.check(h.wait_for(lambda: seen and abs(seen[-1] - 2.5) < 1e-6, 3),
            f'posCtlPid.zKp written and read back: {seen}')
    cf.param.set_value('posCtlPid.zKp', 2.0)

    # Persistent params, answered by the firmware's own param_logic.c and storage.
    def state(name):
        r = h.call(cf.param.persistent_get_state, name)
        return r[1] if r is not None and len(r) == 2 else None
    st = state('pm.lowVoltage')
    c.check(st is not None and st.is_stored and abs(st.stored_value - 3.4) < 1e-6
            and abs(st.default_value - 3.2) < 1e-6,
            f'pm.lowVoltage stored 3.4 by the scenario, default 3.2: {st}')
    st = state('pm.criticalLowVoltage')
    c.check(st is not None and not st.is_stored, f'pm.criticalLowVoltage not stored: {st}')
    cf.param.set_value('pm.criticalLowVoltage', 2.95)
    time.sleep(0.3)
    r = h.call(cf.param.persistent_store, 'pm.criticalLowVoltage')
    c.check(r == ['pm.criticalLowVoltage', True], f'persistent_store: {r}')
    st = state('pm.criticalLowVoltage')
    c.check(st is not None and st.is_stored and abs(st.stored_value - 2.95) < 1e-6
            and abs(st.default_value - 3.0) < 1e-6,
            f'pm.criticalLowVoltage stored 2.95, default 3.0: {st}')
    r = h.call(cf.param.get_default_value, 'posCtlPid.zKp')
    c.check(r is not None and abs(float(r[1]) - 2.0) < 1e-6,
            f'posCtlPid.zKp default value 2.0 (the image\'s, after writes): {r}')

    pose = LogConfig('Pose', 50)
    for n in ['stateEstimate.x', 'stateEstimate.y', 'stateEstimate.z', 'motor.m1']:
        pose.add_variable(n)
    got, errors = [], []
    pose.data_received_cb.add_callback(lambda ts, d, conf: got.append(d))
    pose.error_cb.add_callback(lambda conf, msg: errors.append(msg))
    cf.log.add_config(pose)
    pose.start()
    c.check(h.wait_for(lambda: len(got) >= 3, 5) and not errors,
            f'a log block streams ({len(got)} packets, errors {errors})')
    if got:
        c.check(abs(got[-1]['stateEstimate.z']) < 0.05 and got[-1]['motor.m1'] == 0,
                f'on the floor, motors off: {got[-1]}')

    cf.high_level_commander.takeoff(0.5, 1.5)
    time.sleep(3.0)
    c.check(got and abs(got[-1]['stateEstimate.z'] - 0.5) < 0.08 and got[-1]['motor.m1'] > 0,
            f'the release\'s high-level commander took off: {got[-1] if got else None}')
    cf.high_level_commander.land(0.0, 1.5)
    time.sleep(3.0)
    c.check(got and got[-1]['stateEstimate.z'] < 0.06, f'and landed: {got[-1] if got else None}')

    # cflib's MotionCommander: velocity setpoints from the client (the commander's
    # generic setpoints, hover mode), as a user's first script does.
    with MotionCommander(scf, default_height=0.4) as mc:
        time.sleep(1.0)
        c.check(got and abs(got[-1]['stateEstimate.z'] - 0.4) < 0.08,
                f'MotionCommander took off to 0.4 m: {got[-1] if got else None}')
        x0 = got[-1]['stateEstimate.x'] if got else 0.0
        mc.forward(0.3, velocity=0.3)
        time.sleep(0.5)
        c.check(got and abs(got[-1]['stateEstimate.x'] - x0 - 0.3) < 0.1,
                f'and moved 0.3 m forward: x {x0:.3f} -> {got[-1]["stateEstimate.x"]:.3f}')
    time.sleep(1.0)
    c.check(got and got[-1]['stateEstimate.z'] < 0.06,
            f'MotionCommander landed: {got[-1] if got else None}')
except Exception as e:
    c.check(False, f'exception: {e!r}')
    raise
finally:
    if scf:
        try:
            scf.close_link()
        except Exception:
            pass
    c.finish(server)
