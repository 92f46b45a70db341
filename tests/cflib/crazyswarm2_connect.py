"""Crazyswarm2's cflib backend, as its crazyflie_server.py drives three drones with the
default crazyflies.yaml: on connect it sets every `firmware_params` entry by name
(set_value_raw with the TOC's type), starts the `pose`, `status` and `odom` log topics
(odom in FP16), then a flight: takeoff, trajectory upload and start, full-state
streaming, notifySetpointsStop, land; the poses from the logs are checked at each step."""
import math
import struct
import threading
import time

import cflib_harness as h

args = h.parse_args()
h.import_cflib(args.vendor)

import cflib.crtp  # noqa: E402
from cflib.crazyflie import Crazyflie  # noqa: E402
from cflib.crazyflie.log import LogConfig  # noqa: E402
from cflib.crazyflie.mem import MemoryElement, Poly4D  # noqa: E402
from cflib.crazyflie.syncCrazyflie import SyncCrazyflie  # noqa: E402

N = 3
SCENARIO = """scenario "three drones for Crazyswarm2's cflib backend"
duration 120 s
seed 1
fleet cf = line(count: 3, spacing: 1 m)
expect intact: not crashed(cf)
"""

# crazyflies.yaml (Crazyswarm2 main): all.firmware_params.
FIRMWARE_PARAMS = {
    'commander.enHighLevel': 1,
    'stabilizer.estimator': 2,
    'stabilizer.controller': 2,
    'locSrv.extPosStdDev': 1e-3,
    'locSrv.extQuatStdDev': 0.5e-1,
}
# crazyflie_server.py: default_log_vars; odom is added as FP16.
TOPICS = {
    'pose': (10, ['stateEstimate.x', 'stateEstimate.y', 'stateEstimate.z',
                  'stabilizer.roll', 'stabilizer.pitch', 'stabilizer.yaw']),
    'status': (1, ['supervisor.info', 'pm.vbatMV', 'pm.state', 'radio.rssi']),
    'odom': (10, ['stateEstimate.x', 'stateEstimate.y', 'stateEstimate.z',
                  'stabilizer.yaw', 'stabilizer.roll', 'stabilizer.pitch',
                  'kalman.statePX', 'kalman.statePY', 'kalman.statePZ',
                  'gyro.z', 'gyro.x', 'gyro.y']),
}
TYPE_INDEX = {'uint8_t': 0x08, 'uint16_t': 0x09, 'uint32_t': 0x0A, 'int8_t': 0x00,
              'int16_t': 0x01, 'int32_t': 0x02, 'float': 0x06}

c = h.Checks()
cflib.crtp.init_drivers()
server = h.Server(args.crazysim, args.out, 'crazyswarm2', SCENARIO)
cache = h.cache_dir(args.out)
latest = [{} for _ in range(N)]
counts = [{t: 0 for t in TOPICS} for _ in range(N)]
errors = []
lock = threading.Lock()


def on_data(k, topic):
    def cb(ts, data, conf):
        with lock:
            latest[k][topic] = data
            counts[k][topic] += 1
    return cb


def on_error(conf, msg):
    errors.append(f'{conf.name}: {msg}')


