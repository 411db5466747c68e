#!/usr/bin/env python3
"""Writes the corpus of the optional decoders next to this script: draco_*.gltf (KHR_draco_mesh_compression) and
webp_*.gltf (EXT_texture_webp), broken in one way each, plus one valid file of each kind. Deterministic, committed
like make_corpus.py's files (tests/unit/test_gltf_corpus.cpp asserts each file's exact message).

The streams are written by hand, not by an encoder, so that each file breaks exactly one rule, including ones no
encoder would write (an index past the vertex count, which draco 1.5.5's sequential decoder does not check):
- draco: bitstream 2.2, sequential mesh encoding with uncompressed connectivity (method 1, one byte an index below
  256 points) and generic (raw) attribute values: the layout of draco's MeshSequentialDecoder and
  SequentialAttributeDecoder (https://google.github.io/draco/spec/ describes the same fields).
- WebP: lossless VP8L with no transform, no colour cache and "simple" prefix codes of one or two symbols a channel,
  so a pixel costs 0 or 1 bit a channel (https://developers.google.com/speed/webp/docs/webp_lossless_bitstream_specification).
"""
import base64, json, os, struct

HERE = os.path.dirname(os.path.abspath(__file__))


def varint(v):
    out = b''
    while True:
        byte = v & 0x7f
        v >>= 7
        out += bytes([byte | (0x80 if v else 0)])
        if not v:
            return out


# One triangle, the same as make_corpus.py's, with a normal per vertex.
POSITIONS = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)]
NORMALS = [(0.0, 0.0, 1.0)] * 3

def draco_triangle(faces=((0, 1, 2),), points=3, geometry=1, attributes=None):
    """A draco mesh: POSITION (unique id 0) and NORMAL (id 1), float32 x 3, raw values, one byte per index."""
    if attributes is None:
        attributes = [(0, 0, POSITIONS), (1, 1, NORMALS)]  # (draco attribute type, unique id, values)
    data = b'DRACO' + bytes([2, 2, geometry, 0]) + struct.pack('<H', 0)  # version 2.2, sequential, no flags
    data += varint(len(faces)) + varint(points) + bytes([1])  # connectivity method 1: indices uncompressed
    for face in faces:
        data += bytes(face)
    data += bytes([1]) + varint(len(attributes))  # one attributes decoder holding every attribute
    for kind, unique_id, _ in attributes:
        data += bytes([kind, 9, 3, 0]) + varint(unique_id)  # DT_FLOAT32, 3 components, not normalized
    data += bytes([0] * len(attributes))  # SEQUENTIAL_ATTRIBUTE_ENCODER_GENERIC: raw values
    for _, _, values in attributes:
        for v in values:
            data += struct.pack('<3f', *v)
    return data


def data_uri(data, mime='application/octet-stream'):
    return 'data:' + mime + ';base64,' + base64.b64encode(data).decode()


def draco_doc(stream):
    padded = stream + b'\0' * (-len(stream) % 4)
    ext = {'bufferView': 0, 'attributes': {'POSITION': 0, 'NORMAL': 1}}
    return {
        'asset': {'version': '2.0'},
        'extensionsUsed': ['KHR_draco_mesh_compression'],
        'extensionsRequired': ['KHR_draco_mesh_compression'],
        'scene': 0,
        'scenes': [{'nodes': [0]}],
        'nodes': [{'mesh': 0}],
        'meshes': [{'primitives': [{'attributes': {'POSITION': 0, 'NORMAL': 1}, 'indices': 2,
                                    'extensions': {'KHR_draco_mesh_compression': ext}}]}],
        'accessors': [
            {'componentType': 5126, 'count': 3, 'type': 'VEC3', 'min': [0, 0, 0], 'max': [1, 1, 0]},
            {'componentType': 5126, 'count': 3, 'type': 'VEC3'},
            {'componentType': 5123, 'count': 3, 'type': 'SCALAR'},
        ],
        'bufferViews': [{'buffer': 0, 'byteLength': len(stream)}],
        'buffers': [{'byteLength': len(padded), 'uri': data_uri(padded)}],
    }


class Bits:
    """VP8L's bit order: values least significant bit first, bytes filled from their lowest bit."""
    def __init__(self):
        self.bits = []
    def put(self, value, count):
        self.bits += [(value >> i) & 1 for i in range(count)]
    def bytes(self):
        padded = self.bits + [0] * (-len(self.bits) % 8)
        return bytes(sum(padded[i + j] << j for j in range(8)) for i in range(0, len(padded), 8))


