#!/usr/bin/env python3
"""Writes the hostile glTF corpus (one file per rule of ../shared/ROBUSTNESS.md) next to this script.
Deterministic: rerunning gives byte-identical files. The generated files are committed so tests need no Python."""
import base64, copy, json, os, struct, zlib

HERE = os.path.dirname(os.path.abspath(__file__))

# One triangle: 3 float positions (36 bytes) then 3 u16 indices (6 bytes), padded to 44.
POSITIONS = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0]
def payload(positions=POSITIONS, indices=(0, 1, 2)):
    data = struct.pack('<9f', *positions) + struct.pack('<3H', *indices)
    return data + b'\0' * (-len(data) % 4)

def data_uri(data):
    return 'data:application/octet-stream;base64,' + base64.b64encode(data).decode()

def base(data=None):
    data = payload() if data is None else data
    return {
        'asset': {'version': '2.0'},
        'scene': 0,
        'scenes': [{'nodes': [0]}],
        'nodes': [{'mesh': 0}],
        'meshes': [{'primitives': [{'attributes': {'POSITION': 0, 'NORMAL': 2}, 'indices': 1, 'material': 0}]}],
        'materials': [{'pbrMetallicRoughness': {'baseColorFactor': [1, 0.5, 0.25, 1]}}],
        'accessors': [
            {'bufferView': 0, 'componentType': 5126, 'count': 3, 'type': 'VEC3'},
            {'bufferView': 1, 'componentType': 5123, 'count': 3, 'type': 'SCALAR'},
            {'bufferView': 2, 'componentType': 5126, 'count': 3, 'type': 'VEC3'},
        ],
        'bufferViews': [
            {'buffer': 0, 'byteOffset': 0, 'byteLength': 36},
            {'buffer': 0, 'byteOffset': 36, 'byteLength': 6},
            {'buffer': 1, 'byteOffset': 0, 'byteLength': 36},
        ],
        'buffers': [{'byteLength': len(data), 'uri': data_uri(data)},
                    {'byteLength': 36, 'uri': data_uri(struct.pack('<9f', *([0.0, 0.0, 1.0] * 3)))}],
    }

def glb(doc, bin_data, bin_length=None, length=None):
    text = json.dumps(doc, separators=(',', ':')).encode()
    text += b' ' * (-len(text) % 4)
    body = struct.pack('<II', len(text), 0x4E4F534A) + text
    if bin_data is not None:
        body += struct.pack('<II', len(bin_data) if bin_length is None else bin_length, 0x004E4942) + bin_data
    total = 12 + len(body)
    return struct.pack('<4sII', b'glTF', 2, total if length is None else length) + body

def glb_doc(data):
    doc = base()
    doc['buffers'][0] = {'byteLength': len(data)}
    return doc

def png(width, height, bit_depth, color_type, rows):
    def chunk(kind, body):
        return struct.pack('>I', len(body)) + kind + body + struct.pack('>I', zlib.crc32(kind + body) & 0xffffffff)
    ihdr = struct.pack('>IIBBBBB', width, height, bit_depth, color_type, 0, 0, 0)
    return b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', ihdr) + chunk(b'IDAT', zlib.compress(rows, 9)) + chunk(b'IEND', b'')

def with_image(doc, uri):
    doc['images'] = [{'uri': uri}]
    doc['textures'] = [{'source': 0}]
    doc['materials'][0]['pbrMetallicRoughness']['baseColorTexture'] = {'index': 0}
    return doc

files = {}
def gltf(name, doc):
    files[name] = json.dumps(doc, indent=1, sort_keys=True).encode() + b'\n'
def mutate(name, change):
    doc = base()
    change(doc)
    gltf(name, doc)

# Container and parser guards.
data = payload()
files['glb_bin_chunk_past_eof.glb'] = glb(glb_doc(data), data, bin_length=4096)
files['glb_chunk_header_truncated.glb'] = glb(glb_doc(data), None, length=len(glb(glb_doc(data), None)) + 4) + b'\0\0\0\0'
files['glb_json_chunk_past_eof.glb'] = struct.pack('<4sII', b'glTF', 2, 24) + struct.pack('<II', 4000, 0x4E4F534A) + b'{}  '
zero = glb_doc(data)
zero['buffers'][0]['byteLength'] = 0
files['glb_buffer_bytelength_zero.glb'] = glb(zero, data)
files['json_nested_20000.gltf'] = b'{"asset":{"version":"2.0"},"extras":' + b'[' * 20000 + b']' * 20000 + b'}\n'

