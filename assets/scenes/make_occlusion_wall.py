#!/usr/bin/env python3
"""Writes occlusion-wall.gltf: the occlusion-culling test scene (deterministic; run from anywhere).

A 200 x 200 m ground, a 60 m wide, 12 m tall wall 10 m in front of the camera, 8 boxes between the camera and the
wall, and behind the wall a field of 24 x 16 = 384 boxes (1 m, 2 m apart, 20 to 50 m from the camera), many of
them inside the camera's frustum but every one hidden by the wall. The camera stands 1.7 m above the ground
looking along -Z (yfov 60 degrees): the wall fills the view from 9.7 degrees below the horizon to the top of the
frame at any aspect up to 3:1, and a field box spans at most 4.9 to 1.1 degrees below it. So --cull occlusion
draws the ground, the wall and the 8 front boxes (10 objects) and finds every field box in the frustum hidden,
with the same image as --cull frustum (tests/gl/test_occlusion.cpp). Nodes: ground, wall, front-0..7, then
field-<row>-<column>. Units: metres, Y up; no lights (the default sun).
"""
import math
import os

from gltf_shapes import box, material, mesh_buffers, plane, quat_look, write_gltf

HERE = os.path.dirname(os.path.abspath(__file__))

meshes = {'ground': plane(200.0), 'wall': box(60, 12, 0.4), 'front': box(0.6, 0.6, 0.6), 'field': box(1, 1, 1)}
blob, views, accessors, gmeshes = mesh_buffers(meshes, {'ground': 0, 'wall': 1, 'front': 2, 'field': 3})

materials = [
    material('ground', [0.55, 0.6, 0.5, 1], 0.9),
    material('wall', [0.75, 0.7, 0.62, 1], 0.8),
    material('front', [0.9, 0.42, 0.12, 1], 0.6),
    material('field', [0.15, 0.35, 0.85, 1], 0.5),
]
eye, target = [0.0, 1.7, 0.0], [0.0, 1.7, -10.0]
nodes = [{'name': 'ground', 'mesh': 0}, {'name': 'wall', 'mesh': 1, 'translation': [0, 6, -10]}]
for i in range(8):
    nodes.append({'name': 'front-%d' % i, 'mesh': 2, 'translation': [round(-3.15 + 0.9 * i, 6), 0.3, -5]})
for row in range(16):
    for col in range(24):
        nodes.append({'name': 'field-%d-%d' % (row, col), 'mesh': 3, 'translation': [-23 + 2 * col, 0.5, -20 - 2 * row]})
objects = len(nodes)
nodes.append({'name': 'camera', 'camera': 0, 'translation': eye, 'rotation': quat_look(eye, target)})
write_gltf(os.path.join(HERE, 'occlusion-wall.gltf'), 'breach assets/scenes/make_occlusion_wall.py', nodes, gmeshes,
           materials, (math.radians(60), 0.1, 500), blob, views, accessors)
print('wrote occlusion-wall.gltf:', objects, 'objects,', len(blob), 'bytes of buffer')
