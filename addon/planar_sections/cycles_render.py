# SPDX-License-Identifier: GPL-3.0-or-later
"""Render settings that work headless on Debian's Blender: Cycles on the CPU (Workbench and
EEVEE need a display), no denoiser (the build has no OpenImageDenoise), PNG output."""


def use_cycles_cpu(scene, size, samples):
    """Cycles on the CPU at ``size`` = (width, height) pixels, 100 %, ``samples`` per pixel."""
    scene.render.engine = 'CYCLES'
    scene.cycles.device = 'CPU'
    scene.cycles.samples = int(samples)
    scene.cycles.use_denoising = False
    scene.render.resolution_x, scene.render.resolution_y = (int(v) for v in size)
    scene.render.resolution_percentage = 100
    scene.render.image_settings.file_format = 'PNG'