def simple_code(bits, symbols):
    """A prefix code of one symbol (0 bits a pixel) or two (1 bit: 0 is the smaller symbol), 8-bit symbols."""
    bits.put(1, 1)  # simple code
    bits.put(len(symbols) - 1, 1)
    bits.put(1, 1)  # first symbol in 8 bits
    for s in symbols:
        bits.put(s, 8)


def webp_lossless(width, height, colours, pattern):
    """colours: one or two RGBA tuples (each channel distinct or equal); pattern(x, y) -> 0 or 1."""
    bits = Bits()
    bits.put(0x2f, 8)  # VP8L signature
    bits.put(width - 1, 14)
    bits.put(height - 1, 14)
    bits.put(1, 1)  # alpha is used
    bits.put(0, 3)  # version 0
    bits.put(0, 1)  # no transform
    bits.put(0, 1)  # no colour cache
    bits.put(0, 1)  # one prefix code group (no meta prefix codes)
    channels = {}
    for name, index in (('green', 1), ('red', 0), ('blue', 2), ('alpha', 3)):
        channels[name] = sorted({c[index] for c in colours})
        simple_code(bits, channels[name])
    bits.put(1, 1); bits.put(0, 1); bits.put(0, 1); bits.put(0, 1)  # distance code: one 1-bit symbol, 0
    for y in range(height):
        for x in range(width):
            c = colours[pattern(x, y)]
            for name, index in (('green', 1), ('red', 0), ('blue', 2), ('alpha', 3)):
                if len(channels[name]) == 2:
                    bits.put(channels[name].index(c[index]), 1)
    return bits.bytes()


def riff(vp8l):
    chunk = b'VP8L' + struct.pack('<I', len(vp8l)) + vp8l + b'\0' * (len(vp8l) % 2)
    return b'RIFF' + struct.pack('<I', 4 + len(chunk)) + b'WEBP' + chunk


# The two colours of the valid image, and the PNG fallback's colour (the test tells them apart).
WEBP_A = (200, 30, 60, 255)
WEBP_B = (10, 220, 90, 255)
def checker(x, y):
    return (x + y) % 2

def webp_doc(image, fallback_png=None):
    """A textured triangle whose texture is EXT_texture_webp's image (in a bufferView, as gltf-transform writes a
    GLB); with fallback_png the texture also names that PNG as its plain source, the extension's fallback rule."""
    def pad(b):
        return b + b'\0' * (-len(b) % 4)
    geometry = b''.join(struct.pack('<3f', *p) for p in POSITIONS) + struct.pack('<6f', 0, 0, 1, 0, 0, 1)
    data = geometry + pad(image)
    views = [{'buffer': 0, 'byteLength': 36}, {'buffer': 0, 'byteOffset': 36, 'byteLength': 24},
             {'buffer': 0, 'byteOffset': len(geometry), 'byteLength': len(image)}]
    images = [{'bufferView': 2, 'mimeType': 'image/webp'}]
    texture = {'extensions': {'EXT_texture_webp': {'source': 0}}}
    if fallback_png is not None:
        views.append({'buffer': 0, 'byteOffset': len(data), 'byteLength': len(fallback_png)})
        data += pad(fallback_png)
        images.append({'bufferView': 3, 'mimeType': 'image/png'})
        texture['source'] = 1
    doc = {
        'asset': {'version': '2.0'},
        'extensionsUsed': ['EXT_texture_webp'],
        'scene': 0,
        'scenes': [{'nodes': [0]}],
        'nodes': [{'mesh': 0}],
        'meshes': [{'primitives': [{'attributes': {'POSITION': 0, 'TEXCOORD_0': 1}, 'material': 0}]}],
        'materials': [{'pbrMetallicRoughness': {'baseColorTexture': {'index': 0}}}],
        'textures': [texture],
        'images': images,
        'accessors': [
            {'bufferView': 0, 'componentType': 5126, 'count': 3, 'type': 'VEC3', 'min': [0, 0, 0], 'max': [1, 1, 0]},
            {'bufferView': 1, 'componentType': 5126, 'count': 3, 'type': 'VEC2'},
        ],
        'bufferViews': views,
        'buffers': [{'byteLength': len(data), 'uri': data_uri(data)}],
    }
    if fallback_png is None:
        doc['extensionsRequired'] = ['EXT_texture_webp']
    return doc


