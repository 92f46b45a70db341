"""`crazysim serve` under abuse, soaked: for CRAZYSIM_SOAK_S seconds (default 75; an hour by
hand: CRAZYSIM_SOAK_S=3600) stock cflib clients connect and disconnect (some mid-TOC,
without a cache), create, start, stop and delete log blocks, write params with values of
the wrong size and to ids that do not exist, and a raw socket sends random datagrams
(some empty or longer than a CRTP packet), while the server's resident memory is sampled
every second. Then:
- its RSS after the warm-up (the first third, at least 20 s) grew by at most 5 %, and its
  least-squares slope there is at most 1 kB/s;
- every datagram sent to the flooded drone is counted by the server, as received or
  malformed, or was dropped by the kernel (its socket's drop count), and the malformed
  ones are exactly the empty and over-long ones sent (when the kernel dropped none);
- the abused drones and the one left alone still answer a stock cflib client and fly its
  takeoff and land (the high-level commander, as cflib's flight examples do).
The curve and counts are printed (docs/clients.md keeps a measured run)."""
import os
import random
import socket
import struct
import threading
import time

import cflib_harness as h

args = h.parse_args()
h.import_cflib(args.vendor)

import cflib.crtp  # noqa: E402
from cflib.crazyflie import Crazyflie  # noqa: E402
from cflib.crazyflie.log import LogConfig  # noqa: E402
from cflib.crazyflie.syncCrazyflie import SyncCrazyflie  # noqa: E402

SOAK_S = float(os.environ.get('CRAZYSIM_SOAK_S', '75'))
WARMUP_S = max(20.0, SOAK_S / 3)
MAX_SLOPE_KB_S = 1.0

# cf1: clients connecting and disconnecting; cf2: log blocks; cf3: bad param writes (a raw
# socket: replies go to a drone's latest sender, so it has a drone of its own); cf4: random
# datagrams; cf5: left alone. 2 m apart: a drone the garbage sends flying hits no other.
SCENARIO = f"""scenario "serve soaked by hostile and impatient clients"
duration {int(SOAK_S + 600)} s
seed 1
fleet cf = line(count: 5, spacing: 2 m)
expect intact: not crashed(cf)
"""

c = h.Checks()
cflib.crtp.init_drivers()
server = h.Server(args.crazysim, args.out, 'serve_soak', SCENARIO)
stop = threading.Event()
stats = {'connects': 0, 'mid_toc_closes': 0, 'connect_failures': 0, 'log_cycles': 0,
         'log_errors': 0, 'bad_param_writes': 0, 'datagrams': 0, 'malformed_sent': 0}
lock = threading.Lock()


def count(key, n=1):
    with lock:
        stats[key] += n


def rss_kb(pid):
    with open(f'/proc/{pid}/status') as f:
        for line in f:
            if line.startswith('VmRSS:'):
                return int(line.split()[1])
    return 0


def udp_drops(port):
    """The kernel's drop count of the UDP socket bound to `port` (/proc/net/udp)."""
    with open('/proc/net/udp') as f:
        next(f)
        for line in f:
            fields = line.split()
            if int(fields[1].split(':')[1], 16) == port:
                return int(fields[-1])
    return 0


def connector():
    """cf1: full connects (cached TOC) and connects closed mid-TOC (no cache)."""
    rng = random.Random(1)
    cache = h.cache_dir(args.out)
    while not stop.is_set():
        if rng.random() < 0.5:
            cf = Crazyflie(rw_cache=None)
            cf.open_link(server.uri(0))
            time.sleep(rng.uniform(0.02, 0.4))  # the TOC is still coming in
            cf.close_link()
            count('mid_toc_closes')
        else:
            try:
                with SyncCrazyflie(server.uri(0), cf=Crazyflie(rw_cache=cache)) as scf:
                    count('connects')
                    time.sleep(rng.uniform(0.0, 0.3))
            except Exception:
                count('connect_failures')
        time.sleep(0.05)