# File access.
mutate('buffer_uri_directory.gltf', lambda d: d['buffers'][0].update(uri='.'))
mutate('uri_absolute.gltf', lambda d: d['buffers'][0].update(uri='/etc/hostname'))
mutate('uri_dotdot.gltf', lambda d: d['buffers'][0].update(uri='../corpus/triangle.bin'))
mutate('uri_percent_dotdot.gltf', lambda d: d['buffers'][0].update(uri='%2e%2e/corpus/triangle.bin'))
mutate('uri_scheme.gltf', lambda d: d['buffers'][0].update(uri='https://example.com/triangle.bin'))
files['triangle.bin'] = data
mutate('uri_percent_encoded_ok.gltf', lambda d: d['buffers'][0].update(uri='tri%61ngle.bin'))
gltf('image_uri_fifo.gltf', with_image(base(), 'fifo.png'))  # the test creates fifo.png with mkfifo()

# Images.
files['png_8000x8000.png'] = png(8000, 8000, 16, 6, b'\0' * (1 + 8000 * 8) * 4)  # header only matters: rejected before decoding
gltf('png_8000x8000.gltf', with_image(base(), 'png_8000x8000.png'))
files['png_20000x1.png'] = png(20000, 1, 8, 0, b'\0' * 20001)
gltf('png_20000x1.gltf', with_image(base(), 'png_20000x1.png'))
def image_past_buffer(d):
    d['bufferViews'].append({'buffer': 0, 'byteOffset': 40, 'byteLength': 4000})
    d['images'] = [{'bufferView': 3, 'mimeType': 'image/png'}]
    d['textures'] = [{'source': 0}]
gltf_doc = base(); image_past_buffer(gltf_doc); gltf('image_bufferview_past_buffer.gltf', gltf_doc)

# Geometry and accessors.
gltf('positions_inf.gltf', base(payload([0, 0, 0, float('inf'), 0, 0, 0, float('-inf'), 0])))
gltf('index_past_vertex_count.gltf', base(payload(indices=(0, 1, 7))))
mutate('bufferview_past_buffer.gltf', lambda d: d['bufferViews'][0].update(byteLength=1000))
mutate('accessor_count_2e62.gltf', lambda d: d['accessors'][0].update(count=2 ** 62))
mutate('accessor_past_bufferview.gltf', lambda d: d['accessors'][0].update(byteOffset=4))
mutate('indices_float.gltf', lambda d: d['accessors'][1].update(componentType=5126, count=1))
mutate('component_type_bogus.gltf', lambda d: d['accessors'][0].update(componentType=1234))
mutate('mode_bogus.gltf', lambda d: d['meshes'][0]['primitives'][0].update(mode=9))
mutate('lines_odd_count.gltf', lambda d: d['meshes'][0]['primitives'][0].update(mode=1))  # 3 indices: 1.5 segments
mutate('stride_smaller_than_element.gltf', lambda d: d['bufferViews'][0].update(byteStride=4))
mutate('attribute_count_mismatch.gltf', lambda d: d['accessors'][2].update(count=2))
def sparse_negative(d):
    d['accessors'][0]['sparse'] = {'count': 1, 'indices': {'bufferView': 1, 'byteOffset': -8, 'componentType': 5123},
                                   'values': {'bufferView': 0, 'byteOffset': 0}}
mutate('sparse_negative_offset.gltf', sparse_negative)
def sparse_index_past_count(d):
    d['accessors'][0]['sparse'] = {'count': 1, 'indices': {'bufferView': 1, 'componentType': 5123},
                                   'values': {'bufferView': 0}}
gltf('sparse_index_past_count.gltf', (lambda d: (sparse_index_past_count(d), d)[1])(base(payload(indices=(5, 1, 2)))))
def missing_normals(d):
    del d['meshes'][0]['primitives'][0]['attributes']['NORMAL']
