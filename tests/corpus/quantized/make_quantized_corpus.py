#!/usr/bin/env python3
"""Writes the KHR_mesh_quantization corpus (README.md) next to this script: one valid file with a primitive for every
attribute storage the extension allows, and one file per storage it does not allow. Deterministic; the files are
committed so tests need no Python."""
import base64, json, os, struct

HERE = os.path.dirname(os.path.abspath(__file__))
BYTE, UBYTE, SHORT, USHORT, UINT, FLOAT = 5120, 5121, 5122, 5123, 5125, 5126
FORMAT = {BYTE: 'b', UBYTE: 'B', SHORT: 'h', USHORT: 'H', FLOAT: 'f'}
SIZE = {BYTE: 1, UBYTE: 1, SHORT: 2, USHORT: 2, FLOAT: 4}
COMPONENTS = {'VEC2': 2, 'VEC3': 3, 'VEC4': 4}

# Stored values per component type: the extremes (the signed minimum decodes to -1 when normalized, by the clamp).
VALUES = {BYTE: [-128, -127, 0, 1, 64, 127], UBYTE: [0, 1, 128, 255, 17, 200], SHORT: [-32768, -32767, 0, 1, 12345, 32767],
          USHORT: [0, 1, 32768, 65535, 4097, 60000], FLOAT: [-0.5, 0.0, 0.25, 1.0, 0.5, 0.75]}
# Unit-ish normals and tangents per storage: the importer renormalizes quantized ones without a warning.
NORMALS = {FLOAT: [0.0, 0.0, 1.0] * 3, BYTE: [0, 0, 127] * 3, SHORT: [0, 0, 32767] * 3}

class Builder:
    def __init__(self):
        self.data, self.views, self.accessors = b'', [], []

    def accessor(self, component, type_, values, normalized=False, bounds=False):
        """Tightly packed elements at a 4-byte aligned stride, as KHR_mesh_quantization requires for attributes."""
        n = COMPONENTS.get(type_, 1)
        stride = (SIZE[component] * n + 3) & ~3
        count = len(values) // n
        body = b''.join(struct.pack('<%d%s' % (n, FORMAT[component]), *values[i * n:(i + 1) * n]).ljust(stride, b'\0')
                        for i in range(count))
        self.views.append({'buffer': 0, 'byteOffset': len(self.data), 'byteLength': len(body), 'byteStride': stride,
                           'target': 34962})
        self.data += body + b'\0' * (-len(body) % 4)
        a = {'bufferView': len(self.views) - 1, 'componentType': component, 'count': count, 'type': type_}
        if normalized:
            a['normalized'] = True
        if bounds:  # glTF 2.0 requires them on POSITION; quantized, they are the stored values
            a['min'] = [min(values[k::n]) for k in range(n)]
            a['max'] = [max(values[k::n]) for k in range(n)]
        self.accessors.append(a)
        return len(self.accessors) - 1

    def primitive(self, attributes):
        """attributes: name -> (component, type, normalized, values)."""
        return {'attributes': {name: self.accessor(c, t, v, n, name == 'POSITION') for name, (c, t, n, v) in attributes.items()}}

    def document(self, primitives, quantized=True):
        doc = {'asset': {'version': '2.0'}, 'scene': 0,
               'scenes': [{'nodes': list(range(len(primitives)))}],
               'nodes': [{'mesh': i, 'translation': [i * 2.0, 0, 0]} for i in range(len(primitives))],
               'meshes': [{'primitives': [p]} for p in primitives],
               'accessors': self.accessors, 'bufferViews': self.views,
               'buffers': [{'byteLength': len(self.data),
                            'uri': 'data:application/octet-stream;base64,' + base64.b64encode(self.data).decode()}]}
        if quantized:
            doc['extensionsUsed'] = doc['extensionsRequired'] = ['KHR_mesh_quantization']
        return doc

FLOAT_POSITIONS = (FLOAT, 'VEC3', False, [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0])
FLOAT_NORMALS = (FLOAT, 'VEC3', False, NORMALS[FLOAT])

def allowed():
    """Every storage of KHR_mesh_quantization's table, one primitive each (file quantized_every_type.gltf)."""
    b = Builder()
    prims = []
    ints = [BYTE, UBYTE, SHORT, USHORT]
    for c in ints:  # POSITION and TEXCOORD_0: any 8/16-bit integer, normalized or not
        for n in (False, True):
            prims.append(b.primitive({'POSITION': (c, 'VEC3', n, VALUES[c][:3] + VALUES[c][3:] + VALUES[c][1:4]),
                                      'NORMAL': FLOAT_NORMALS}))
            prims.append(b.primitive({'POSITION': FLOAT_POSITIONS, 'NORMAL': FLOAT_NORMALS,
                                      'TEXCOORD_0': (c, 'VEC2', n, VALUES[c])}))
    for c in (BYTE, SHORT):  # NORMAL and TANGENT: normalized BYTE or SHORT
        prims.append(b.primitive({'POSITION': FLOAT_POSITIONS, 'NORMAL': (c, 'VEC3', True, NORMALS[c])}))
        w = [127] if c == BYTE else [32767]
        prims.append(b.primitive({'POSITION': FLOAT_POSITIONS, 'NORMAL': FLOAT_NORMALS,
                                  'TANGENT': (c, 'VEC4', True, ([VALUES[c][5], 0, 0] + w) * 3)}))
    return b.document(prims)

def one(attribute, storage, quantized=True):
    """A single triangle whose `attribute` has `storage` (component, type, normalized)."""
    b = Builder()
    c, t, n = storage
    attrs = {'POSITION': FLOAT_POSITIONS, 'NORMAL': FLOAT_NORMALS}
    k = COMPONENTS[t]
    attrs[attribute] = (c, t, n, (VALUES[c] * 2)[:3 * k])
    return b.document([b.primitive(attrs)], quantized)

files = {
    'quantized_every_type.gltf': allowed(),
    # Not in the extension's table (the importer must refuse each with one line naming the accessor).
    'normal_unsigned_byte.gltf': one('NORMAL', (UBYTE, 'VEC3', True)),
    'normal_short_not_normalized.gltf': one('NORMAL', (SHORT, 'VEC3', False)),
    'tangent_unsigned_short.gltf': one('TANGENT', (USHORT, 'VEC4', True)),
    'position_vec2_short.gltf': one('POSITION', (SHORT, 'VEC2', False)),
    'texcoord_unsigned_int.gltf': one('TEXCOORD_0', (FLOAT, 'VEC2', False)),  # componentType patched below
    # Allowed by the extension, but the file does not use it: glTF 2.0's table applies.
    'position_short_without_extension.gltf': one('POSITION', (SHORT, 'VEC3', False), quantized=False),
    'texcoord_byte_without_extension.gltf': one('TEXCOORD_0', (BYTE, 'VEC2', True), quantized=False),
}
texcoord = files['texcoord_unsigned_int.gltf']
texcoord['accessors'][texcoord['meshes'][0]['primitives'][0]['attributes']['TEXCOORD_0']]['componentType'] = UINT

for name, doc in files.items():
    with open(os.path.join(HERE, name), 'wb') as f:
        f.write(json.dumps(doc, indent=1, sort_keys=True).encode() + b'\n')