def logger():
    """cf2: one client, log blocks created, started, stopped and deleted again and again:
    a pool of six configurations (cflib gives each LogConfig an id of its own, so a session
    cannot make new ones forever), 1 to 4 of them each round."""
    rng = random.Random(2)
    names = ['stateEstimate.x', 'stateEstimate.z', 'pm.vbat', 'motor.m1', 'acc.z', 'gyro.x',
             'radio.rssi', 'stabilizer.roll']
    with SyncCrazyflie(server.uri(1), cf=Crazyflie(rw_cache=h.cache_dir(args.out))) as scf:
        cf = scf.cf
        pool = []
        for b in range(6):
            lg = LogConfig(name=f'soak{b}', period_in_ms=rng.choice([10, 20, 50, 100]))
            for n in rng.sample(names, rng.randint(1, 5)):
                lg.add_variable(n)
            lg.error_cb.add_callback(lambda conf, msg: count('log_errors'))
            cf.log.add_config(lg)
            pool.append(lg)
        while not stop.is_set():
            confs = rng.sample(pool, rng.randint(1, 4))
            for lg in confs:
                lg.start()  # creates the block on the drone again after a delete
            time.sleep(rng.uniform(0.05, 0.3))
            for lg in confs:
                lg.stop()
            # Data already on its way is for the old block; cflib would unpack it with the
            # layout of a new block that reuses the id (its own race, as with a real drone).
            time.sleep(0.15)
            for lg in confs:
                lg.delete()
            # cflib counts a block until the drone acknowledged its deletion.
            h.wait_for(lambda: not any(lg.added or lg.pending for lg in confs), 3)
            count('log_cycles')


def bad_params():
    """cf3, from a raw socket: param writes of the wrong size, to ids past the TOC, set by
    name with a wrong type, reads of ids that do not exist (port 2, channels 1-3)."""
    rng = random.Random(3)
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    port = server.port + 2
    while not stop.is_set():
        kind = rng.randrange(4)
        pid = rng.choice([0, 5, 9, rng.randrange(0, 2000), 0xFFFF])
        if kind == 0:  # write: a value of the wrong size (0..8 bytes)
            payload = struct.pack('<H', pid) + bytes(rng.randrange(256)
                                                     for _ in range(rng.choice([0, 1, 3, 7, 8])))
            pkt = bytes([0x2C | 2]) + payload
        elif kind == 1:  # set by name, a type byte that is not the param's
            pkt = bytes([0x2C | 3, 0]) + b'stabilizer\0estimator\0' + bytes([rng.randrange(256)]) \
                + struct.pack('<f', rng.uniform(-1e6, 1e6))
        elif kind == 2:  # read an id that may not exist
            pkt = bytes([0x2C | 1]) + struct.pack('<H', pid)
        else:  # misc commands on any id
            pkt = bytes([0x2C | 3, rng.randrange(8)]) + struct.pack('<H', pid)
        s.sendto(pkt[:31], ('127.0.0.1', port))
        count('bad_param_writes')
        time.sleep(0.005)
    s.close()


def flood():
    """cf4: random datagrams of 0..40 bytes (0 and 32..40 are not CRTP packets), and a
    few of 1200 bytes; paced at about 2000 a second."""
    rng = random.Random(4)
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    port = server.port + 3
    while not stop.is_set():
        for _ in range(20):
            n = 1200 if rng.random() < 0.01 else rng.randrange(0, 41)
            s.sendto(bytes(rng.randrange(256) for _ in range(n)), ('127.0.0.1', port))
            count('datagrams')
            if n == 0 or n > 31:
                count('malformed_sent')
        time.sleep(0.01)
    s.close()


def answers(k):
    """Drone k answers a stock cflib client: it connects and streams a log block."""
    with SyncCrazyflie(server.uri(k), cf=Crazyflie(rw_cache=h.cache_dir(args.out))) as scf:
        got = []
        lg = LogConfig('Alive', 50)
        lg.add_variable('pm.vbat')
        lg.data_received_cb.add_callback(lambda ts, d, conf: got.append(d))
        scf.cf.log.add_config(lg)
        lg.start()
        c.check(h.wait_for(lambda: len(got) >= 3, 5), f'cf{k + 1} answers after the soak')
        lg.stop()


def echo(port, n):
    """Link echo requests (port 15, channel 0) from a raw socket; how many came back."""
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.settimeout(2.0)
    back = 0
    for i in range(n):
        s.sendto(bytes([0xFC, i]), ('127.0.0.1', port))
        try:
            while True:
                d = s.recv(64)
                if d[:2] == bytes([0xFC, i]):
                    back += 1
                    break
        except socket.timeout:
            pass
    s.close()
    return back


