"""cflib's persistent-param API on a persistent name (pm.lowVoltage), default values, a
12-variable log block, and cfclient's flight-tab log blocks by their variable lists (its
Motors block and its pose logger) with the params its flight tab sets."""
import math
import time

import cflib_harness as h

args = h.parse_args()
h.import_cflib(args.vendor)

import cflib.crtp  # noqa: E402
from cflib.crazyflie import Crazyflie  # noqa: E402
from cflib.crazyflie.log import LogConfig  # noqa: E402
from cflib.crazyflie.syncCrazyflie import SyncCrazyflie  # noqa: E402

SCENARIO = """scenario "one drone for cflib's param and log APIs"
duration 120 s
seed 1
fleet cf = line(count: 1, spacing: 1 m)
expect intact: not crashed(cf)
"""

c = h.Checks()
cflib.crtp.init_drivers()
server = h.Server(args.crazysim, args.out, 'params_and_logs', SCENARIO)
scf = None


try:
    scf = SyncCrazyflie(server.uri(0), cf=Crazyflie(rw_cache=h.cache_dir(args.out)))
    scf.open_link()
    cf = scf.cf
    c.check(h.wait_for(lambda: cf.param.is_updated, 10), 'every param read on connect')

    # Persistent params: the TOC marks them (cflib fetches the extended type of each).
    toc = cf.param.toc.toc
    persistent = [f'{g}.{n}' for g in toc for n in toc[g] if toc[g][n].is_persistent()]
    print(f'{len(persistent)} persistent params', flush=True)
    c.check('pm.lowVoltage' in persistent and 'supervisor.tmblChckEn' in persistent,
            f'pm.lowVoltage and supervisor.tmblChckEn are persistent ({len(persistent)})')
    c.check('stabilizer.controller' not in persistent, 'stabilizer.controller is not')

    name = 'pm.lowVoltage'
    r = h.call(cf.param.persistent_get_state, name)
    c.check(r is not None and not r[1].is_stored and math.isclose(r[1].default_value, 3.2,
                                                                  rel_tol=1e-6),
            f'{name}: not stored, default 3.2: {r and r[1]}')
    r = h.call(cf.param.get_default_value, name)
    c.check(r is not None and math.isclose(r[1], 3.2, rel_tol=1e-6), f'default value {r}')
    cf.param.set_value(name, 3.4)
    time.sleep(0.3)
    r = h.call(cf.param.persistent_store, name)
    c.check(r == [name, True], f'persistent_store: {r}')
    r = h.call(cf.param.persistent_get_state, name)
    c.check(r is not None and r[1].is_stored and math.isclose(r[1].stored_value, 3.4,
                                                              rel_tol=1e-6),
            f'{name}: stored 3.4: {r and r[1]}')
    r = h.call(cf.param.persistent_clear, name)
    c.check(r == [name, True], f'persistent_clear: {r}')
    r = h.call(cf.param.persistent_get_state, name)
    c.check(r is not None and not r[1].is_stored, f'{name}: cleared: {r and r[1]}')

    # A 12-variable block: 6 FP16, 4 uint16, an int8 and a uint8 (22 bytes).
    names12 = ['acc.x', 'acc.y', 'acc.z', 'gyro.x', 'gyro.y', 'gyro.z', 'motor.m1',
               'motor.m2', 'motor.m3', 'motor.m4', 'pm.state', 'radio.rssi']
    lg = LogConfig(name='twelve', period_in_ms=50)
    for n in names12:
        lg.add_variable(n, 'FP16' if n.startswith(('acc', 'gyro')) else None)
    got = []
    errors = []
    lg.data_received_cb.add_callback(lambda ts, d, conf: got.append(d))
    lg.error_cb.add_callback(lambda conf, msg: errors.append(msg))
    cf.log.add_config(lg)
    lg.start()
    c.check(h.wait_for(lambda: len(got) >= 3, 3) and not errors,
            f'a 12-variable block streams ({len(got)} packets, errors {errors})')
    if got:
        d = got[-1]
        c.check(len(d) == 12 and abs(d['acc.z'] - 1.0) < 0.05 and d['motor.m1'] == 0,
                f'its values (acc.z about 1 g at rest, motors off): {d}')
    lg.stop()

    # cfclient's flight tab: the Motors block and the pose logger.
    motors = LogConfig('Motors', 100)
    motors.add_variable('stabilizer.thrust', 'uint16_t')
    for n in ['motor.m1', 'motor.m2', 'motor.m3', 'motor.m4', 'sys.canfly']:
        motors.add_variable(n)
    if cf.log.toc.get_element_by_complete_name('supervisor.info'):
        motors.add_variable('supervisor.info')
    pose = LogConfig('Pose', 100)
    for n in ['stateEstimate.x', 'stateEstimate.y', 'stateEstimate.z', 'stateEstimate.roll',
              'stateEstimate.pitch', 'stateEstimate.yaw']:
        pose.add_variable(n)
    data = {'Motors': [], 'Pose': []}
    for b in (motors, pose):
        b.data_received_cb.add_callback(lambda ts, d, conf: data[conf.name].append(d))
        b.error_cb.add_callback(lambda conf, msg: errors.append(f'{conf.name}: {msg}'))
        cf.log.add_config(b)
        b.start()
    c.check(h.wait_for(lambda: len(data['Motors']) >= 2 and len(data['Pose']) >= 2, 3)
            and not errors, f'the flight tab blocks stream (errors {errors})')
    if data['Motors']:
        m = data['Motors'][-1]
        c.check(m.get('sys.canfly') == 1 and m.get('supervisor.info', 0) & 0x08,
                f'Motors block: can fly on the ground with positioning: {m}')
    if data['Pose']:
        p = data['Pose'][-1]
        c.check(abs(p['stateEstimate.z']) < 0.05, f'Pose block: on the floor: {p}')

    # The params cfclient's flight tab sets (take-off button, althold toggle, LED ring).
    for n, v in [('commander.enHighLevel', 1), ('flightmode.althold', 1),
                 ('ring.headlightEnable', 1), ('ring.effect', 7)]:
        seen = []
        cf.param.add_update_callback(group=n.split('.')[0], name=n.split('.')[1],
                                     cb=lambda nm, val, seen=seen: seen.append(val))
        cf.param.set_value(n, v)
        c.check(h.wait_for(lambda: seen and int(seen[-1]) == v, 3), f'{n} set to {v}: {seen}')
    cf.param.set_value('flightmode.althold', 0)

    # Take off and land with the high-level commander, as the flight tab's buttons do.
    cf.high_level_commander.takeoff(0.5, 1.0)
    time.sleep(2.0)
    c.check(abs(data['Pose'][-1]['stateEstimate.z'] - 0.5) < 0.08,
            f'take-off button: {data["Pose"][-1]}')
    c.check(data['Motors'][-1]['sys.canfly'] == 1 and data['Motors'][-1]['motor.m1'] > 0,
            f'Motors block while flying: {data["Motors"][-1]}')
    cf.high_level_commander.land(0.0, 1.0)
    time.sleep(2.0)
    c.check(data['Pose'][-1]['stateEstimate.z'] < 0.06, f'land button: {data["Pose"][-1]}')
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
