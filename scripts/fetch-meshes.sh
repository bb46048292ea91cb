#!/usr/bin/env bash
# Fetches CGAL's sample meshes (Debian package libcgal-demo, data/meshes/*.off) into data/meshes/.
# Used by tests and benchmarks; the meshes are not committed. Idempotent.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
dest="$here/data/meshes"
if [ -f "$dest/.complete" ]; then exit 0; fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
apt-get download libcgal-demo >/dev/null 2>&1 || { apt-get update -q >/dev/null 2>&1 || sudo apt-get update -q; apt-get download libcgal-demo; }
dpkg -x libcgal-demo_*.deb pkg
tar -xzf pkg/usr/share/doc/libcgal-dev/data.tar.gz
mkdir -p "$dest"
cp data/meshes/*.off "$dest/"
cp pkg/usr/share/doc/libcgal-demo/copyright "$dest/COPYRIGHT.libcgal-demo" 2>/dev/null || true
touch "$dest/.complete"
echo "fetch-meshes: $(ls "$dest"/*.off | wc -l) meshes in $dest"
