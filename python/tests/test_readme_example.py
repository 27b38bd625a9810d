"""The README's Python example runs as shown (from a directory holding the bundled data/)."""

import os
import re
import subprocess
import sys

from conftest import SOURCE_DIR


def readme_example():
    text = (SOURCE_DIR / "README.md").read_text()
    section = text[text.index("\n## Python\n"):]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_the_readme_example_runs_as_shown(tmp_path):
    code = readme_example()
    assert 8 <= len(code.strip().splitlines()) <= 12
    (tmp_path / "data").symlink_to(SOURCE_DIR / "data")
    out = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True,
                         env=os.environ.copy(), timeout=120)
    assert out.returncode == 0, out.stderr
    assert "complete" in out.stdout
    assert (tmp_path / "runs" / "python-office" / "summary.json").exists()
