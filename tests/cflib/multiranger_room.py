"""The stock cflib's Multiranger utility against `crazysim serve`: a drone with a flow deck
and a Multi-ranger in a room, flown by cflib's MotionCommander as Bitcraze's multi-ranger
examples fly (the decks detected through deck.bcFlow2 / deck.bcMultiranger, the ranges read
through cflib.utils.multiranger). The script flies forward until the front sensor sees the
wall within 0.5 m, stops and lands. The ranges it read must be the room's geometry (the
ceiling above, the side walls), and the server's own verdicts must pass: the drone kept
0.3 m of clearance from every wall and did not crash."""
import time

import cflib_harness as h

args = h.parse_args()
h.import_cflib(args.vendor)

import cflib.crtp  # noqa: E402
from cflib.crazyflie import Crazyflie  # noqa: E402
from cflib.crazyflie.syncCrazyflie import SyncCrazyflie  # noqa: E402
from cflib.positioning.motion_commander import MotionCommander  # noqa: E402
from cflib.utils.multiranger import Multiranger  # noqa: E402

# The room: x from -2 to 2 m, y from -1.5 to 1.5 m, the ceiling at 2.5 m; the drone starts
# 1.5 m from the front wall (x = 2 m), in the middle across.
SCENARIO = """scenario "a Multi-ranger in a room, for cflib"
duration 60 s
seed 4
world { room (4, 3, 2.5) m }
drone cf1 at (0.5, 0, 0) m {
  positioning flowdeck
  deck multiranger
}
expect walls: min clearance(cf1) >= 0.3 m
expect intact: not crashed(cf1)
"""

c = h.Checks()
cflib.crtp.init_drivers()
server = h.Server(args.crazysim, args.out, 'multiranger_room', SCENARIO)
scf = None
try:
    time.sleep(0.5)
    scf = SyncCrazyflie(server.uri(0), cf=Crazyflie(rw_cache=h.cache_dir(args.out)))
    scf.open_link()
    cf = scf.cf
    c.check(h.wait_for(lambda: cf.param.is_updated, 20), 'every param read on connect')
    c.check(int(cf.param.get_value('deck.bcMultiranger')) == 1, 'the Multi-ranger is detected')
    c.check(int(cf.param.get_value('deck.bcFlow2')) == 1, 'the flow deck is detected')
    c.check(int(cf.param.get_value('deck.bcZRanger2')) == 0, 'no Z-ranger')
    with Multiranger(scf) as mr:
        c.check(h.wait_for(lambda: mr.up is not None, 5), f'the up sensor reads: {mr.up}')
        with MotionCommander(scf, default_height=0.5) as mc:
            time.sleep(2.0)
            up, left, right = mr.up, mr.left, mr.right
            c.check(up is not None and abs(up - 2.0) < 0.1,
                    f'range.up at 0.5 m under a 2.5 m ceiling reads {up}')
            c.check(left is not None and abs(left - 1.5) < 0.1, f'range.left reads {left}')
            c.check(right is not None and abs(right - 1.5) < 0.1, f'range.right reads {right}')
            front0 = mr.front
            c.check(front0 is not None and abs(front0 - 1.5) < 0.15,
                    f'range.front 1.5 m from the wall reads {front0}')
            mc.start_forward(0.3)
            saw = h.wait_for(lambda: mr.front is not None and mr.front < 0.5, 10, 0.02)
            mc.stop()
            c.check(saw, f'the front sensor saw the wall within 0.5 m: {mr.front}')
            time.sleep(1.5)
            front1 = mr.front
            c.check(front1 is not None and 0.3 < front1 < 0.55,
                    f'stopped short of the wall: range.front {front1}')
            c.check(mr.back is not None and abs(mr.back + front1 - 4.0) < 0.15,
                    f'front + back is the room\'s length: {front1} + {mr.back}')
finally:
    if scf is not None:
        scf.close_link()
    time.sleep(0.3)
rc = server.stop()
out = server.output()
c.check(rc == 0, f'the server\'s verdicts pass (exit {rc})')
c.check('walls' in out and 'intact' in out, 'both expectations judged')
if c.failed:
    print('server output:\n' + out)
c.finish()
