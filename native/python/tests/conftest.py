# SPDX-License-Identifier: GPL-3.0-or-later
"""pytest of the compiled module outside Blender: imports addon/planar_sections/_core*.so directly."""
import pathlib
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[3]
sys.path.insert(0, str(ROOT / "addon" / "planar_sections"))


@pytest.fixture(scope="session")
def core():
    import _core  # noqa: PLC0415  (the built module, not the bpy package)
    return _core


@pytest.fixture(scope="session")
def camel_path():
    path = ROOT / "data" / "meshes" / "camel.off"
    if not path.exists():
        pytest.skip("run scripts/fetch-meshes.sh")
    return str(path)
