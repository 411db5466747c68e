#!/usr/bin/env python3
"""Writes shadow-box.gltf: the hand-made shadow test scene (deterministic; run from anywhere).

A 30 x 30 m ground plane, a 2 m box on it, a 1 m box turned 30 degrees beside it, and a 12 m pillar outside the
camera's view whose sun shadow falls into it (the test that a caster the main view culls still casts). One camera,
no lights: assets/lights/shadow-box.json adds the sun and a spot light, both casting shadows. Units: metres, Y up.
"""
import base64
import json
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def box(sx, sy, sz):
    """A box centred on the origin: 24 vertices (flat normals), 36 indices, counter-clockwise outside."""
    pos, nrm, idx = [], [], []
    faces = [((1, 0, 0), (0, 0, -1), (0, 1, 0)), ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
             ((0, 1, 0), (1, 0, 0), (0, 0, -1)), ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
             ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (-1, 0, 0), (0, 1, 0))]
    h = (sx / 2, sy / 2, sz / 2)
    for n, u, v in faces:
        base = len(pos)
        for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            p = [(n[k] + a * u[k] + b * v[k]) * h[k] for k in range(3)]
            pos.append(p)
            nrm.append(list(n))
        idx += [base, base + 1, base + 2, base, base + 2, base + 3]
    return pos, nrm, idx


def plane(size):
    s = size / 2
    pos = [[-s, 0, s], [s, 0, s], [s, 0, -s], [-s, 0, -s]]
    return pos, [[0, 1, 0]] * 4, [0, 1, 2, 0, 2, 3]


def quat_look(eye, target):
    """Rotation (x, y, z, w) that turns -Z toward target - eye with +Y up (a glTF camera's orientation)."""
    f = [t - e for t, e in zip(target, eye)]
    n = math.sqrt(sum(c * c for c in f))
    f = [c / n for c in f]
    r = [-f[2], 0.0, f[0]]  # cross(f, up)
    rn = math.sqrt(sum(c * c for c in r))
    r = [c / rn for c in r]
    u = [r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]]
    m = [[r[0], u[0], -f[0]], [r[1], u[1], -f[1]], [r[2], u[2], -f[2]]]  # columns: x, y, z axes
    tr = m[0][0] + m[1][1] + m[2][2]
    w = math.sqrt(max(0.0, 1 + tr)) / 2
    x = (m[2][1] - m[1][2]) / (4 * w)
    y = (m[0][2] - m[2][0]) / (4 * w)
    z = (m[1][0] - m[0][1]) / (4 * w)
    return [round(c, 9) for c in (x, y, z, w)]


meshes = {'ground': plane(30.0), 'box2': box(2, 2, 2), 'box1': box(1, 1, 1), 'pillar': box(1, 12, 1)}
blob = bytearray()
views, accessors, gmeshes, names = [], [], [], list(meshes)
for name in names:
    pos, nrm, idx = meshes[name]
    acc = {}
    for kind, data, fmt in (('POSITION', pos, 'f'), ('NORMAL', nrm, 'f')):
        off = len(blob)
        for v in data:
            blob += struct.pack('<3f', *v)
        views.append({'buffer': 0, 'byteOffset': off, 'byteLength': len(blob) - off, 'target': 34962})
        a = {'bufferView': len(views) - 1, 'componentType': 5126, 'count': len(data), 'type': 'VEC3'}
        if kind == 'POSITION':
            a['min'] = [min(v[k] for v in data) for k in range(3)]
            a['max'] = [max(v[k] for v in data) for k in range(3)]
        accessors.append(a)
        acc[kind] = len(accessors) - 1
    off = len(blob)
    for i in idx:
        blob += struct.pack('<I', i)
    views.append({'buffer': 0, 'byteOffset': off, 'byteLength': len(blob) - off, 'target': 34963})
    accessors.append({'bufferView': len(views) - 1, 'componentType': 5125, 'count': len(idx), 'type': 'SCALAR'})
    gmeshes.append({'name': name, 'primitives': [{'attributes': acc, 'indices': len(accessors) - 1,
                                                  'material': {'ground': 0, 'box2': 1, 'box1': 2, 'pillar': 3}[name]}]})

materials = [
    {'name': 'ground', 'pbrMetallicRoughness': {'baseColorFactor': [0.7, 0.7, 0.68, 1], 'metallicFactor': 0,
                                                'roughnessFactor': 0.9}},
    {'name': 'orange', 'pbrMetallicRoughness': {'baseColorFactor': [0.9, 0.42, 0.12, 1], 'metallicFactor': 0,
                                                'roughnessFactor': 0.6}},
    {'name': 'blue', 'pbrMetallicRoughness': {'baseColorFactor': [0.15, 0.35, 0.85, 1], 'metallicFactor': 0,
                                              'roughnessFactor': 0.5}},
    {'name': 'white', 'pbrMetallicRoughness': {'baseColorFactor': [0.85, 0.85, 0.85, 1], 'metallicFactor': 0,
                                               'roughnessFactor': 0.8}},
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
gltf = {
    'asset': {'version': '2.0', 'generator': 'breach assets/scenes/make_shadow_box.py'},
    'scene': 0,
    'scenes': [{'nodes': list(range(len(nodes)))}],
    'nodes': nodes,
    'meshes': gmeshes,
    'materials': materials,
    'cameras': [{'type': 'perspective', 'perspective': {'yfov': math.radians(50), 'aspectRatio': 16 / 9,
                                                        'znear': 0.1, 'zfar': 200}}],
    'buffers': [{'byteLength': len(blob),
                 'uri': 'data:application/octet-stream;base64,' + base64.b64encode(bytes(blob)).decode()}],
    'bufferViews': views,
    'accessors': accessors,
}
with open(os.path.join(HERE, 'shadow-box.gltf'), 'w') as f:
    json.dump(gltf, f, indent=1)
    f.write('\n')
print('wrote shadow-box.gltf:', len(blob), 'bytes of buffer')
