"""Ctrl-C: SIGINT to a process that renders raises KeyboardInterrupt there within a second."""
import signal
import subprocess
import sys
import textwrap
import time

CHILD = textwrap.dedent("""
    import sys, time
    import radiant
    scene = radiant.load_file(sys.argv[1], res=128, spp=1000000)
    print("rendering", flush=True)
    try:
        radiant.render(scene, progress=lambda f: None)
    except KeyboardInterrupt:
        print("interrupted", time.time(), flush=True)
        sys.exit(0)
    print("finished", flush=True)
    sys.exit(2)
""")


def test_sigint_raises_keyboard_interrupt(cornell):
    child = subprocess.Popen([sys.executable, "-c", CHILD, cornell], stdout=subprocess.PIPE,
                             text=True)
    try:
        assert child.stdout.readline().strip() == "rendering"
        time.sleep(1.0)
        sent = time.time()
        child.send_signal(signal.SIGINT)
        line = child.stdout.readline().split()
        assert child.wait(timeout=10) == 0
    finally:
        child.kill()
    assert line[0] == "interrupted"
    assert float(line[1]) - sent < 1.0
