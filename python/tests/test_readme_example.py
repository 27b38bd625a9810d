"""The README's Python example runs as shown (from a directory holding the bundled data/)."""

import os
import re
import subprocess
import sys

import discoverage

from conftest import SOURCE_DIR


def module_env():
    """The environment with PYTHONPATH pointing at this discoverage, absolute (other cwd)."""
    env = os.environ.copy()
    package_parent = os.path.dirname(os.path.dirname(os.path.abspath(discoverage.__file__)))
    env["PYTHONPATH"] = os.pathsep.join([package_parent, env.get("PYTHONPATH", "")])
    return env


def readme_example():
    text = (SOURCE_DIR / "README.md").read_text()
    section = text[text.index("\n## Python\n"):]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_the_readme_example_runs_as_shown(tmp_path):
    code = readme_example()
    assert 8 <= len(code.strip().splitlines()) <= 12
    (tmp_path / "data").symlink_to(SOURCE_DIR / "data")
    out = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True,
                         env=module_env(), timeout=120)
    assert out.returncode == 0, out.stderr
    assert "complete" in out.stdout
    assert (tmp_path / "runs" / "python-office" / "summary.json").exists()


def test_the_plot_example_writes_its_picture(tmp_path):
    try:
        import matplotlib  # noqa: F401  (optional: python3-matplotlib)
    except ImportError:
        import pytest
        pytest.skip("matplotlib is not installed")
    script = SOURCE_DIR / "python" / "examples" / "explore_office.py"
    out = subprocess.run([sys.executable, str(script), "--out", str(tmp_path / "office.png"), "--iterations", "20"],
                         capture_output=True, text=True, env=module_env(), timeout=120)
    assert out.returncode == 0, out.stderr
    assert (tmp_path / "office.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
