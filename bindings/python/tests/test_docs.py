"""The README's Python example runs as written."""

import contextlib
import io
import re

from conftest import REPO


def test_the_readme_example_runs():
    readme = (REPO / "README.md").read_text()
    section = readme.split("## Python", 1)[1].split("\n## ", 1)[0]
    blocks = re.findall(r"```python\n(.*?)```", section, flags=re.S)
    assert len(blocks) == 1
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(blocks[0], "README.md", "exec"), {})
    lines = out.getvalue().splitlines()
    assert len(lines) == 8 and all("Lambda" in line for line in lines)