def fly(k):
    """A stock cflib session on drone k: connect, a pose log block, takeoff to 0.5 m, land.
    cflib's close_link sends a zero RPYT setpoint, which holds the commander at the CRTP
    priority (as on a real Crazyflie): a script that flies with the high-level commander
    after an earlier session first sends notify_setpoint_stop, as cflib's examples do."""
    with SyncCrazyflie(server.uri(k), cf=Crazyflie(rw_cache=h.cache_dir(args.out))) as scf:
        cf = scf.cf
        cf.commander.send_notify_setpoint_stop()
        got = []
        lg = LogConfig('Pose', 50)
        for n in ['stateEstimate.z', 'motor.m1']:
            lg.add_variable(n)
        lg.data_received_cb.add_callback(lambda ts, d, conf: got.append(d))
        cf.log.add_config(lg)
        lg.start()
        c.check(h.wait_for(lambda: len(got) >= 3, 5), f'cf{k + 1} streams a log block')
        cf.param.set_value('commander.enHighLevel', 1)
        cf.high_level_commander.takeoff(0.5, 1.5)
        time.sleep(2.5)
        c.check(got and abs(got[-1]['stateEstimate.z'] - 0.5) < 0.08 and got[-1]['motor.m1'] > 0,
                f'cf{k + 1} took off to 0.5 m after the soak: {got[-1] if got else None}')
        cf.high_level_commander.land(0.0, 1.5)
        time.sleep(2.5)
        c.check(got and got[-1]['stateEstimate.z'] < 0.06,
                f'cf{k + 1} landed: {got[-1] if got else None}')
        lg.stop()


try:
    pid = server.proc.pid
    workers = [threading.Thread(target=f, daemon=True)
               for f in (connector, logger, bad_params, flood)]
    for w in workers:
        w.start()
    start = time.time()
    curve = []  # (s, RSS kB)
    while time.time() - start < SOAK_S:
        time.sleep(1.0)
        curve.append((time.time() - start, rss_kb(pid)))
        c.check(server.proc.poll() is None, 'the server is running') or stop.set()
        if stop.is_set():
            break
    stop.set()
    for w in workers:
        w.join(timeout=10)
    drops = udp_drops(server.port + 3)

    after = [r for t, r in curve if t >= WARMUP_S]
    base = after[0] if after else 0
    peak = max(after) if after else 0
    end = after[-1] if after else 0
    span = curve[-1][0] - WARMUP_S if after else 0
    # Least-squares slope of RSS after the warm-up, kB/s.
    pts = [(t, r) for t, r in curve if t >= WARMUP_S]
    slope = 0.0
    if len(pts) >= 2:
        mt = sum(t for t, _ in pts) / len(pts)
        mr = sum(r for _, r in pts) / len(pts)
        den = sum((t - mt) ** 2 for t, _ in pts)
        slope = sum((t - mt) * (r - mr) for t, r in pts) / den if den else 0.0
    print('RSS curve (s, MB): ' + ', '.join(f'{t:.0f} {r / 1024:.2f}' for t, r in curve[::5]),
          flush=True)
    print(f'after the warm-up ({WARMUP_S:.0f} s): {base / 1024:.2f} MB, peak {peak / 1024:.2f} MB, '
          f'end {end / 1024:.2f} MB, slope {slope:.2f} kB/s over {span:.0f} s', flush=True)
    print(f'abuse: {stats}; kernel drops on cf4\'s socket {drops}', flush=True)
    c.check(base > 0 and peak <= base * 1.05,
            f'RSS flat after the warm-up: {base} kB -> peak {peak} kB (at most +5 %)')
    # A short run cannot show 5 % of an hour; the slope can (the telemetry serve kept
    # before grew 20 kB/s with five drones, 3 kB/s with one).
    c.check(slope <= MAX_SLOPE_KB_S,
            f'RSS slope after the warm-up {slope:.2f} kB/s (at most {MAX_SLOPE_KB_S} kB/s)')
    c.check(stats['connects'] + stats['mid_toc_closes'] >= 20 and stats['log_cycles'] >= 20
            and stats['datagrams'] >= 1000, f'the abuse ran: {stats}')

    # The untouched drone and the two whose clients misbehaved but sent no commands fly
    # after it all; the two that took garbage (random commands, params) still answer.
    for k in (4, 0, 1):
        fly(k)
    answers(2)
    echoes = echo(server.port + 3, 20)
    c.check(echoes == 20, f'cf4 echoes 20 link echo requests after the flood: {echoes}')
    count('datagrams', 20)
    sent = stats['datagrams']
    rc = server.stop()
    out = server.output()
    line = next((x for x in out.splitlines() if x.strip().startswith('cf4:')), '')
    print('server: ' + line.strip(), flush=True)
    try:
        malformed = int(line.split(':')[1].split('malformed')[0])
        received = int(line.split('malformed,')[1].split('datagrams in')[0])
    except (IndexError, ValueError):
        malformed = received = -1
    c.check(received + malformed + drops == sent,
            f'every datagram to cf4 counted: {received} in + {malformed} malformed + {drops} '
            f'dropped by the kernel = {sent} sent')
    if drops == 0:
        c.check(malformed == stats['malformed_sent'],
                f'malformed counted {malformed} = sent {stats["malformed_sent"]}')
    c.check(rc in (0, 1), f'server exit {rc}')
except Exception as e:
    c.check(False, f'exception: {e!r}')
    raise
finally:
    stop.set()
    c.finish(server)
