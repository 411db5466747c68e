#!/usr/bin/env python3
"""Writes shadow-box.gltf: the hand-made shadow test scene (deterministic; run from anywhere).

A 30 x 30 m ground plane, a 2 m box on it, a 1 m box turned 30 degrees beside it, and a 12 m pillar outside the
camera's view whose sun shadow falls into it (the test that a caster the main view culls still casts). One camera,
no lights: assets/lights/shadow-box.json adds the sun and a spot light, both casting shadows. Units: metres, Y up.
"""
import math
import os

from gltf_shapes import box, material, mesh_buffers, plane, quat_look, write_gltf

HERE = os.path.dirname(os.path.abspath(__file__))


meshes = {'ground': plane(30.0), 'box2': box(2, 2, 2), 'box1': box(1, 1, 1), 'pillar': box(1, 12, 1)}
blob, views, accessors, gmeshes = mesh_buffers(meshes, {'ground': 0, 'box2': 1, 'box1': 2, 'pillar': 3})

materials = [
    material('ground', [0.7, 0.7, 0.68, 1], 0.9),
    material('orange', [0.9, 0.42, 0.12, 1], 0.6),
    material('blue', [0.15, 0.35, 0.85, 1], 0.5),
    material('white', [0.85, 0.85, 0.85, 1], 0.8),
]
half30 = math.radians(15)
eye, target = [0.0, 7.0, 12.0], [0.0, 0.5, 0.0]
nodes = [
    {'name': 'ground', 'mesh': 0},
    {'name': 'box', 'mesh': 1, 'translation': [0, 1, 0]},
    {'name': 'small-box', 'mesh': 2, 'translation': [-3, 0.5, 2], 'rotation': [0, math.sin(half30), 0, math.cos(half30)]},
    # Outside the camera's frustum (the main view culls it: tests/gl/test_shadows.cpp); the sun throws its shadow
    # 13.5 m toward -x (and 2 m toward +z), to x = 6.7, into the view.
    {'name': 'pillar-outside-view', 'mesh': 3, 'translation': [20, 6, -1]},
    {'name': 'camera', 'camera': 0, 'translation': eye, 'rotation': quat_look(eye, target)},
]
write_gltf(os.path.join(HERE, 'shadow-box.gltf'), 'breach assets/scenes/make_shadow_box.py', nodes, gmeshes,
           materials, (math.radians(50), 0.1, 200), blob, views, accessors)
print('wrote shadow-box.gltf:', len(blob), 'bytes of buffer')