mutate('missing_normals.gltf', missing_normals)
def no_scenes(d):
    del d['scene'], d['scenes']
mutate('no_scenes.gltf', no_scenes)

# Nodes.
def cycle(d):
    d['nodes'] = [{'mesh': 0}, {'children': [2]}, {'children': [1]}]
mutate('node_cycle.gltf', cycle)
mutate('node_self_child.gltf', lambda d: d['nodes'][0].update(children=[0]))
mutate('node_two_parents.gltf', lambda d: d.update(nodes=[{'children': [2]}, {'children': [2]}, {'mesh': 0}], scenes=[{'nodes': [0, 1]}]))
mutate('matrix_5_numbers.gltf', lambda d: d['nodes'][0].update(matrix=[1, 0, 0, 0, 1]))
mutate('matrix_1e39.gltf', lambda d: d['nodes'][0].update(matrix=[1e39, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]))
mutate('translation_2_numbers.gltf', lambda d: d['nodes'][0].update(translation=[1, 2]))

# Out-of-range references, one per kind.
mutate('ref_node_mesh.gltf', lambda d: d['nodes'][0].update(mesh=5))
mutate('ref_node_camera.gltf', lambda d: d['nodes'][0].update(camera=0))
mutate('ref_node_light.gltf', lambda d: d['nodes'][0].update(extensions={'KHR_lights_punctual': {'light': 2}}))
mutate('ref_scene_node.gltf', lambda d: d['scenes'][0].update(nodes=[7]))
mutate('ref_default_scene.gltf', lambda d: d.update(scene=3))
mutate('ref_primitive_material.gltf', lambda d: d['meshes'][0]['primitives'][0].update(material=4))
mutate('ref_primitive_attribute.gltf', lambda d: d['meshes'][0]['primitives'][0]['attributes'].update(POSITION=9))
mutate('ref_primitive_indices.gltf', lambda d: d['meshes'][0]['primitives'][0].update(indices=9))
mutate('ref_accessor_bufferview.gltf', lambda d: d['accessors'][0].update(bufferView=9))
mutate('ref_bufferview_buffer.gltf', lambda d: d['bufferViews'][0].update(buffer=3))
mutate('ref_material_texture.gltf', lambda d: d['materials'][0]['pbrMetallicRoughness'].update(baseColorTexture={'index': 4}))
mutate('ref_texture_source.gltf', lambda d: d.update(textures=[{'source': 2}]))
mutate('ref_texture_sampler.gltf', lambda d: d.update(textures=[{'sampler': 1}]))
mutate('index_too_large_for_int.gltf', lambda d: d['nodes'][0].update(mesh=2 ** 32))

# Extensions. KHR_materials_variants: one no issue plans to read (it was KHR_draco_mesh_compression until breach
# decoded draco; make_compressed_corpus.py has the draco and WebP files).
mutate('extension_required_unsupported.gltf', lambda d: d.update(extensionsUsed=['KHR_materials_variants'],
                                                                 extensionsRequired=['KHR_materials_variants']))

# Valid references for the tests and the fuzz seeds.
gltf('triangle.gltf', base())
files['triangle.glb'] = glb(glb_doc(data), data)

TEXTURE_ROWS = b'\0' + b'\xff\x00\x00\xff' * 2 + b'\0' + b'\x00\xff\x00\xff' * 2  # 2x2 RGBA8, filter 0
def textured_glb(image=None):
    image = png(2, 2, 8, 6, TEXTURE_ROWS) if image is None else image
    uvs = struct.pack('<6f', 0, 0, 1, 0, 0, 1)
    blob = data + uvs + image
    blob += b'\0' * (-len(blob) % 4)
    doc = glb_doc(blob)
    doc['buffers'][0]['byteLength'] = len(blob)
    doc['bufferViews'] += [{'buffer': 0, 'byteOffset': 44, 'byteLength': 24},
                           {'buffer': 0, 'byteOffset': 68, 'byteLength': len(image)}]
    doc['accessors'].append({'bufferView': 3, 'componentType': 5126, 'count': 3, 'type': 'VEC2'})
    doc['meshes'][0]['primitives'][0]['attributes']['TEXCOORD_0'] = 3
    doc['images'] = [{'bufferView': 4, 'mimeType': 'image/png'}]
    doc['samplers'] = [{'magFilter': 9728, 'wrapS': 33071}]
    doc['textures'] = [{'source': 0, 'sampler': 0}]
    doc['materials'][0]['pbrMetallicRoughness']['baseColorTexture'] = {'index': 0}
    return glb(doc, blob)
