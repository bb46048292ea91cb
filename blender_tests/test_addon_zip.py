# SPDX-License-Identifier: GPL-3.0-or-later
"""scripts/make_addon_zip.py builds a zip that Blender installs and enables."""

import os
import zipfile

import helpers

INSTALL_SCRIPT = '''
import sys, bpy, addon_utils
zip_path, scripts = sys.argv[sys.argv.index("--") + 1:]
bpy.ops.preferences.addon_install(filepath=zip_path)
module = addon_utils.enable("planar_sections", default_set=True, handle_error=None)
assert module is not None, "enable failed"
assert module.__file__.startswith(scripts), module.__file__
from planar_sections import native_module
assert native_module.available(), native_module.error
bpy.ops.mesh.primitive_uv_sphere_add()
assert bpy.ops.planar_sections.regular_sections(style="XYZ", count=2) == {"FINISHED"}
made = [o for o in bpy.data.objects if o.planar_section.is_section]
assert len(made) == 6, len(made)
print("INSTALLED-AND-SLICED", len(made))
'''


def test_zip_installs_and_enables(tmp_out):
    result = helpers.run(["/usr/bin/python3", os.path.join(helpers.ROOT, "scripts", "make_addon_zip.py"),
                          "--out", str(tmp_out / "dist")])
    assert result.returncode == 0, result.stderr
    zip_path = result.stdout.strip()
    assert zip_path == str(tmp_out / "dist" / "planar_sections-0.1.0.zip")
    with zipfile.ZipFile(zip_path) as archive:
        names = set(archive.namelist())
    for name in ("__init__.py", "blender_manifest.toml", "LICENSE", "operators.py", "cli.py"):
        assert f"planar_sections/{name}" in names
    assert any(n.startswith("planar_sections/_core.cpython-311") and n.endswith(".so") for n in names)
    assert all(n.startswith("planar_sections/") and "__pycache__" not in n for n in names)

    scripts = tmp_out / "user_scripts"
    script = tmp_out / "install.py"
    script.write_text(INSTALL_SCRIPT)
    installed = helpers.run_blender_script(str(script), [zip_path, str(scripts)],
                                           env={"BLENDER_USER_SCRIPTS": str(scripts)})
    assert installed.returncode == 0, installed.stdout[-3000:] + installed.stderr[-3000:]
    assert "INSTALLED-AND-SLICED 6" in installed.stdout
    assert (scripts / "addons" / "planar_sections" / "__init__.py").is_file()
