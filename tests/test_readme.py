"""Every Python example in the README runs as written."""

import re
from pathlib import Path

import pytest

README = Path(__file__).resolve().parents[1] / "README.md"
BLOCKS = re.findall(r"```python\n(.*?)```", README.read_text(), flags=re.S)


@pytest.mark.parametrize("code", BLOCKS, ids=[f"block{i}" for i in range(len(BLOCKS))])
def test_readme_example(code):
    assert len(code.strip().splitlines()) <= 12
    exec(compile(code, str(README), "exec"), {})


def test_generated_tables_match_the_code(t_cnot_rows):
    """The README's deterministic tables are what the code computes now (scripts/update_readme.py)."""
    from qfp_app.count_table import markdown
    from qfp_app.readme import SECTIONS, sections

    copy = sections(README.read_text())
    assert set(copy) == set(SECTIONS)
    assert copy["t-cnot"] == markdown(t_cnot_rows)
    for name in ("paper-routes", "table3"):
        assert copy[name] == SECTIONS[name](), name


def test_readme_replace_roundtrip_and_errors():
    from qfp_app.readme import replace, sections

    text = "a\n<!-- generated:x by me -->\nold\n<!-- end:x -->\nb\n"
    assert sections(replace(text, {"x": "new\n"})) == {"x": "new\n"}
    with pytest.raises(KeyError, match=r"no generated block\(s\) \['y'\]"):
        replace(text, {"y": "z"})
