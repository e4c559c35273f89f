"""docs/python.md is a notebook: its python cells run here in order, in one namespace, in a scratch directory;
README.md's example runs too."""

import os
import re

from conftest import SOURCE_DIR, _data_dir


def cells():
    text = (SOURCE_DIR / "docs" / "python.md").read_text(encoding="utf-8")
    return re.findall(r"^```python\n(.*?)^```", text, flags=re.MULTILINE | re.DOTALL)


def test_the_python_page_runs(tmp_path, monkeypatch, data_file):
    data_file("osm/berlin-siegessaeule.osm.gz")  # the directions cells need it (skips otherwise)
    blocks = cells()
    assert len(blocks) >= 6
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("HNAV_DATA_DIR", str(_data_dir()))  # where the page's relative data paths are looked up
    namespace = {"__name__": "docs_python"}
    for number, block in enumerate(blocks, start=1):
        code = compile(block, f"docs/python.md cell {number}", "exec")
        exec(code, namespace)  # noqa: S102 - the documentation's own examples
    assert os.path.exists(tmp_path / "hall.pgm")


def test_the_readme_example_runs(tmp_path, monkeypatch):
    readme = (SOURCE_DIR / "README.md").read_text(encoding="utf-8")
    section = readme[readme.index("## Use from Python"):]
    section = section[:section.index("\n## ", 1)]
    blocks = re.findall(r"^```python\n(.*?)^```", section, flags=re.MULTILINE | re.DOTALL)
    assert len(blocks) == 1
    monkeypatch.chdir(tmp_path)
    namespace = {}
    exec(compile(blocks[0], "README.md, Use from Python", "exec"), namespace)  # noqa: S102
    assert namespace["tour"].optimal and namespace["run"].success
