"""docs/python.md and the README's Python section: every ```python block is run, in order and in
one namespace per document, from a scratch directory whose models/, examples/ and tests/ are the
repository's (so that the examples' relative paths work and their output stays out of the
checkout)."""

import contextlib
import io
import os
import re

import pytest

from conftest import ROOT

BLOCK = re.compile(r"^```python\n(.*?)^```", re.S | re.M)


def python_blocks(path):
    return BLOCK.findall(path.read_text())


@pytest.mark.parametrize("doc,minimum", [("docs/python.md", 3), ("README.md", 1)])
def test_python_blocks_run(doc, minimum, tmp_path, monkeypatch):
    blocks = python_blocks(ROOT / doc)
    assert len(blocks) >= minimum, f"{doc}: expected at least {minimum} python blocks"
    for name in ("models", "examples", "tests"):
        os.symlink(ROOT / name, tmp_path / name)
    monkeypatch.chdir(tmp_path)
    namespace = {"__name__": "__doc_example__"}
    out = io.StringIO()
    for i, code in enumerate(blocks):
        with contextlib.redirect_stdout(out):
            exec(compile(code, f"{doc} python block {i + 1}", "exec"), namespace)
    assert out.getvalue(), f"{doc}: the examples print nothing"