scfs = []
try:
    t0 = time.time()
    for k in range(N):
        scf = SyncCrazyflie(server.uri(k), cf=Crazyflie(rw_cache=cache))
        scf.open_link()
        scfs.append(scf)
    c.check(True, 'connect')
    print(f'connected to {N} drones in {time.time() - t0:.2f} s', flush=True)

    for k, scf in enumerate(scfs):
        cf = scf.cf
        replies = {}

        def misc(pk, replies=replies):
            if pk.channel == 3 and pk.data[0] == 0:
                parts = bytes(pk.data[1:]).split(b'\0')
                replies[parts[0].decode() + '.' + parts[1].decode()] = pk.data[-1]
        cf.add_port_callback(2, misc)
        for name, value in FIRMWARE_PARAMS.items():
            el = cf.param.toc.get_element_by_complete_name(name)
            if not c.check(el is not None, f'cf{k + 1}: {name} in the param TOC'):
                continue
            cf.param.set_value_raw(name, TYPE_INDEX[el.ctype], value)
        c.check(h.wait_for(lambda: len(replies) == len(FIRMWARE_PARAMS), 5),
                f'cf{k + 1}: a set-by-name reply for each param ({len(replies)})')
        for name, err in replies.items():
            c.check(err == 0, f'cf{k + 1}: set {name} answered error {err}')
        cf.remove_port_callback(2, misc)
        got = {}
        for name in FIRMWARE_PARAMS:
            cf.param.add_update_callback(group=name.split('.')[0], name=name.split('.')[1],
                                         cb=lambda n, v, got=got: got.__setitem__(n, float(v)))
            cf.param.request_param_update(name)
        h.wait_for(lambda: len(got) == len(FIRMWARE_PARAMS), 5)
        for name, value in FIRMWARE_PARAMS.items():
            c.check(name in got and math.isclose(got[name], value, rel_tol=1e-6),
                    f'cf{k + 1}: {name} reads {got.get(name)}, set {value}')

        for topic, (freq, names) in TOPICS.items():
            lg = LogConfig(name=topic, period_in_ms=1000 / freq)
            for n in names:
                if topic == 'odom':
                    lg.add_variable(n, 'FP16')
                else:
                    lg.add_variable(n)
            try:
                cf.log.add_config(lg)
            except KeyError as e:
                c.check(False, f'cf{k + 1}: topic {topic}: {e}')
                continue
            lg.data_received_cb.add_callback(on_data(k, topic))
            lg.error_cb.add_callback(on_error)
            lg.start()

    c.check(h.wait_for(lambda: all(counts[k][t] > 0 for k in range(N) for t in TOPICS), 4),
            f'every topic publishes on every drone: {counts}')
    c.check(not errors, f'no log errors: {errors}')

    def pose(k):
        with lock:
            d = latest[k].get('pose', {})
        return [d.get('stateEstimate.x', math.nan), d.get('stateEstimate.y', math.nan),
                d.get('stateEstimate.z', math.nan)]

    start = [pose(k) for k in range(N)]
    for k in range(N):
        c.check(math.isclose(start[k][0], float(k), abs_tol=0.05) and abs(start[k][2]) < 0.05,
                f'cf{k + 1} starts at ({k}, 0, 0): {start[k]}')
        with lock:
            st = latest[k].get('status', {})
            od = latest[k].get('odom', {})
        c.check(3000 < st.get('pm.vbatMV', 0) < 4300, f'cf{k + 1}: status pm.vbatMV {st}')
        c.check(st.get('radio.rssi', 0) > 0, f'cf{k + 1}: status radio.rssi {st}')
        c.check(math.isclose(od.get('stateEstimate.x', math.nan), float(k), abs_tol=0.05),
                f'cf{k + 1}: odom (FP16) x {od}')

    for scf in scfs:
        scf.cf.high_level_commander.takeoff(0.5, 2.0)
    time.sleep(3.0)
    for k in range(N):
        p = pose(k)
        c.check(abs(p[2] - 0.5) < 0.08 and abs(p[0] - k) < 0.1,
                f'cf{k + 1} hovers at 0.5 m after takeoff: {p}')

    # One poly4d piece, x(t) = 0.15 t over 2 s, flown relative to the current position.
    Poly = Poly4D.Poly
    piece = Poly4D(2.0, Poly([0.0, 0.15, 0, 0, 0, 0, 0, 0]), Poly([0.0] * 8), Poly([0.0] * 8),
                   Poly([0.0] * 8))
    for k, scf in enumerate(scfs):
        mem = scf.cf.mem.get_mems(MemoryElement.TYPE_TRAJ)
        if not c.check(len(mem) == 1, f'cf{k + 1}: one trajectory memory'):
            continue
        mem[0].trajectory = [piece]
        mem[0].write_data_sync()
        scf.cf.high_level_commander.define_trajectory(1, 0, 1)
    for scf in scfs:
        scf.cf.high_level_commander.start_trajectory(1, 1.0, relative_position=True)
    time.sleep(3.0)
    for k in range(N):
        p = pose(k)
        c.check(abs(p[0] - (k + 0.3)) < 0.08 and abs(p[2] - 0.5) < 0.08,
                f'cf{k + 1} moved +0.3 m in x along the trajectory: {p}')

    # Full-state streaming at 50 Hz to 0.7 m, then notifySetpointsStop and land.
    end = time.time() + 2.0
    while time.time() < end:
        for k, scf in enumerate(scfs):
            scf.cf.commander.send_full_state_setpoint(
                (k + 0.3, 0.0, 0.7), (0, 0, 0), (0, 0, 0), (0, 0, 0, 1), 0, 0, 0)
        time.sleep(0.02)
    for k in range(N):
        p = pose(k)
        c.check(abs(p[2] - 0.7) < 0.08, f'cf{k + 1} holds 0.7 m under full-state setpoints: {p}')
    for scf in scfs:
        scf.cf.commander.send_notify_setpoint_stop()
        scf.cf.high_level_commander.land(0.0, 2.5)
    time.sleep(4.0)
    for k in range(N):
        p = pose(k)
        c.check(p[2] < 0.06 and abs(p[0] - (k + 0.3)) < 0.1, f'cf{k + 1} landed: {p}')
except Exception as e:
    c.check(False, f'exception: {e!r}')
    raise
finally:
    for scf in scfs:
        try:
            scf.close_link()
        except Exception:
            pass
    c.finish(server)
