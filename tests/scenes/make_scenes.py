#!/usr/bin/env python3
"""Writes the small generated test scenes (tests/gl/gl_test.cpp testScenes()) next to this script.

  tiled_uvs.gltf  a walled yard whose meshes repeat their textures: UVs spanning up to -20..+20, as game levels
                  tile them, on 64, 256 and 1024 px textures of high-frequency content (noise, checkers, XOR
                  patterns), so a UV error of a fraction of a texel shows. Ranges and texture sizes are picked so
                  that the packed format's per-mesh rule (src/breach/vertex/vertex_format.h) quantises some meshes
                  to unorm16 at its error bound and keeps the others as float.
  mixed_uvs.gltf  meshes with and without TEXCOORD_0 sharing one textured material: a mesh without UVs is drawn
                  untextured by every renderer.

Deterministic: rerunning gives byte-identical files (with the same zlib). Licence-clean: everything here is
generated. The generated files are committed so tests need no Python."""
import base64, json, math, os, struct, zlib

HERE = os.path.dirname(os.path.abspath(__file__))


# --- textures -------------------------------------------------------------------------------------------------

def png_rgb(width, height, pixel):
    """8-bit RGB PNG; pixel(x, y) -> (r, g, b). A row equal to the one above uses the Up filter, others Sub (small
    files for patterned images)."""
    raw = bytearray()
    previous = None
    for y in range(height):
        row = [c for x in range(width) for c in pixel(x, y)]
        if row == previous:
            raw.append(2)  # Up: all zeros
            raw += bytes(len(row))
        else:
            raw.append(1)  # Sub
            for i, c in enumerate(row):
                raw.append((c - (row[i - 3] if i >= 3 else 0)) & 0xFF)
        previous = row
    def chunk(kind, body):
        return struct.pack('>I', len(body)) + kind + body + struct.pack('>I', zlib.crc32(kind + body) & 0xFFFFFFFF)
    ihdr = struct.pack('>IIBBBBB', width, height, 8, 2, 0, 0, 0)
    return (b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', ihdr) + chunk(b'IDAT', zlib.compress(bytes(raw), 9)) +
            chunk(b'IEND', b''))


def hash32(*values):
    h = 2166136261
    for v in values:
        h = ((h ^ (v & 0xFFFFFFFF)) * 16777619) & 0xFFFFFFFF
        h ^= h >> 13
        h = (h * 2246822519) & 0xFFFFFFFF
        h ^= h >> 16
    return h


def noise64(x, y):
    # Texel noise: every texel its own colour, the worst case for UV precision.
    h = hash32(x, y, 64)
    return (h & 0xFF, (h >> 8) & 0xFF, (h >> 16) & 0xFF)