def png_solid(rgba):
    import zlib
    def chunk(kind, body):
        return struct.pack('>I', len(body)) + kind + body + struct.pack('>I', zlib.crc32(kind + body) & 0xffffffff)
    ihdr = struct.pack('>IIBBBBB', 2, 2, 8, 6, 0, 0, 0)
    rows = (b'\0' + bytes(rgba) * 2) * 2
    return b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', ihdr) + chunk(b'IDAT', zlib.compress(rows, 9)) + chunk(b'IEND', b'')


files = {}
def gltf(name, doc):
    files[name] = json.dumps(doc, indent=1, sort_keys=True).encode() + b'\n'

# KHR_draco_mesh_compression (src/breach/assets/gltf_draco.cpp).
valid = draco_triangle()
gltf('draco_triangle.gltf', draco_doc(valid))
# Cut inside the attribute values: draco's own decoder fails, and says which stage.
gltf('draco_truncated.gltf', draco_doc(valid[:len(valid) - 20]))
doc = draco_doc(valid)
doc['meshes'][0]['primitives'][0]['extensions']['KHR_draco_mesh_compression']['attributes']['POSITION'] = 7
gltf('draco_attribute_id_missing.gltf', doc)
doc = draco_doc(valid)
doc['accessors'][0]['count'] = 4
gltf('draco_count_mismatch.gltf', doc)
doc = draco_doc(valid)
doc['accessors'][1]['type'] = 'VEC2'
gltf('draco_type_mismatch.gltf', doc)
gltf('draco_index_past_vertex_count.gltf', draco_doc(draco_triangle(faces=((0, 1, 7),))))
doc = draco_doc(valid)
doc['accessors'][2]['count'] = 6
gltf('draco_indices_count_mismatch.gltf', doc)
gltf('draco_point_cloud.gltf', draco_doc(draco_triangle(geometry=0)))
doc = draco_doc(valid)
doc['meshes'][0]['primitives'][0]['extensions']['KHR_draco_mesh_compression']['bufferView'] = 3
gltf('draco_bufferview_out_of_range.gltf', doc)
doc = draco_doc(valid)
doc['meshes'][0]['primitives'][0]['extensions']['KHR_draco_mesh_compression']['attributes']['TEXCOORD_0'] = 2
gltf('draco_attribute_not_in_primitive.gltf', doc)

# Found by fuzz_draco against draco 1.5.5 built from source with coverage and ASan: an edgebreaker stream (bitstream
# 1.x) of 110 bytes declaring 320 million triangles, for which draco's decoder allocates a 3.8 GB corner table before
# reading any of them. gltf_draco.cpp reads the declared count first and holds it to the accessors'.
HUGE_EDGEBREAKER = base64.b64decode(
    'RFJBQ08B/gEBAAAARFJBExMTExMTExMTExMTExMTExMTExMTExMTExMTExMTExMTExMTExMTExMTExMTExMTExPpBc7/RJSAAv8AUkFDTwICAQER6Q'
    'XO/0SUgAL/AABEnlJBQ08CAgEAAgEBCQA=')
gltf('draco_declared_faces_huge.gltf', draco_doc(HUGE_EDGEBREAKER))

# EXT_texture_webp (src/breach/assets/gltf_webp.cpp, the image gate in gltf_guard.cpp).
image = riff(webp_lossless(16, 16, [WEBP_A, WEBP_B], checker))
gltf('webp_texture.gltf', webp_doc(image, fallback_png=png_solid((0, 255, 0, 255))))
# Sizes in the RIFF and VP8L headers say the cut data is all there is: the header reads, the pixels run out.
cut = webp_lossless(16, 16, [WEBP_A, WEBP_B], checker)[:40]
gltf('webp_truncated.gltf', webp_doc(riff(cut)))
# 16383 x 16383 (WebP's largest) of one colour: a 50-byte file that would decode to 1 GiB, refused from the header.
gltf('webp_16383x16383.gltf', webp_doc(riff(webp_lossless(16383, 16383, [WEBP_A], lambda x, y: 0))))

for name, data in files.items():
    with open(os.path.join(HERE, name), 'wb') as f:
        f.write(data)
print('wrote %d files' % len(files))
