"""Lab 10: two Crazyflies swap places, flown from Python with the stock cflib.

    bash tutorials/fly_cflib.sh tutorials/lab10-cflib/swap.scn my-lab10/swap.py

The drones' URIs come as arguments, cf1's first (fly_cflib.sh passes the ones `crazysim
serve` printed); without any, the server's default ports. Positions are in metres in the
world frame, durations in seconds: the high-level commander's units.

A cheat (cheats/README.md): every command sent at once, none waited for (they return at once).
"""
import sys
import time

import cflib.crtp
from cflib.crazyflie.log import LogConfig
from cflib.crazyflie.swarm import CachedCfFactory
from cflib.crazyflie.swarm import Swarm
from cflib.crazyflie.syncLogger import SyncLogger

URIS = sys.argv[1:] or ['udp://127.0.0.1:19850', 'udp://127.0.0.1:19851']
# The drones' log and param tables (TOCs), kept in ./cache between runs as cflib's examples
# do: the next connection only checks their CRC.
FACTORY = CachedCfFactory(rw_cache='./cache')


def position(scf):
    """The drone's position estimate (m), from one sample of a log block."""
    conf = LogConfig(name='position', period_in_ms=50)
    for axis in 'xyz':
        conf.add_variable('stateEstimate.' + axis, 'float')
    with SyncLogger(scf, conf) as logger:
        for _, data, _ in logger:
            return tuple(data['stateEstimate.' + axis] for axis in 'xyz')


def report(scf):
    """Step 1: what the drone says about itself, over its own link."""
    controller = scf.cf.param.get_value('stabilizer.controller')
    x, y, z = position(scf)
    name = 'cf%d' % (URIS.index(scf.cf.link_uri) + 1)
    print(f'{name}: controller {controller}, at ({x:.2f}, {y:.2f}, {z:.2f}) m', flush=True)


def use_mellinger(scf):
    """Step 2: the Mellinger controller (stabilizer.controller = 2), before flying."""
    scf.cf.param.set_value('stabilizer.controller', 2)


def takeoff(scf):
    scf.cf.high_level_commander.takeoff(1.0, 2.0)


def go_to(scf, x, y, z, duration):
    scf.cf.high_level_commander.go_to(x, y, z, 0.0, duration)


def land(scf):
    scf.cf.high_level_commander.land(0.0, 2.0)


def each(cf1, cf2):
    """Per-drone arguments for swarm.parallel_safe: cf1's, then cf2's."""
    return {URIS[0]: cf1, URIS[1]: cf2}


def main():
    cflib.crtp.init_drivers()
    with Swarm(URIS, factory=FACTORY) as swarm:
        swarm.sequential(report)  # in order: cf1, then cf2

        swarm.parallel_safe(use_mellinger)
        swarm.sequential(report)  # in order: cf1, then cf2

        # Step 3: both up to 1 m (2 s), and settled.
        swarm.parallel_safe(takeoff)

        # Step 4: swap without meeting. cf1 climbs out of cf2's way, both cross (cf1 half a
        # metre above cf2), then cf1 comes down to 1 m. Each leg waits its duration and a
        # little more: the commands return at once, the drones take their time.
        swarm.parallel_safe(go_to, each([0.0, 0.0, 1.5, 1.5], [1.0, 0.0, 1.0, 1.5]))
        swarm.parallel_safe(go_to, each([1.0, 0.0, 1.5, 3.0], [0.0, 0.0, 1.0, 3.0]))
        swarm.parallel_safe(go_to, each([1.0, 0.0, 1.0, 1.5], [0.0, 0.0, 1.0, 1.5]))
        swarm.sequential(report)  # in order: cf1, then cf2

        # Step 5: both down, and the motors off before the links close.
        swarm.parallel_safe(land)
        time.sleep(2.5)


if __name__ == '__main__':
    main()