files['textured_triangle.glb'] = textured_glb()

# Fuzzer findings (scripts/fuzz-long, with tinygltf and stb_image instrumented): the textured triangle, its PNG changed
# the way the fuzzer's crash input changed it.
def png_chunks(*chunks):
    out = b'\x89PNG\r\n\x1a\n'
    for kind, body in chunks:
        out += struct.pack('>I', len(body)) + kind + body + struct.pack('>I', zlib.crc32(kind + body) & 0xffffffff)
    return out
IHDR_2X2 = struct.pack('>IIBBBBB', 2, 2, 8, 6, 0, 0, 0)
# An empty IDAT before the image data: stb_image 2.27 memcpy()s it into a buffer not yet allocated (UBSan: null
# pointer passed as argument 1). Valid PNG otherwise.
files['png_first_idat_empty.glb'] = textured_glb(png_chunks(
    (b'IHDR', IHDR_2X2), (b'IDAT', b''), (b'IDAT', zlib.compress(TEXTURE_ROWS, 9)), (b'IEND', b'')))
# An unknown critical chunk whose type bytes are ESC [ 2 J: stb_image quotes them raw in its failure reason.
files['png_chunk_type_control_bytes.glb'] = textured_glb(png_chunks(
    (b'IHDR', IHDR_2X2), (b'\x1b[2J', b''), (b'IDAT', zlib.compress(TEXTURE_ROWS, 9)), (b'IEND', b'')))
# A binary PGM whose width is a long run of digits (fuzz_webp, CI): stb_image's PNM reader overflows a signed int
# (UBSan). glTF images are PNG, JPEG or WebP; the gate refuses anything else before a decoder sees it.
files['image_pnm_long_width.glb'] = textured_glb(b'P5' + b'5' * 100 + b'NG')

# Metallic-roughness materials: factors in 0..1, finite normal scale, emissive strength >= 0 (gltf_validate.cpp,
# gltf_import.cpp).
mutate('metallic_factor_out_of_range.gltf', lambda d: d['materials'][0]['pbrMetallicRoughness'].update(metallicFactor=1.5))
mutate('roughness_factor_negative.gltf', lambda d: d['materials'][0]['pbrMetallicRoughness'].update(roughnessFactor=-0.25))
def normal_scale_1e39(d):
    d['textures'] = [{}]
    d['materials'][0]['normalTexture'] = {'index': 0, 'scale': 1e39}
mutate('normal_scale_1e39.gltf', normal_scale_1e39)
def emissive_strength_negative(d):
    d['extensionsUsed'] = ['KHR_materials_emissive_strength']
    d['materials'][0]['extensions'] = {'KHR_materials_emissive_strength': {'emissiveStrength': -2}}
mutate('emissive_strength_negative.gltf', emissive_strength_negative)
# KHR_texture_transform on a texture reference: offset and scale two numbers, rotation one, each finite as a float,
# texCoord an index >= 0 (gltf_texture_transform.cpp).
def texture_transform(ext):
    def change(d):
        d['extensionsUsed'] = ['KHR_texture_transform']
        d['textures'] = [{}]
        d['materials'][0]['pbrMetallicRoughness']['baseColorTexture'] = {
            'index': 0, 'extensions': {'KHR_texture_transform': ext}}
    return change
