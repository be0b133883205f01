"""Runs a Python script in the paraview GUI (--script ... --exit) and checks the
marker file the script writes on success: paraview exits 0 even when the script
fails.

  RunGuiScript.py PARAVIEW SCRIPT MARKER
"""
import os
import subprocess
import sys

paraview, script, marker = sys.argv[1:4]
if os.path.exists(marker):
    os.remove(marker)
env = dict(os.environ, SHAFTRADIOSITY_GUI_MARKER=marker)
command = [paraview, "--dr", "--script=" + script, "--exit"]
print(" ".join(command))
try:
    rc = subprocess.call(command, env=env, timeout=240)
    # paraview has aborted creating its window ("bad X server connection") while other
    # Xvfb servers started and stopped on the same machine: one more try
    # when, and only when, it died by a signal before the script got through.
    if rc < 0 and not os.path.exists(marker):
        print("paraview died by signal %d; retrying once" % -rc, flush=True)
        rc = subprocess.call(command, env=env, timeout=240)
except subprocess.TimeoutExpired:
    print("FAIL: paraview did not exit")
    sys.exit(1)
if not os.path.exists(marker):
    print("FAIL: paraview exited %d without the script's marker %s" % (rc, marker))
    sys.exit(1)
print("ok: the script ran in the GUI (paraview exited %d)" % rc)
