"""Apps in the loop, seen by the stock cflib over `crazysim serve`: an app-channel echo
answers cf.appchannel.send_packet with the sum of three floats (examples/apps/
appchannel_echo on cf1), and an app's DEBUG_PRINT reaches cflib's console,
cf.console.receivedChar, with the module's prefix (examples/apps/hello_world on cf2)."""
import os
import struct
import threading

import cflib_harness as h

args = h.parse_args()
h.import_cflib(args.vendor)

import cflib.crtp  # noqa: E402
from cflib.crazyflie import Crazyflie  # noqa: E402
from cflib.crazyflie.syncCrazyflie import SyncCrazyflie  # noqa: E402

APPS = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..', 'examples', 'apps'))
SCENARIO = f"""scenario "an app-channel echo for cflib"
duration 120 s
seed 1
drone cf1 at (0, 0, 0) m {{
  app "{APPS}/appchannel_echo"
}}
drone cf2 at (1, 0, 0) m {{
  app "{APPS}/hello_world"
}}
expect intact: not crashed([cf1, cf2])
"""

c = h.Checks()
cflib.crtp.init_drivers()
os.environ['CRAZYSIM_CACHE_DIR'] = os.path.join(args.out, 'app_cache')
server = h.Server(args.crazysim, args.out, 'app_console_and_channel', SCENARIO)
scf = None
scf2 = None
console = []
answers = []
got = threading.Event()

try:
    # The server builds the app (the C compiler) before it binds its sockets.
    c.check(h.wait_for(lambda: 'udp://' in server.output() or server.proc.poll() is not None,
                       30), 'serve is listening')
    cf = Crazyflie(rw_cache=h.cache_dir(args.out))

    def on_packet(data):
        answers.append(bytes(data))
        got.set()
    cf.appchannel.packet_received.add_callback(on_packet)
    scf = SyncCrazyflie(server.uri(0), cf=cf)
    scf.open_link()
    c.check(h.wait_for(lambda: cf.param.is_updated, 10), 'every param read on connect')
    c.check(cf.param.get_value('stabilizer.controller') == '1', 'the app leaves the PID')

    for x, y, z in [(1.0, 2.0, 3.0), (0.5, -4.0, 10.25), (100.0, 0.0, -0.5)]:
        got.clear()
        answers.clear()
        cf.appchannel.send_packet(struct.pack('<fff', x, y, z))
        if not c.check(got.wait(5), f'an answer to ({x}, {y}, {z})'):
            continue
        (total,) = struct.unpack('<f', answers[0][:4])
        c.check(len(answers[0]) == 4 and total == x + y + z,
                f'the echo of ({x}, {y}, {z}) is {x + y + z}: got {answers[0]!r}')
    c.check(cf.param.get_value('stabilizer.controller') == '1', 'still the PID')

    # cf2's app greets every 2 s of simulated time: two greetings within 5 s.
    cf2 = Crazyflie(rw_cache=h.cache_dir(args.out))
    cf2.console.receivedChar.add_callback(console.append)
    scf2 = SyncCrazyflie(server.uri(1), cf=cf2)
    scf2.open_link()
    c.check(h.wait_for(lambda: ''.join(console).count('HELLOWORLD: Hello World! (') >= 2, 6),
            f"the app's DEBUG_PRINT on cflib's console, prefixed: {''.join(console)!r}")
finally:
    for link in (scf, scf2):
        if link is not None:
            link.close_link()
    c.finish(server)
