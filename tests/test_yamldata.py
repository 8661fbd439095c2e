"""Stored YAML is read back as plain data, the same as PyYAML's own safe loader builds."""

import pytest
import yaml

from bench.yamldata import load_data

DOCUMENT = """\
plant: {_target_: plants.remus100.Remus100, Mqq: -188.0}
seeds: 10
tf: 1e-3          # YAML 1.1: a string, not a float
h: 0.01
flag: yes         # YAML 1.1: a boolean
list: [1, -2.5, null, ~, "3"]
when: 2026-12-18  # a date
text: |
  two
  lines
"""


def test_the_same_data_as_the_pure_python_safe_loader():
    data = load_data(DOCUMENT)
    assert data == yaml.load(DOCUMENT, Loader=yaml.SafeLoader)
    assert data["tf"] == "1e-3" and data["h"] == 0.01 and data["flag"] is True
    assert data["list"] == [1, -2.5, None, None, "3"] and data["text"] == "two\nlines\n"
    assert load_data("") is None


def test_objects_are_refused():
    with pytest.raises(yaml.constructor.ConstructorError):
        load_data("!!python/object/apply:os.system ['echo unsafe']")