mutate('texture_transform_offset_arity.gltf', texture_transform({'offset': [1]}))
mutate('texture_transform_rotation_1e39.gltf', texture_transform({'rotation': 1e39}))
mutate('texture_transform_texcoord_negative.gltf', texture_transform({'texCoord': -1}))
# KHR_materials_ior, _specular, _clearcoat: the schemas' ranges (ior 0 or >= 1, factors in 0..1, specular colour
# >= 0), every number finite as a float, texture references in range (gltf_material_extensions.cpp).
def material_extension(name, value, textures=False):
    def change(d):
        d['extensionsUsed'] = [name]
        d['materials'][0]['extensions'] = {name: value}
        if textures:
            d['textures'] = [{}]
    return change
mutate('material_ior_below_one.gltf', material_extension('KHR_materials_ior', {'ior': 0.5}))
mutate('material_ior_1e39.gltf', material_extension('KHR_materials_ior', {'ior': 1e39}))
mutate('material_ior_not_object.gltf', material_extension('KHR_materials_ior', [1.5]))
mutate('material_specular_factor_negative.gltf', material_extension('KHR_materials_specular', {'specularFactor': -0.5}))
mutate('material_specular_color_negative.gltf',
       material_extension('KHR_materials_specular', {'specularColorFactor': [1, -1, 1]}))
mutate('material_clearcoat_factor_above_one.gltf', material_extension('KHR_materials_clearcoat', {'clearcoatFactor': 2}))
mutate('material_clearcoat_texture_index.gltf',
       material_extension('KHR_materials_clearcoat', {'clearcoatFactor': 1, 'clearcoatTexture': {'index': 4}}, True))
mutate('material_clearcoat_normal_scale_1e39.gltf', material_extension(
    'KHR_materials_clearcoat', {'clearcoatFactor': 1, 'clearcoatNormalTexture': {'index': 0, 'scale': 1e39}}, True))

# COLOR_0, TEXCOORD_1 and occlusion textures (gltf_quantization.cpp's COLOR_n rule, gltf_mesh.cpp, gltf_validate.cpp):
# each attribute in a third buffer, one accessor per file.
def extra_attribute(name, component_type, type_, count, values, normalized=False, fmt='f'):
    def change(d):
        blob = struct.pack('<%d%s' % (len(values), fmt), *values)
        blob += b'\0' * (-len(blob) % 4)
        d['buffers'].append({'byteLength': len(blob), 'uri': data_uri(blob)})
        d['bufferViews'].append({'buffer': 2, 'byteOffset': 0, 'byteLength': len(blob)})
        accessor = {'bufferView': 3, 'componentType': component_type, 'count': count, 'type': type_}
        if normalized:
            accessor['normalized'] = True
        d['accessors'].append(accessor)
        d['meshes'][0]['primitives'][0]['attributes'][name] = 3
    return change
mutate('color0_vec2.gltf', extra_attribute('COLOR_0', 5126, 'VEC2', 3, [1.0] * 6))
mutate('color0_ubyte_not_normalized.gltf', extra_attribute('COLOR_0', 5121, 'VEC4', 3, [255] * 12, fmt='B'))
mutate('color0_count_mismatch.gltf', extra_attribute('COLOR_0', 5126, 'VEC3', 2, [1.0] * 6))
mutate('color0_nan.gltf', extra_attribute('COLOR_0', 5126, 'VEC3', 3, [1.0] * 4 + [float('nan')] + [1.0] * 4))
mutate('texcoord1_vec3.gltf', extra_attribute('TEXCOORD_1', 5126, 'VEC3', 3, [0.5] * 9))
def occlusion_strength(d):
    d['textures'] = [{}]
    d['materials'][0]['occlusionTexture'] = {'index': 0, 'strength': 2}
