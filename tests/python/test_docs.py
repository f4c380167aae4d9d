"""The ```python blocks of README.md and docs/python.md run (in order, each page in one
namespace, in a folder holding a copy of examples/), and the ```text block right after a
block is what it prints."""

import contextlib
import io
import re

import pytest

from conftest import SOURCE_DIR

PAGES = ["README.md", "docs/python.md"]
FENCE = re.compile(r"^```(\w+)\n(.*?)^```\n", re.S | re.M)


def blocks(page):
    """(code, expected output or None) for every python block of the page."""
    found = [(m.group(1), m.group(2), m.end(), m.start()) for m in FENCE.finditer(page)]
    out = []
    for i, (tag, text, end, _) in enumerate(found):
        if tag != "python":
            continue
        following = found[i + 1] if i + 1 < len(found) else None
        expected = None
        if following and following[0] == "text" and page[end:following[3]].strip() == "":
            expected = following[1]
        out.append((text, expected))
    return out


@pytest.mark.parametrize("name", PAGES)
def test_python_blocks_run_and_print_what_is_quoted(name, workdir):
    page = (SOURCE_DIR / name).read_text()
    namespace = {"__name__": "__docs__"}
    for code, expected in blocks(page):
        buffer = io.StringIO()
        with contextlib.redirect_stdout(buffer):
            exec(compile(code, name, "exec"), namespace)
        if expected is not None:
            assert buffer.getvalue() == expected, code
