# SPDX-License-Identifier: GPL-3.0-or-later
"""Without a loadable compiled module the add-on still registers and says why."""

import glob
import os
import shutil

import pytest

import helpers

CHECK_SCRIPT = '''
import sys, types, bpy
addons, expected = sys.argv[sys.argv.index("--") + 1:]
sys.path.insert(0, addons)
import planar_sections
planar_sections.register()
from planar_sections import native_module, panels
assert planar_sections.__file__.startswith(addons), planar_sections.__file__
assert not native_module.available()
assert expected in native_module.error, native_module.error
bpy.ops.mesh.primitive_cube_add()
for name in ("add_section", "regular_sections", "reslice"):
    assert not getattr(bpy.ops.planar_sections, name).poll(), name

class Layout:  # records what the panel draws
    def __init__(self, texts): self.texts = texts; self.alert = False
    def box(self): return self
    def column(self, **_): return self
    def label(self, text="", **_): self.texts.append(text)
    def operator(self, *_a, **_k): self.texts.append("operator")
    def prop(self, *_a, **_k): pass

texts = []
panels.PLANAR_SECTIONS_PT_main.draw(types.SimpleNamespace(layout=Layout(texts)), bpy.context)
shown = " ".join(texts)
assert "Compiled module not loaded" in shown and expected in shown, shown
assert "operator" not in texts
print("PANEL:", shown)
'''


def package_copy(tmp_out):
    """The add-on's Python files copied to tmp_out/addons/planar_sections, without _core."""
    target = tmp_out / "addons" / "planar_sections"
    source = os.path.join(helpers.ADDON_DIR, "planar_sections")
    shutil.copytree(source, target, ignore=shutil.ignore_patterns("_core*", "__pycache__"))
    return target


def check(tmp_out, expected):
    script = tmp_out / "check.py"
    script.write_text(CHECK_SCRIPT)
    result = helpers.run_blender_script(str(script), [str(tmp_out / "addons"), expected])
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    assert "Planar Sections: The compiled module" in result.stdout  # said in the console too
    return result


def test_module_for_another_python(tmp_out):
    """A module built for CPython 3.10 cannot load in Blender's 3.11: the message names 3.10."""
    built = glob.glob(os.path.join(helpers.ADDON_DIR, "planar_sections", "_core.cpython-311-*.so"))
    if not built:
        pytest.fail("the compiled module is not built: run 'make build'")
    target = package_copy(tmp_out)
    shutil.copy(built[0], target / os.path.basename(built[0]).replace("cpython-311", "cpython-310"))
    result = check(tmp_out, "built for CPython 3.10")
    assert "this Blender runs CPython 3.11" in result.stdout


def test_module_missing(tmp_out):
    package_copy(tmp_out)
    check(tmp_out, "needs CPython 3.11")


def test_module_broken(tmp_out):
    target = package_copy(tmp_out)
    (target / "_core.cpython-311-x86_64-linux-gnu.so").write_bytes(b"not a shared object")
    check(tmp_out, "could not be loaded")