mutate('occlusion_strength_out_of_range.gltf', occlusion_strength)
# Valid: a triangle with COLOR_0 (VEC4 normalized UNSIGNED_BYTE) and TEXCOORD_1, its material's occlusion texture on
# set 1 at strength 0.5 and its base colour on set 0 (a 2x2 PNG in a data URI).
def vertex_attributes(d):
    colors = struct.pack('<12B', 255, 0, 0, 255, 0, 128, 0, 255, 0, 0, 51, 128)
    uvs = struct.pack('<6f', 0, 0, 1, 0, 0, 1)
    uvs1 = struct.pack('<6f', 0.25, 0.25, 0.75, 0.25, 0.25, 0.75)
    blob = colors + uvs + uvs1
    d['buffers'].append({'byteLength': len(blob), 'uri': data_uri(blob)})
    d['bufferViews'] += [{'buffer': 2, 'byteOffset': 0, 'byteLength': 12},
                         {'buffer': 2, 'byteOffset': 12, 'byteLength': 24},
                         {'buffer': 2, 'byteOffset': 36, 'byteLength': 24}]
    d['accessors'] += [{'bufferView': 3, 'componentType': 5121, 'normalized': True, 'count': 3, 'type': 'VEC4'},
                       {'bufferView': 4, 'componentType': 5126, 'count': 3, 'type': 'VEC2'},
                       {'bufferView': 5, 'componentType': 5126, 'count': 3, 'type': 'VEC2'}]
    d['meshes'][0]['primitives'][0]['attributes'].update(COLOR_0=3, TEXCOORD_0=4, TEXCOORD_1=5)
    d['images'] = [{'uri': 'data:image/png;base64,' + base64.b64encode(png(2, 2, 8, 6, TEXTURE_ROWS)).decode()}]
    d['textures'] = [{'source': 0}]
    d['materials'][0]['pbrMetallicRoughness']['baseColorTexture'] = {'index': 0}
    d['materials'][0]['occlusionTexture'] = {'index': 0, 'texCoord': 1, 'strength': 0.5}
mutate('vertex_attributes.gltf', vertex_attributes)

# Valid: every texture slot of a metallic-roughness material. Image 0 is both colour and data (glTF texture 0 is the
# base colour and the metallic-roughness texture of material 0, texture 3 repeats its (image, sampler) pair as an
# emissive texture), image 1 a normal map, image 2 an emissive map; material 1 says nothing (the spec's defaults),
# material 2 samples TEXCOORD_1 twice (kept: no primitive draws with it, so no warning either).
PBR_ROWS = [TEXTURE_ROWS,
            b'\0' + b'\x80\x80\xff\xff' * 2 + b'\0' + b'\x80\x80\xff\xff' * 2,  # flat normal map
            b'\0' + b'\xff\xff\x00\xff' * 2 + b'\0' + b'\x00\x00\xff\xff' * 2]
def pbr_doc():
    images = [png(2, 2, 8, 6, rows) for rows in PBR_ROWS]
    uvs = struct.pack('<6f', 0, 0, 1, 0, 0, 1)
    blob = data + uvs
    views = [{'buffer': 0, 'byteOffset': 44, 'byteLength': 24}]
    for image in images:
        blob += b'\0' * (-len(blob) % 4)
        views.append({'buffer': 0, 'byteOffset': len(blob), 'byteLength': len(image)})
        blob += image
    blob += b'\0' * (-len(blob) % 4)
    doc = glb_doc(blob)
    doc['buffers'][0]['byteLength'] = len(blob)
    doc['bufferViews'] += views
    doc['accessors'].append({'bufferView': 3, 'componentType': 5126, 'count': 3, 'type': 'VEC2'})
    doc['meshes'][0]['primitives'][0]['attributes']['TEXCOORD_0'] = 3
    doc['images'] = [{'bufferView': 4 + i, 'mimeType': 'image/png'} for i in range(3)]
    doc['samplers'] = [{'magFilter': 9728, 'wrapS': 33071}]
    doc['textures'] = [{'source': 0, 'sampler': 0}, {'source': 1}, {'source': 2, 'sampler': 0}, {'source': 0, 'sampler': 0}]
    return doc, blob
def pbr_textures_glb():
    doc, blob = pbr_doc()
    doc['extensionsUsed'] = ['KHR_materials_emissive_strength']
    doc['materials'] = [
        {'name': 'every-slot',
         'pbrMetallicRoughness': {'baseColorFactor': [1, 0.5, 0.25, 1], 'baseColorTexture': {'index': 0},
                                  'metallicFactor': 0.25, 'roughnessFactor': 0.75,
                                  'metallicRoughnessTexture': {'index': 0}},
         'normalTexture': {'index': 1, 'scale': 0.5},
         'emissiveTexture': {'index': 2}, 'emissiveFactor': [1, 0.5, 0],
         'extensions': {'KHR_materials_emissive_strength': {'emissiveStrength': 4}}},
        {'name': 'defaults'},
        {'name': 'second-uv-set', 'pbrMetallicRoughness': {'metallicRoughnessTexture': {'index': 0, 'texCoord': 1}},
         'normalTexture': {'index': 1, 'texCoord': 1}, 'emissiveTexture': {'index': 3}},
    ]
    return glb(doc, blob)
