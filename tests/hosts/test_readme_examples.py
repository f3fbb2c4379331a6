"""README.md's command-line examples run exactly as printed: every `cargo run --release -- ...`
line of its sh blocks (comments after `#` dropped, `\\` continuations joined), from the
repository root, must exit 0."""

import pathlib
import re
import shlex
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def readme_commands():
    text = (ROOT / "README.md").read_text()
    cmds = []
    for block in re.findall(r"```sh\n(.*?)```", text, flags=re.S):
        joined = block.replace("\\\n", " ")
        for line in joined.splitlines():
            line = line.split(" #", 1)[0].strip()
            if line.startswith("cargo run --release -- "):
                cmds.append(line)
    return cmds


def test_the_readme_has_examples_for_every_command():
    subcommands = {shlex.split(c)[4] for c in readme_commands()}
    assert {"modes", "frf", "simulate", "exposure", "paper", "params", "export-system",
            "fmu"} <= subcommands, subcommands


@pytest.mark.parametrize("cmd", readme_commands())
def test_readme_example_runs_as_printed(cmd):
    r = subprocess.run(shlex.split(cmd), cwd=ROOT, capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, f"{cmd}\n{r.stderr[-2000:]}"
