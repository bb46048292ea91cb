# SPDX-License-Identifier: GPL-3.0-or-later
"""Run the headless Blender tests with pytest, inside Blender:

    blender -b --factory-startup --python-exit-code 1 --python blender_tests/run_tests.py -- -q blender_tests

Puts the repository's addon/ folder on sys.path (the add-on runs from the source tree), runs
pytest.main on the arguments after ``--`` and exits with its status.
"""

import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "addon"))
sys.path.insert(0, HERE)

import pytest  # noqa: E402  (Debian's python3-pytest, seen by Blender's system Python)

args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else [HERE]
cache_dir = os.path.join(ROOT, "test-output", ".pytest_cache")
sys.exit(int(pytest.main(["-o", f"cache_dir={cache_dir}", *args])))
