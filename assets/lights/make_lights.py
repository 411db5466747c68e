#!/usr/bin/env python3
"""Writes the example scene-lights files of assets/lights/ (docs/lights.md): deterministic, committed output.

Positions come from the scenes' own bounds (accessor min/max of ../shared/scenes): docs/lights.md says why each
light sits where it does and how the intensities were chosen. usage: python3 assets/lights/make_lights.py
"""
import colorsys
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def r(v):
    return round(v, 4)


def write(name, doc):
    # One light per line: the files are read by people as much as by the parser.
    lines = ['{']
    keys = [k for k in doc if k != 'lights']
    for k in keys:
        lines.append('  %s: %s,' % (json.dumps(k), json.dumps(doc[k])))
    if 'lights' in doc:
        lines.append('  "lights": [')
        items = [json.dumps(l) for l in doc['lights']]
        lines += ['    %s%s' % (item, ',' if i + 1 < len(items) else '') for i, item in enumerate(items)]
        lines.append('  ]')
    else:
        lines[-1] = lines[-1].rstrip(',')
    lines.append('}')
    with open(os.path.join(HERE, name), 'w') as f:
        f.write('\n'.join(lines) + '\n')


def point(name, pos, color, intensity, rng, shadows=False):
    d = {'name': name, 'type': 'point', 'position': [r(c) for c in pos], 'color': [r(c) for c in color],
         'intensity': intensity, 'range': rng}
    if shadows:
        d['castShadows'] = True
    return d


# Dabrovic Sponza (x -17.4..17.4, y -0.9..15.7, z -7.8..7.8): atrium |z| < 3.2 between the pillar rows at
# |z| = 3.18, arcade corridors 3.3 < |z| < 7.2 (floor y 0.09, vault 4.66 over the middle), upper gallery above
# them (floor 4.82, ceiling 10.09 over the middle); clearances measured by ray casts from each light.
lights = []
for side, z, color in (('north', 5.25, (1.0, 0.7, 0.4)), ('south', -5.25, (1.0, 0.85, 0.6))):
    for i, x in enumerate((-10.0, -5.0, 0.0, 5.0, 10.0)):
        lights.append(point('arcade.%s[%d]' % (side, i), (x, 3.2, z), color, 3.6, 10))
for side, z in (('north', 5.25), ('south', -5.25)):
    for i, x in enumerate((-8.0, 0.0, 8.0)):
        lights.append(point('gallery.%s[%d]' % (side, i), (x, 7.2, z), (0.6, 0.75, 1.0), 1.8, 8))
for i, x in enumerate((-9.0, -3.0, 3.0, 9.0)):
    color = colorsys.hsv_to_rgb(i / 4.0 + 0.1, 0.5, 1.0)
    # The four atrium lamps cast shadows (six cube faces each): the pillars' shadows fall across the atrium floor.
    lights.append(point('atrium[%d]' % i, (x, 3.0, 0.0), color, 3.6, 12, shadows=True))
assert len(lights) == 20
write('dabrovic-sponza.json', {
    'version': 1,
    'description': 'Dabrovic Sponza at dusk: 20 coloured point lights, 10 along the ground-floor arcades, 6 in the '
                   'upper galleries, 4 in the atrium, under a dim sun (the ambient follows the sun) so that the '
                   'lamps show (docs/lights.md)',
    'sun': {'direction': [0.3, -0.9, 0.3], 'color': [0.9, 0.95, 1.0], 'intensity': 0.6, 'castShadows': True},
    'lights': lights,
})

# Cesium milk truck (x -2.43..2.44, y -0.07..2.58, z -1.4..1.4): a street lamp above and in front of it.
lamp = (1.5, 5.0, 2.5)
target = (0.0, 1.0, 0.0)
write('cesium-milk-truck.json', {
    'version': 1,
    'description': 'Cesium milk truck: one shadow-casting spot light, a street lamp 4.9 m from the truck (docs/lights.md)',
    'lights': [{'name': 'street-lamp', 'type': 'spot', 'position': list(lamp),
                'direction': [r(t - p) for t, p in zip(target, lamp)], 'color': [1.0, 0.9, 0.75],
                'intensity': 120, 'range': 15, 'innerConeAngle': 0.35, 'outerConeAngle': 0.6, 'castShadows': True}],
})

# Shadow test: synthetic:objects=64,meshes=5 is an 8 x 8 lattice 3 m apart around the origin (x, z -10.5..10.5,
# y about 0): a sun and a spot straight down over the middle, both casting shadows, the scene's own lights replaced.
write('shadow-test.json', {
    'version': 1,
    'description': 'Shadow test for synthetic:objects=64,meshes=5: a sun and one spot light, both casting shadows '
                   '(docs/lights.md)',
    'replace': True,
    'sun': {'direction': [-0.4, -0.8, -0.45], 'color': [1.0, 0.97, 0.9], 'intensity': 8, 'castShadows': True},
    'lights': [{'name': 'overhead-spot', 'type': 'spot', 'position': [0.0, 10.0, 0.0], 'direction': [0.0, -1.0, 0.0],
                'intensity': 500, 'range': 30, 'innerConeAngle': 0.3, 'outerConeAngle': 0.5, 'castShadows': True}],
})

# Shadow box: assets/scenes/shadow-box.gltf (ground 30 x 30 m at y 0, a 2 m box at the origin, a 1 m box at
# (-3, 0.5, 2), a 12 m pillar at x 20 outside the camera's view). The sun travels toward -x and down (41.7 degrees
# above the horizon) so the pillar's shadow, 13.5 m long, reaches into the view; the spot at (-4, 6, 3) aims at
# (-1, 0, 0), 7.3 m away: 150 cd gives 2.8 lux there, and throws the small box's shadow away from it.
spot_pos, spot_aim = [-4.0, 6.0, 3.0], [-1.0, 0.0, 0.0]
spot_dir = [a - p for a, p in zip(spot_aim, spot_pos)]
write('shadow-box.json', {
    'version': 1,
    'description': 'Lights for assets/scenes/shadow-box.gltf: a sun and one spot light, both casting shadows '
                   '(docs/lights.md)',
    'replace': True,
    'sun': {'direction': [-1.0, -0.9, 0.15], 'color': [1.0, 0.97, 0.92], 'intensity': 3, 'castShadows': True},
    'lights': [{'name': 'spot', 'type': 'spot', 'position': spot_pos, 'direction': [r(c) for c in spot_dir],
                'color': [1.0, 0.9, 0.75], 'intensity': 150, 'range': 20, 'innerConeAngle': 0.35,
                'outerConeAngle': 0.6, 'castShadows': True}],
})