def xor256(x, y):
    # XOR pattern over a 2-texel checker: edges at every scale from 1 to 128 texels.
    v = (x ^ y) & 0xFF
    c = 255 if ((x >> 1) + (y >> 1)) & 1 else 0
    return (v, (c + v // 2) & 0xFF, 255 - v)


PALETTE = [(30, 30, 40), (220, 210, 190), (200, 60, 40), (40, 90, 200)]


def checker1024(x, y):
    # 4-texel cells of hashed colours from a small palette (so the file stays small), 1-texel lines every 64 texels.
    if x % 64 == 0 or y % 64 == 0:
        return (250, 250, 250)
    return PALETTE[hash32(x >> 2, y >> 2, 1024) & 3]


def mixed256(x, y):
    # 8-texel checker with a 1-texel grid: the shared texture of mixed_uvs.gltf.
    if x % 32 == 0 or y % 32 == 0:
        return (20, 20, 20)
    return (230, 200, 60) if ((x >> 3) + (y >> 3)) & 1 else (60, 110, 220)


TEXTURES = {
    'noise64.png': (64, noise64),
    'xor256.png': (256, xor256),
    'checker1024.png': (1024, checker1024),
    'grid256.png': (256, mixed256),
}


# --- geometry -------------------------------------------------------------------------------------------------

class Builder:
    """Accumulates meshes into one little-endian buffer, embedded as a data URI."""

    def __init__(self):
        self.data = bytearray()
        self.views, self.accessors, self.meshes = [], [], []

    def _add(self, payload, target, component, count, kind, minmax=None):
        while len(self.data) % 4:
            self.data.append(0)
        self.views.append({'buffer': 0, 'byteOffset': len(self.data), 'byteLength': len(payload), 'target': target})
        self.data += payload
        a = {'bufferView': len(self.views) - 1, 'componentType': component, 'count': count, 'type': kind}
        if minmax:
            a['min'], a['max'] = minmax
        self.accessors.append(a)
        return len(self.accessors) - 1

    def mesh(self, name, positions, normals, uvs, indices, material):
        n = len(positions)
        flat = lambda vs: [c for v in vs for c in v]
        lo = [min(p[i] for p in positions) for i in range(3)]
        hi = [max(p[i] for p in positions) for i in range(3)]
        attributes = {
            'POSITION': self._add(struct.pack('<%df' % (3 * n), *flat(positions)), 34962, 5126, n, 'VEC3', (lo, hi)),
            'NORMAL': self._add(struct.pack('<%df' % (3 * n), *flat(normals)), 34962, 5126, n, 'VEC3'),
        }
        if uvs is not None:
            attributes['TEXCOORD_0'] = self._add(struct.pack('<%df' % (2 * n), *flat(uvs)), 34962, 5126, n, 'VEC2')
        idx = self._add(struct.pack('<%dI' % len(indices), *indices), 34963, 5125, len(indices), 'SCALAR')
        self.meshes.append({'name': name, 'primitives': [{'attributes': attributes, 'indices': idx,
                                                          'material': material}]})
        return len(self.meshes) - 1


def grid(origin, du, dv, cells_u, cells_v, uv0, uv1):
    """A planar grid origin + s*du + t*dv (s, t in [0, 1]) with UVs from uv0 to uv1, normal du x dv."""
    nx = du[1] * dv[2] - du[2] * dv[1]
    ny = du[2] * dv[0] - du[0] * dv[2]
    nz = du[0] * dv[1] - du[1] * dv[0]
    ln = math.sqrt(nx * nx + ny * ny + nz * nz)
    normal = (nx / ln, ny / ln, nz / ln)
    positions, normals, uvs, indices = [], [], [], []
    for j in range(cells_v + 1):
        for i in range(cells_u + 1):
            s, t = i / cells_u, j / cells_v
            positions.append(tuple(origin[k] + s * du[k] + t * dv[k] for k in range(3)))
            normals.append(normal)
            uvs.append((uv0[0] + s * (uv1[0] - uv0[0]), uv0[1] + t * (uv1[1] - uv0[1])))
    for j in range(cells_v):
        for i in range(cells_u):
            a = j * (cells_u + 1) + i
            b, c, d = a + 1, a + cells_u + 1, a + cells_u + 2
            indices += [a, b, d, a, d, c]  # counter-clockwise seen from the normal's side
    return positions, normals, uvs, indices


def box(size, uv_u, uv_v):
    """An axis-aligned box centred at the origin; every face's UVs span uv_u x uv_v."""
    sx, sy, sz = (s / 2 for s in size)
    faces = [  # origin, du, dv (du x dv points outwards)
        ((-sx, -sy, sz), (2 * sx, 0, 0), (0, 2 * sy, 0)),
        ((sx, -sy, -sz), (-2 * sx, 0, 0), (0, 2 * sy, 0)),
        ((sx, -sy, sz), (0, 0, -2 * sz), (0, 2 * sy, 0)),
        ((-sx, -sy, -sz), (0, 0, 2 * sz), (0, 2 * sy, 0)),
        ((-sx, sy, sz), (2 * sx, 0, 0), (0, 0, -2 * sz)),
        ((-sx, -sy, -sz), (2 * sx, 0, 0), (0, 0, 2 * sz)),
    ]
    P, N, U, I = [], [], [], []
    for o, du, dv in faces:
        p, n, u, i = grid(o, du, dv, 1, 1, (uv_u[0], uv_v[0]), (uv_u[1], uv_v[1]))
        I += [k + len(P) for k in i]
        P += p
        N += n
        U += u
    return P, N, U, I


def write_scene(filename, builder, materials, textures, nodes):
    doc = {
        'asset': {'version': '2.0', 'generator': 'tests/scenes/make_scenes.py'},
        'scene': 0,
        'scenes': [{'nodes': list(range(len(nodes)))}],
        'nodes': nodes,
        'meshes': builder.meshes,
        'materials': materials,
        'textures': [{'sampler': 0, 'source': i} for i in range(len(textures))],
        'samplers': [{'magFilter': 9729, 'minFilter': 9987, 'wrapS': 10497, 'wrapT': 10497}],
        'images': [{'uri': t} for t in textures],
        'accessors': builder.accessors,
        'bufferViews': builder.views,
        'buffers': [{'byteLength': len(builder.data),
                     'uri': 'data:application/octet-stream;base64,' + base64.b64encode(bytes(builder.data)).decode()}],
    }
    with open(os.path.join(HERE, filename), 'w') as f:
        json.dump(doc, f, indent=1, sort_keys=True)
        f.write('\n')


def textured(name, texture, factor=(1, 1, 1, 1)):
    return {'name': name, 'pbrMetallicRoughness': {'baseColorFactor': list(factor),
                                                    'baseColorTexture': {'index': texture},
                                                    'metallicFactor': 0, 'roughnessFactor': 1}}


def tiled_scene():
    # Texture i of the scene: 0 noise64, 1 xor256, 2 checker1024. UV ends are irregular numbers, as authored UVs are
    # (round ones are exact in any format). The comments give (UV range x texels, a mesh counting at least 256
    # texels per UV) against the packed rule's 2048 (1/64 texel, src/breach/vertex/vertex_format.h): at or under
    # it the mesh is quantised to unorm16, over it kept float. The quantised meshes sit just under the bound, so
    # their error is the rule's worst case. Sizes put texels near one pixel where the camera (testScenes()) looks.
    b = Builder()
    materials = [textured('noise64', 0), textured('xor256', 1), textured('checker1024', 2)]
    # Ground, 16 units per UV: -20..20 on checker1024 (40 x 1024: float).
    ground = b.mesh('ground', *grid((-320, 0, 320), (640, 0, 0), (0, 0, -640), 8, 8, (-19.613, -20.271),
                                    (19.877, 20.113)), 2)
    # Rug on the ground in front of the camera, 16 units per UV: 1.95 x 1.94 on checker1024 (1997: unorm16).
    rug = b.mesh('rug', *grid((-12, 0.02, -3), (31.2, 0, 0), (0, 0, -31.2), 4, 4, (0.1372, 0.0419),
                              (2.0871, 1.9866)), 2)
    # West wall along the left, 18 units per UV: 7.9 x 2.9 on xor256 (2022: unorm16).
    west = b.mesh('west-wall', *grid((-10, 0, 20), (0, 0, -142), (0, 52, 0), 8, 2, (-3.9731, 0.0617),
                                     (3.9259, 2.9573)), 1)
    # Crates: -20..20 on noise64 (40 x 256: float).
    crate = b.mesh('crate', *box((6, 6, 6), (-19.931, 20.047), (-20.173, 19.809)), 0)
    # Bench along the right: 7.9 on noise64 (2022: unorm16).
    bench = b.mesh('bench', *box((3, 2, 60), (-3.9137, 3.9861), (0.0713, 1.9287)), 0)
    # North wall, far: -20..20 x 0..6 on xor256 (40 x 256: float).
    north = b.mesh('north-wall', *grid((-320, 0, -340), (640, 0, 0), (0, 96, 0), 8, 2, (-20.117, 0.0931),
                                       (19.739, 5.9113)), 1)
    # A panel on the north wall: 1.9 x 1.9 on checker1024 (unorm16, its rectangle far from 0).
    panel = b.mesh('panel', *grid((-60, 4, -339.5), (96, 0, 0), (0, 96, 0), 2, 2, (-17.9341, 13.0127),
                                  (-16.0219, 14.9733)), 2)
    nodes = [{'name': 'ground', 'mesh': ground}, {'name': 'rug', 'mesh': rug}, {'name': 'west', 'mesh': west},
             {'name': 'north', 'mesh': north}, {'name': 'panel', 'mesh': panel},
             {'name': 'bench', 'mesh': bench, 'translation': [7, 1, -40]}]
    for i, (x, z, a) in enumerate([(3, -22, 0.3), (-5, -45, -0.5), (12, -90, 0.9)]):
        nodes.append({'name': 'crate%d' % i, 'mesh': crate, 'translation': [x, 3, z],
                      'rotation': [0, math.sin(a / 2), 0, math.cos(a / 2)]})
    write_scene('tiled_uvs.gltf', b, materials, ['noise64.png', 'xor256.png', 'checker1024.png'], nodes)


def mixed_scene():
    # One textured material on every mesh; only some meshes have TEXCOORD_0.
    b = Builder()
    materials = [textured('grid', 0, (1, 0.9, 0.8, 1)), {'name': 'plain', 'pbrMetallicRoughness': {
        'baseColorFactor': [0.5, 0.8, 0.5, 1], 'metallicFactor': 0, 'roughnessFactor': 1}}]
    ground_p, ground_n, ground_u, ground_i = grid((-10, 0, 10), (20, 0, 0), (0, 0, -20), 4, 4, (0, 0), (4, 4))
    ground = b.mesh('ground-uv', ground_p, ground_n, ground_u, ground_i, 0)
    p, n, u, i = box((2, 2, 2), (0, 2), (0, 2))
    box_uv = b.mesh('box-uv', p, n, u, i, 0)
    box_bare = b.mesh('box-no-uv', p, n, None, i, 0)
    p, n, u, i = box((1.5, 3, 1.5), (-1, 1), (0, 3))
    tall_bare = b.mesh('tall-no-uv', p, n, None, i, 0)
    tall_plain = b.mesh('tall-uv-untextured', p, n, u, i, 1)
    nodes = [{'name': 'ground', 'mesh': ground},
             {'name': 'box-uv', 'mesh': box_uv, 'translation': [-3, 1, 0]},
             {'name': 'box-no-uv', 'mesh': box_bare, 'translation': [0, 1, 0]},
             {'name': 'tall-no-uv', 'mesh': tall_bare, 'translation': [3, 1.5, -1]},
             {'name': 'tall-uv-untextured', 'mesh': tall_plain, 'translation': [-1, 1.5, -4]},
             {'name': 'box-uv-2', 'mesh': box_uv, 'translation': [2, 1, 3], 'rotation': [0, 0.38268343, 0, 0.92387953]}]
    write_scene('mixed_uvs.gltf', b, materials, ['grid256.png'], nodes)


def main():
    for name, (size, fn) in TEXTURES.items():
        with open(os.path.join(HERE, name), 'wb') as f:
            f.write(png_rgb(size, size, fn))
    tiled_scene()
    mixed_scene()


if __name__ == '__main__':
    main()
