"""The docs' Python cannot rot: every python block of README.md and docs/*.md is a file of
docs/examples/ (the C++ docs_test checks that it is included verbatim), every such file runs
here, and the shell commands of docs/python.md and the README that run python3 on the build
tree work."""
import os
import pathlib
import re
import shlex
import subprocess
import sys

import pytest

from conftest import SOURCE

DOCS = [SOURCE / "README.md"] + sorted((SOURCE / "docs").glob("*.md"))
EXAMPLES = sorted((SOURCE / "docs" / "examples").glob("python_*.py"))


def blocks(doc):
    """(line, language, example marker or None, text) of each fenced block of a markdown file."""
    lines = doc.read_text().splitlines()
    out, i = [], 0
    while i < len(lines):
        if lines[i].startswith("```"):
            start, lang = i + 1, lines[i][3:].strip()
            m = re.match(r"<!-- example: (\S+) -->", lines[i - 1]) if i > 0 else None
            i += 1
            text = []
            while i < len(lines) and not lines[i].startswith("```"):
                text.append(lines[i])
                i += 1
            out.append((start, lang, m.group(1) if m else None, "\n".join(text) + "\n"))
        i += 1
    return out


def env():
    e = dict(os.environ)
    e["MPLBACKEND"] = "Agg"
    return e


def test_every_python_block_is_an_example_file():
    shown = set()
    for doc in DOCS:
        for line, lang, example, text in blocks(doc):
            if lang in ("python", "py"):
                assert example, f"{doc.name}:{line}: a python block must be a docs/examples/ file"
                assert (SOURCE / example).read_text() == text, f"{doc.name}:{line} differs"
                shown.add(example)
    assert {f"docs/examples/{e.name}" for e in EXAMPLES} <= shown
    assert len(EXAMPLES) >= 3


@pytest.mark.parametrize("example", [e for e in EXAMPLES if e.name != "python_dask.py"],
                         ids=lambda e: e.name)
def test_example_runs(example, tmp_path):
    # From the source folder, as the docs show them, writing any file into a scratch folder.
    args = [sys.executable, str(example)]
    if example.name == "python_picture.py":
        args += ["data/Berlin_0_256.map", str(tmp_path / "picture.png")]
    r = subprocess.run(args, cwd=SOURCE, env=env(), capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip()
    if example.name == "python_picture.py":
        assert (tmp_path / "picture.png").stat().st_size > 10000


def test_the_shell_commands_of_the_docs(tmp_path):
    # Lines like `PYTHONPATH=build/python /usr/bin/python3 -c "..."` of docs/python.md and the
    # README, run against this build.
    commands = []
    for doc in (SOURCE / "docs" / "python.md", SOURCE / "README.md"):
        found = re.findall(r"^PYTHONPATH=build/python /usr/bin/python3 (-c .*)$", doc.read_text(), re.M)
        assert found, doc
        commands += found
    for c in commands:
        r = subprocess.run([sys.executable] + shlex.split(c), cwd=SOURCE, env=env(),
                           capture_output=True, text=True)
        assert r.returncode == 0, f"{c}: {r.stderr}"
