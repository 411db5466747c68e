#!/usr/bin/env python3
"""Writes the crafted scene-lights files of tests/corpus/lights/ (one per parser rule; README.md lists them).
Deterministic; the files are committed so that tests need no Python. usage: python3 make_lights_corpus.py"""
import os

HERE = os.path.dirname(os.path.abspath(__file__))
P = '{"type": "point", "position": [0, 1, 0]}'  # a valid point light
S = '{"type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0]}'  # a valid spot light


def light(body):
    return '{"version": 1, "lights": [%s]}\n' % body


FILES = {
    # Syntax and structure
    'empty.json': '',
    'truncated.json': '{"version": 1, "lights": [' + P,
    'trailing_garbage.json': '{"version": 1} x\n',
    'infinity_literal.json': light('{"type": "point", "position": [0, 1, 0], "intensity": Infinity}'),
    'number_overflow.json': light('{"type": "point", "position": [1e400, 1, 0]}'),
    'nested_too_deep.json': '{"version": 1, "description": ' + '[' * 20 + ']' * 20 + '}\n',
    'not_an_object.json': '[1, 2, 3]\n',
    'duplicate_key.json': light('{"type": "point", "position": [0, 1, 0], "position": [5, 1, 0]}'),
    # Version
    'version_missing.json': '{"lights": []}\n',
    'version_2.json': '{"version": 2, "lights": []}\n',
    'version_float.json': '{"version": 1.0}\n',
    # Keys
    'unknown_root_key.json': '{"version": 1, "ligths": []}\n',
    'unknown_light_key.json': light('{"type": "point", "position": [0, 1, 0], "colour": [1, 0, 0]}'),
    'unknown_key_control_bytes.json': light('{"type": "point", "position": [0, 1, 0], "\\u001b[2J": 1}'),
    'sun_unknown_key.json': '{"version": 1, "sun": {"direction": [0, -1, 0], "position": [0, 9, 0]}}\n',
    # Types of the top level
    'description_not_string.json': '{"version": 1, "description": 7}\n',
    'replace_not_bool.json': '{"version": 1, "replace": "yes"}\n',
    'lights_not_array.json': '{"version": 1, "lights": {"type": "point"}}\n',
    'light_not_object.json': light(P + ', 3'),
    # Lights
    'type_missing.json': light('{"position": [0, 1, 0]}'),
    'type_directional.json': light('{"type": "directional", "position": [0, 1, 0]}'),
    'name_control_chars.json': light('{"name": "a\\nb", "type": "point", "position": [0, 1, 0]}'),
    'position_missing.json': light('{"type": "point"}'),
    'position_2_numbers.json': light(', '.join([P, P, P, '{"type": "point", "position": [0, 1]}'])),
    'position_string.json': light('{"type": "point", "position": [0, "1", 0]}'),
    'position_out_of_range.json': light('{"type": "point", "position": [0, 2e9, 0]}'),
    'color_out_of_range.json': light('{"type": "point", "position": [0, 1, 0], "color": [1, 1.5, 0]}'),
    'intensity_negative.json': light('{"type": "point", "position": [0, 1, 0], "intensity": -1}'),
    'intensity_string.json': light('{"type": "point", "position": [0, 1, 0], "intensity": "bright"}'),
    'range_zero.json': light('{"type": "point", "position": [0, 1, 0], "range": 0}'),
    'point_with_direction.json': light('{"type": "point", "position": [0, 1, 0], "direction": [0, -1, 0]}'),
    'point_with_cone.json': light('{"type": "point", "position": [0, 1, 0], "outerConeAngle": 0.5}'),
    'spot_direction_missing.json': light('{"type": "spot", "position": [0, 4, 0]}'),
    'direction_zero.json': light('{"type": "spot", "position": [0, 4, 0], "direction": [0, 0, 0]}'),
    'cone_inner_not_below_outer.json':
        light('{"type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0], "innerConeAngle": 0.6, "outerConeAngle": 0.5}'),
    'cone_outer_past_half_pi.json': light('{"type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0], "outerConeAngle": 2}'),
    'cone_inner_negative.json': light('{"type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0], "innerConeAngle": -0.1}'),
    'cast_shadows_not_bool.json': light('{"type": "point", "position": [0, 1, 0], "castShadows": 1}'),
    # Sun
    'sun_not_object.json': '{"version": 1, "sun": [0, -1, 0]}\n',
    'sun_direction_missing.json': '{"version": 1, "sun": {"intensity": 3}}\n',
    'sun_direction_zero.json': '{"version": 1, "sun": {"direction": [0, 0, 0]}}\n',
    'sun_intensity_huge.json': '{"version": 1, "sun": {"direction": [0, -1, 0], "intensity": 1e10}}\n',
    # Valid: the defaults, and every key given
    'valid_minimal.json': '{"version": 1}\n',
    'valid_defaults.json': light(P + ', ' + S),
    'valid_every_key.json': '''{
  "version": 1,
  "description": "every key of the schema, none at its default",
  "replace": true,
  "sun": {"name": "noon", "direction": [0, -2, 0], "color": [1, 0.9, 0.8], "intensity": 5.5, "castShadows": false},
  "lights": [
    {"name": "lamp", "type": "point", "position": [1, 2, 3], "color": [0.5, 0.25, 1], "intensity": 40, "range": 6,
     "castShadows": true},
    {"name": "torch", "type": "spot", "position": [-1e7, 5, 0.5], "direction": [3, 0, -4], "color": [0, 1, 0],
     "intensity": 0, "range": 1e9, "innerConeAngle": 0.25, "outerConeAngle": 1.5707963267948966, "castShadows": true}
  ]
}
''',
}

for name, text in FILES.items():
    with open(os.path.join(HERE, name), 'w') as f:
        f.write(text)
print('%d files' % len(FILES))
