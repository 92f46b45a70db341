"""Shared harness for the tests that run the stock cflib against `crazysim serve`.

Run by CTest (tests/CMakeLists.txt) as
  python3 TEST.py --crazysim BIN --vendor DIR --out DIR
Exit 0 pass, 1 fail, 77 skip (no vendored cflib or a Python module it needs is missing).
Loopback only; every wait is bounded.
"""
import argparse
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time

SKIP = 77


def parse_args():
    ap = argparse.ArgumentParser()
    ap.add_argument('--crazysim', required=True)
    ap.add_argument('--vendor', required=True)
    ap.add_argument('--out', required=True)
    return ap.parse_args()


def import_cflib(vendor):
    """Puts the vendored cflib on the path; exits 77 when it or its imports are missing."""
    if not os.path.isdir(os.path.join(vendor, 'cflib', 'cflib')):
        print(f'skip: no vendored cflib under {vendor}')
        sys.exit(SKIP)
    sys.path.insert(0, os.path.join(vendor, 'cflib-shim'))
    sys.path.insert(0, os.path.join(vendor, 'cflib'))
    try:
        import cflib.crtp  # noqa: F401
        from cflib.crazyflie import Crazyflie  # noqa: F401
    except ImportError as e:
        print(f'skip: cflib cannot be imported ({e}); .ci/setup installs its modules')
        sys.exit(SKIP)


class Server:
    """`crazysim serve` on a scenario written to the output directory, on free ports it
    takes itself (`--base-port 0`); ready once it says so. Stopped by SIGINT."""

    READY = 'crazysim serve: ready (base port '

    def __init__(self, crazysim, out_dir, name, scenario, speed=1.0, ready_timeout_s=120):
        os.makedirs(out_dir, exist_ok=True)
        self.scn = os.path.join(out_dir, name + '.scn')
        with open(self.scn, 'w') as f:
            f.write(scenario)
        self.log_path = os.path.join(out_dir, name + '.server.txt')
        self.log = open(self.log_path, 'w')
        self.proc = subprocess.Popen(
            [crazysim, 'serve', self.scn, '--base-port', '0', '--speed', str(speed)],
            stdout=self.log, stderr=subprocess.STDOUT)
        self.port = 0
        # The ready line comes after the sockets are bound and the first tick is flown; it
        # names the base port. Bounded by the set-up (an app build, the firmware), not a guess.
        end = time.time() + ready_timeout_s
        while time.time() < end and self.proc.poll() is None:
            text = self.output()
            at = text.find(self.READY)
            if at >= 0 and ')' in text[at:]:
                self.port = int(text[at + len(self.READY):text.index(')', at)])
                break
            time.sleep(0.05)
        if not self.port:
            print('FAIL: the server did not get ready:\n' + self.output(), flush=True)
            self.stop()
            sys.exit(1)

    def uri(self, k):
        return f'udp://127.0.0.1:{self.port + k}'

    def stop(self):
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
            try:
                self.proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self.log.close()
        return self.proc.returncode

    def output(self):
        with open(self.log_path) as f:
            return f.read()


class Checks:
    """Collects failed checks; prints each with its value."""

    def __init__(self):
        self.failed = []
        self.passed = 0

    def check(self, ok, what):
        if ok:
            self.passed += 1
        else:
            self.failed.append(what)
            print('FAIL: ' + what, flush=True)
        return ok

    def finish(self, server=None):
        rc = server.stop() if server else 0
        if server and rc not in (0, 1):
            self.failed.append(f'server exit {rc}')
        print(f'{self.passed} checks passed, {len(self.failed)} failed', flush=True)
        if self.failed and server:
            print('server output:\n' + server.output())
        sys.exit(1 if self.failed else 0)


def wait_for(pred, timeout_s, step_s=0.05):
    end = time.time() + timeout_s
    while time.time() < end:
        if pred():
            return True
        time.sleep(step_s)
    return pred()


def call(fn, *a, timeout_s=5):
    """Runs a cflib call that answers through a callback (passed last); returns the
    callback's arguments, or None when it did not answer within timeout_s."""
    done = threading.Event()
    out = []

    def cb(*r):
        out.extend(r)
        done.set()
    fn(*a, cb)
    done.wait(timeout_s)
    return out if done.is_set() else None


def cache_dir(out_dir):
    d = os.path.join(out_dir, 'toc_cache')
    os.makedirs(d, exist_ok=True)
    return d


def temp_dir():
    return tempfile.mkdtemp(prefix='crazysim_cflib_')
