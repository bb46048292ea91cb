#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Build dist/planar_sections-<version>.zip for Blender's "Install add-on from file".

The zip holds one folder, planar_sections/, with the add-on's Python files, its
blender_manifest.toml, the compiled module (_core*.so, built by `make build`) and LICENSE.

    /usr/bin/python3 scripts/make_addon_zip.py [--out dist]
"""

import argparse
import os
import re
import sys
import zipfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PACKAGE = os.path.join(ROOT, "addon", "planar_sections")


def version():
    with open(os.path.join(PACKAGE, "__init__.py"), encoding="utf-8") as handle:
        match = re.search(r'^__version__\s*=\s*"([^"]+)"', handle.read(), re.MULTILINE)
    with open(os.path.join(PACKAGE, "blender_manifest.toml"), encoding="utf-8") as handle:
        manifest = re.search(r'^version\s*=\s*"([^"]+)"', handle.read(), re.MULTILINE)
    if not match or not manifest or match.group(1) != manifest.group(1):
        sys.exit("make_addon_zip: __version__ in __init__.py and version in "
                 "blender_manifest.toml must exist and agree")
    return match.group(1)


def package_files():
    """(path on disk, path in the zip) for every file of the add-on."""
    files = []
    for folder, dirs, names in os.walk(PACKAGE):
        dirs[:] = sorted(d for d in dirs if d != "__pycache__")
        for name in sorted(names):
            if name.endswith(".py") or name == "blender_manifest.toml" or (
                    name.startswith("_core") and name.endswith(".so")):
                path = os.path.join(folder, name)
                files.append((path, os.path.join("planar_sections", os.path.relpath(path, PACKAGE))))
    files.append((os.path.join(ROOT, "LICENSE"), "planar_sections/LICENSE"))
    return files


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=os.path.join(ROOT, "dist"), help="output folder")
    args = parser.parse_args(argv)
    files = package_files()
    if not any(os.path.basename(path).startswith("_core") for path, _ in files):
        sys.exit("make_addon_zip: the compiled module addon/planar_sections/_core*.so is missing: "
                 "run 'make build' first")
    os.makedirs(args.out, exist_ok=True)
    target = os.path.join(args.out, f"planar_sections-{version()}.zip")
    with zipfile.ZipFile(target + ".tmp", "w", zipfile.ZIP_DEFLATED) as archive:
        for path, name in files:
            archive.write(path, name)
    os.replace(target + ".tmp", target)
    print(target)
    return 0


if __name__ == "__main__":
    sys.exit(main())