files['pbr_textures.glb'] = pbr_textures_glb()

# Valid: KHR_materials_unlit, _ior, _specular, _clearcoat on pbr_textures.glb's images (0 colour/data, 1 normal map,
# 2 emissive), clearcoat required; a coat texture on TEXCOORD_1 (dropped, warned) and one with a transform (drawn
# untransformed, warned).
def material_extensions_glb():
    doc, blob = pbr_doc()
    doc['extensionsUsed'] = ['KHR_materials_unlit', 'KHR_materials_ior', 'KHR_materials_specular',
                             'KHR_materials_clearcoat', 'KHR_texture_transform']
    doc['extensionsRequired'] = ['KHR_materials_clearcoat']
    doc['materials'] = [
        {'name': 'unlit', 'pbrMetallicRoughness': {'baseColorFactor': [1, 0.5, 0.25, 1], 'baseColorTexture': {'index': 0},
                                                   'metallicFactor': 0, 'roughnessFactor': 0.9},
         'extensions': {'KHR_materials_unlit': {}}},
        {'name': 'specular', 'extensions': {
            'KHR_materials_ior': {'ior': 1.45},
            'KHR_materials_specular': {'specularFactor': 0.5, 'specularColorFactor': [1, 0.5, 2],
                                       'specularTexture': {'index': 0}, 'specularColorTexture': {'index': 0}}}},
        {'name': 'clearcoat', 'extensions': {'KHR_materials_clearcoat': {
            'clearcoatFactor': 0.75, 'clearcoatRoughnessFactor': 0.25, 'clearcoatTexture': {'index': 0},
            'clearcoatRoughnessTexture': {'index': 0}, 'clearcoatNormalTexture': {'index': 1, 'scale': 0.5}}}},
        {'name': 'ior-zero', 'extensions': {'KHR_materials_ior': {'ior': 0}}},
        {'name': 'coat-second-uv-set', 'extensions': {'KHR_materials_clearcoat': {
            'clearcoatFactor': 1, 'clearcoatTexture': {'index': 2, 'texCoord': 1}}}},
        {'name': 'coat-transformed', 'extensions': {'KHR_materials_clearcoat': {
            'clearcoatFactor': 1,
            'clearcoatTexture': {'index': 2, 'extensions': {'KHR_texture_transform': {'scale': [2, 2]}}}}}},
    ]
    doc['meshes'][0]['primitives'] = [dict(doc['meshes'][0]['primitives'][0], material=i) for i in range(6)]
    return glb(doc, blob)
files['material_extensions.glb'] = material_extensions_glb()

# Valid: KHR_lights_punctual, one light of each type on its own node (castShadows: directional only, docs/lights.md).
def lights_punctual(d):
    d['extensionsUsed'] = ['KHR_lights_punctual']
    d['extensions'] = {'KHR_lights_punctual': {'lights': [
        {'name': 'sun', 'type': 'directional', 'intensity': 3},
        {'name': 'bulb', 'type': 'point', 'color': [1, 0.5, 0.25], 'intensity': 20, 'range': 5},
        {'type': 'spot', 'intensity': 50, 'spot': {'innerConeAngle': 0.2, 'outerConeAngle': 0.4}}]}}
    d['nodes'] += [{'extensions': {'KHR_lights_punctual': {'light': i}}, 'translation': [0, 2 + i, 0]} for i in range(3)]
    d['scenes'][0]['nodes'] += [1, 2, 3]
mutate('lights_punctual.gltf', lights_punctual)

for name, content in sorted(files.items()):
    with open(os.path.join(HERE, name), 'wb') as f:
        f.write(content)
