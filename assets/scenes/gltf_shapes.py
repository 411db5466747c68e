"""Shapes and camera orientation shared by the scene generators of assets/scenes/."""
import base64
import json
import math
import os
import struct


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


def mesh_buffers(meshes, material_of):
    """One buffer for every mesh (name -> (positions, normals, indices)): float3 positions with min/max, float3
    normals, uint32 indices. Returns (blob, bufferViews, accessors, meshes), meshes in the dict's order."""
    blob = bytearray()
    views, accessors, gmeshes = [], [], []
    for name, (pos, nrm, idx) in meshes.items():
        acc = {}
        for kind, data in (('POSITION', pos), ('NORMAL', nrm)):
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
                                                      'material': material_of[name]}]})
    return blob, views, accessors, gmeshes


def write_gltf(path, generator, nodes, gmeshes, materials, camera, blob, views, accessors):
    """Writes the scene (one scene of every node, one perspective camera: yfov radians, znear, zfar at 16:9, the
    buffer embedded as a data: URI) to path, indented, with a final newline."""
    yfov, znear, zfar = camera
    gltf = {
        'asset': {'version': '2.0', 'generator': generator},
        'scene': 0,
        'scenes': [{'nodes': list(range(len(nodes)))}],
        'nodes': nodes,
        'meshes': gmeshes,
        'materials': materials,
        'cameras': [{'type': 'perspective', 'perspective': {'yfov': yfov, 'aspectRatio': 16 / 9,
                                                            'znear': znear, 'zfar': zfar}}],
        'buffers': [{'byteLength': len(blob),
                     'uri': 'data:application/octet-stream;base64,' + base64.b64encode(bytes(blob)).decode()}],
        'bufferViews': views,
        'accessors': accessors,
    }
    with open(path, 'w') as f:
        json.dump(gltf, f, indent=1)
        f.write('\n')


def material(name, rgba, roughness):
    """A non-metallic glTF material of one colour."""
    return {'name': name, 'pbrMetallicRoughness': {'baseColorFactor': rgba, 'metallicFactor': 0,
                                                   'roughnessFactor': roughness}}
